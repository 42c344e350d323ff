"""meshes/generate_meshes.py: consistently oriented facets without holes, the radii asked for,
the chord error below its limit, normals into the granular domain, the sector option."""
import math
import os
import sys
from collections import Counter

import numpy as np
import pytest

import run_cases

sys.path.insert(0, os.path.join(run_cases.ROOT, "meshes"))
import generate_meshes  # noqa: E402

PAPER = ["--Ri", "0.0147", "--Rs", "0.085", "--Ro", "0.110", "--height", "0.06"]


def build(extra=()):
    args = generate_meshes.parse(PAPER + list(extra))
    return args, generate_meshes.build(args)


def edges(tris, decimals=12):
    """Directed edges of all facets, vertices rounded to merge identical points."""
    v = np.round(tris, decimals)
    out = []
    for t in v:
        for a, b in ((0, 1), (1, 2), (2, 0)):
            out.append((tuple(t[a]), tuple(t[b])))
    return out


@pytest.mark.parametrize("extra", [(), ("--start", "0", "--end", "90")], ids=["ring", "sector"])
def test_facets_are_consistently_oriented_and_cover_each_part(extra):
    args, (parts, info) = build(extra)
    for name, tris in parts.items():
        directed = Counter(edges(tris))
        assert max(directed.values()) == 1, name  # no edge twice in the same direction
        undirected = Counter(tuple(sorted(e)) for e in directed)
        # every edge is shared by two facets (opposite directions), except on the part's rim
        rim = [e for e, n in undirected.items() if n == 1]
        for (p, q) in rim:
            p, q = np.array(p), np.array(q)
            r = np.hypot([p[0], q[0]], [p[1], q[1]])
            on_circle = (np.allclose(p[2], q[2]) and np.allclose(r[0], r[1], rtol=1e-9))
            psi = np.degrees(np.arctan2([p[1], q[1]], [p[0], q[0]])) % 360
            on_face = extra and (np.allclose(psi, 0, atol=1e-6) or np.allclose(psi, 90, atol=1e-6))
            assert on_circle or on_face, (name, p, q)


def test_radii_normals_and_chord_error():
    args, (parts, info) = build()
    n = generate_meshes.normals
    for name, radius, sign in (("inner_cylinder", args.Ri, 1), ("outer_cylinder", args.Ro, -1)):
        tris = parts[name]
        r = np.hypot(tris[..., 0], tris[..., 1])
        np.testing.assert_allclose(r, radius, rtol=1e-12)
        centre = tris.mean(axis=1)
        radial = centre[:, :2] / np.hypot(centre[:, 0], centre[:, 1])[:, None]
        assert (sign * np.einsum("ij,ij->i", n(tris)[:, :2], radial) > 0.99).all(), name
        assert np.allclose(tris[..., 2].min(), 0) and np.allclose(tris[..., 2].max(), args.height)
    for name, r_in, r_out in (("bottom_inner", args.Ri, args.Rs), ("bottom_outer", args.Rs, args.Ro)):
        tris = parts[name]
        r = np.hypot(tris[..., 0], tris[..., 1])
        assert np.isclose(r.min(), r_in) and np.isclose(r.max(), r_out)
        assert np.all(tris[..., 2] == 0) and (n(tris)[:, 2] > 0.999).all()
    # chord error: the sagitta of the widest facet at each part's largest radius
    limit = args.chord_error * args.r_min
    for name, tris in parts.items():
        r = np.hypot(tris[..., 0], tris[..., 1])
        psi = np.arctan2(tris[..., 1], tris[..., 0])
        dpsi = np.abs(np.angle(np.exp(1j * (psi[:, :, None] - psi[:, None, :])))).max()
        sagitta = r.max() * (1 - math.cos(dpsi / 2))
        assert sagitta <= limit * (1 + 1e-9), (name, sagitta, limit)
        assert info["chord_error"][name] <= limit
    assert limit == pytest.approx(0.01 * 0.733e-3)


def test_bad_geometry_is_refused():
    for bad in (["--Rs", "0.2"], ["--Ri", "-1"], ["--end", "0"], ["--height", "0"]):
        with pytest.raises(SystemExit):
            generate_meshes.parse(PAPER + bad)


def test_committed_default_meshes_match_the_generator(tmp_path):
    for scene in ("paper", "demo"):
        committed = os.path.join(run_cases.ROOT, "meshes", scene)
        info = generate_meshes.json.load(open(os.path.join(committed, "mesh_info.json")))
        args = ["--Ri", str(info["R_i"]), "--Rs", str(info["R_s"]), "--Ro", str(info["R_o"]),
                "--height", str(info["height"]), "--out", str(tmp_path / scene)]
        generate_meshes.main(args)
        for stl in ("inner_cylinder", "outer_cylinder", "bottom_inner", "bottom_outer"):
            mine = _stl_tokens(os.path.join(committed, stl + ".stl"))
            fresh = _stl_tokens(str(tmp_path / scene / (stl + ".stl")))
            # The same facets in the same order; the numbers to round-off (the last digits of a
            # sin/cos differ between libm builds: a normal's 0 came out 5e-15 on one VM).
            assert [w for w in mine if isinstance(w, str)] == [w for w in fresh if isinstance(w, str)], stl
            numbers = [np.array([w for w in t if not isinstance(w, str)]) for t in (mine, fresh)]
            assert numbers[0].shape == numbers[1].shape and np.allclose(numbers[0], numbers[1], rtol=0, atol=1e-12), stl


def _stl_tokens(path):
    """An ASCII STL's words, numbers as floats."""
    def token(word):
        try:
            return float(word)
        except ValueError:
            return word
    return [token(w) for w in open(path).read().split()]


@pytest.mark.parametrize("sector", ["0", "90"], ids=["ring", "sector"])
def test_prepare_writes_one_mesh_per_motion_of_the_parts_in_order(tmp_path, sector):
    """splitbottom/prepare.py: static_walls.stl = inner cylinder + bottom disk and
    rotating_walls.stl = outer cylinder + ring, each part a solid (facets in the part's order),
    for both stages; in a sector the rotating parts are the longer ones."""
    sys.path.insert(0, os.path.join(run_cases.ROOT, "inputs", "splitbottom"))
    import prepare
    out = tmp_path / "out"
    prepare.main([str(out), str(tmp_path / "packings"), "0.0147", "0.085", "0.110", "0.2", "0.06",
                  "0.733e-3", "1.466e-3", sector, str(tmp_path / "none.data"), "0.01", "9"])
    assert set(prepare.WALL_MESHES) == {"static_walls", "rotating_walls"}
    assert prepare.WALL_MESHES["rotating_walls"] == prepare.ROTATING_PARTS
    for stage in ("fill", "shear"):
        directory = out / "meshes" / stage
        for mesh, parts in prepare.WALL_MESHES.items():
            merged = _stl_tokens(str(directory / (mesh + ".stl")))
            pieces = sum((_stl_tokens(str(directory / (part + ".stl"))) for part in parts), [])
            assert merged == pieces, (stage, mesh)
            assert merged.count("solid") == len(parts) and merged.count("endsolid") == len(parts)
    if sector == "90":
        shear = out / "meshes" / "shear"
        assert _stl_tokens(str(shear / "rotating_walls.stl")).count("facet") > \
            _stl_tokens(str(out / "meshes" / "fill" / "rotating_walls.stl")).count("facet")
