"""fix periodic/sector against the full ring of rotated copies (inputs/sector): trajectories agree
to round-off with hertz + tangential history + rolling friction + primitive cylinder walls, dry
and with Willett bridges across the seam, on 1, 2 and 4 ranks; 90 and 30 degrees; the check fails
when the contact history is not mapped; a restart split keeps the sector; seam contacts are
reported once; bad setups stop with their error."""
import os
import sys

import numpy as np
import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(HERE)), "inputs", "sector"))

import compare  # noqa: E402
import sector_cases as sc  # noqa: E402


@pytest.fixture(scope="module")
def scenes(liggghts, tmp_path_factory):
    """Grains (per angle and rank count) and the ring runs (per angle and cohesion)."""
    base = str(tmp_path_factory.mktemp("sector"))
    made = {"base": base, "grains": {}, "ring": {}}
    for angle, start in ((90.0, 0.0), (30.0, 10.0)):
        for nprocs in (1, 2, 4):
            made["grains"][angle, nprocs] = sc.make_grains(
                os.path.join(base, "grains-{:g}-np{}".format(angle, nprocs)), angle, start, nprocs)
        for cohesion in ("off", "willett"):
            out = os.path.join(base, "ring-{:g}-{}.txt".format(angle, cohesion))
            sc.run(liggghts, base, os.path.join(made["grains"][angle, 1], "ring.data"), 0, out, cohesion=cohesion)
            made["ring"][angle, cohesion] = out
    return made


def _sector(liggghts, scenes, angle, nprocs, cohesion, name, **variables):
    start = 10.0 if angle == 30.0 else 0.0
    out = os.path.join(scenes["base"], name + ".txt")
    output, crossings = sc.run(liggghts, scenes["base"], os.path.join(scenes["grains"][angle, nprocs], "sector.data"),
                               angle, out, nprocs=nprocs, start=start, cohesion=cohesion, **variables)
    return out, output, crossings


CASES = [("off", 90.0, 1), ("off", 90.0, 2), ("off", 90.0, 4), ("willett", 90.0, 1), ("willett", 90.0, 2),
         ("willett", 90.0, 4), ("off", 30.0, 1), ("off", 30.0, 2), ("willett", 30.0, 1)]


@pytest.mark.parametrize("cohesion,angle,nprocs", CASES, ids=["{}-{:g}deg-np{}".format(*c) for c in CASES])
def test_sector_matches_ring(liggghts, scenes, cohesion, angle, nprocs):
    out, _, crossings = _sector(liggghts, scenes, angle, nprocs, cohesion, "s-{}-{:g}-np{}".format(cohesion, angle, nprocs))
    r = sc.compare_runs(out, scenes["ring"][angle, cohesion], angle, 10.0 if angle == 30.0 else 0.0)
    floor = max(r["ring_floor_position"], r["ring_floor_velocity"], r["ring_floor_omega"])
    # The ring's copies are the reference, and they agree with each other only to `floor` (round-off
    # of the rotated coordinates, amplified by the Willett dimers' dynamics); below 1e-10 the
    # bound is 1e-10, above it the sector must match as well as the copies match each other.
    assert floor < 1e-9, r
    assert sc.worst(r) <= max(sc.BOUND, 1.5 * floor), r
    assert crossings >= 5, crossings


def test_unmapped_history_breaks_the_agreement(liggghts, scenes):
    """The check is sensitive: without rotating the contact history at the seam it fails by far."""
    out, output, _ = _sector(liggghts, scenes, 90.0, 1, "off", "s-nomap", map_history="no")
    assert "map_history no" in output
    r = sc.compare_runs(out, scenes["ring"][90.0, "off"], 90.0)
    assert r["position"] > 1e3 * sc.BOUND, r


def _max_relative_difference(a_path, b_path):
    a, names = compare.last_snapshot(a_path)
    b, _ = compare.last_snapshot(b_path)
    pos = [names.index(c) for c in ("x", "y", "z")]
    return float(np.abs(a[:, pos] - b[:, pos]).max() / sc.R_OUT)


@pytest.mark.parametrize("nprocs", [1, 2])
def test_restart_split_keeps_the_sector(liggghts, scenes, nprocs):
    """Run to the middle, write_restart, resume with a fix that names no geometry (it comes from the
    restart file), against the uninterrupted run. LIGGGHTS' own restart of the full ring differs
    from its uninterrupted run by the same amount (~3e-10 here): the bound is 1e-9."""
    base, data = scenes["base"], os.path.join(scenes["grains"][90.0, nprocs], "sector.data")
    whole, _, _ = _sector(liggghts, scenes, 90.0, nprocs, "off", "whole-np{}".format(nprocs))
    restart = os.path.join(base, "split-np{}.restart".format(nprocs))
    sc.run(liggghts, base, data, 90, os.path.join(base, "first.txt"), nprocs=nprocs,
           restart_at=sc.STEPS // 2, restart_file=restart)
    resumed = os.path.join(base, "resumed-np{}.txt".format(nprocs))
    output, crossings = sc.run(liggghts, base, data, 90, resumed, nprocs=nprocs, resume=1, restart_file=restart)
    assert "Resetting global state of Fix seam Style periodic/sector" in output
    assert crossings > 0
    assert _max_relative_difference(resumed, whole) < 1e-9


def test_seam_contacts_reported_once_and_positions_wrapped(liggghts, scenes):
    out, _, _ = _sector(liggghts, scenes, 90.0, 1, "willett", "s-contacts")
    ring = scenes["ring"][90.0, "willett"]

    def contacts(path):
        text = open(path + ".contacts").read().split("ITEM: TIMESTEP")[-1].splitlines()
        head = next(k for k, line in enumerate(text) if line.startswith("ITEM: ENTRIES"))
        return np.array([[float(v) for v in line.split()] for line in text[head + 1:] if line.strip()]).reshape(-1, 12)

    mine, full = contacts(out), contacts(ring)
    assert len(mine) > 0 and 4 * len(mine) == len(full)
    pairs = {tuple(sorted(p)) for p in mine[:, 6:8].astype(int)}
    assert len(pairs) == len(mine)
    angle_j = np.degrees(np.arctan2(mine[:, 4], mine[:, 3]))
    angle_i = np.degrees(np.arctan2(mine[:, 1], mine[:, 0]))
    assert ((angle_i < 0) | (angle_i > 90) | (angle_j < 0) | (angle_j > 90)).any(), "no seam pair at the end"
    grains, names = compare.last_snapshot(out)
    phi = np.degrees(np.arctan2(grains[:, names.index("y")], grains[:, names.index("x")]))
    # Wrapped at every re-neighbouring; in between a grain moves by less than half the skin.
    slack = np.degrees(0.5 * 0.0004 / 0.010)
    assert phi.min() > -slack and phi.max() < 90 + slack


def _deck(tmp_path, replacements):
    text = open(sc.DECK).read()
    for old, new in replacements:
        assert old in text, old
        text = text.replace(old, new)
    path = tmp_path / "in.bad"
    path.write_text(text)
    return str(path)


SEAM_FIX = "fix seam all periodic/sector axis z center 0 0 start ${start} angle ${sector} inner ${r_in}"
BAD = {
    "processor-grid": ([("processors    1 1 *", "processors    2 1 1")], {}, 2,
                       "processor grid 2 1 1 is not supported: decompose along the axis only"),
    "periodic-x": ([("boundary      f f f", "boundary      p f f")], {}, 1, "x and y must not be periodic"),
    "too-narrow": ([], {"sector": 6}, 1, "sector too narrow for the ghost cutoff"),
    "angle-range": ([], {"sector": 200}, 1, "angle = 200 deg is outside (0, 180]"),
    "missing-inner": ([(" inner ${r_in} map_history", " map_history")], {}, 1, "missing inner"),
    "axis": ([("periodic/sector axis z", "periodic/sector axis x")], {}, 1, "axis must be z"),
    "group": ([("fix seam all periodic/sector axis", "fix seam first periodic/sector axis"),
               ("neighbor      ${skin} bin", "group first id 1\nneighbor      ${skin} bin")], {}, 1,
              "the group must be 'all'"),
    "newton-on": ([("newton        off", "newton        on"), ("tangential history", "tangential no_history"),
                   ("rolling_friction epsd2", "")], {}, 1, "needs 'newton off'"),
    "grain-inside-inner": ([(SEAM_FIX, SEAM_FIX.replace("${r_in}", "0.0296"))], {}, 1,
                           "inside inner = 0.0296 m"),
    "zbalance-value": ([(SEAM_FIX, SEAM_FIX + " zbalance maybe")], {}, 1,
                       "zbalance must be yes, no or work (got 'maybe')"),
}


@pytest.mark.parametrize("name", sorted(BAD))
def test_bad_setup_stops_with_its_error(liggghts, scenes, tmp_path, name):
    replacements, variables, nprocs, message = BAD[name]
    deck = _deck(tmp_path, replacements)
    data = os.path.join(scenes["grains"][90.0, 1], "sector.data")
    v = {"here": os.path.dirname(sc.DECK), "data": data, "sector": 90, "out": str(tmp_path / "x.txt"), "steps": 10}
    v.update(variables)
    proc = sc.run_cases.run_deck(liggghts, deck, v, str(tmp_path), nprocs=nprocs, check=False)
    assert proc.returncode != 0
    assert "ERROR" in proc.stdout and message in proc.stdout, proc.stdout[-2000:]


def test_restart_with_a_different_sector_is_refused(liggghts, scenes, tmp_path):
    data = os.path.join(scenes["grains"][90.0, 1], "sector.data")
    restart = str(tmp_path / "s.restart")
    sc.run(liggghts, str(tmp_path), data, 90, str(tmp_path / "a.txt"), restart_at=10, restart_file=restart, steps=20)
    deck = _deck(tmp_path, [('"fix seam all periodic/sector map_history ${map_history}"',
                             '"fix seam all periodic/sector axis z center 0 0 start 0 angle 45 inner 0.01"')])
    v = {"here": os.path.dirname(sc.DECK), "sector": 90, "out": str(tmp_path / "b.txt"), "steps": 20,
         "resume": 1, "restart_file": restart}
    proc = sc.run_cases.run_deck(liggghts, deck, v, str(tmp_path), check=False)
    assert proc.returncode != 0
    assert "differs from the restart file's" in proc.stdout, proc.stdout[-2000:]


@pytest.mark.parametrize("atom_style,extra", [("ellipsoid", ""), ("atomic", "mass 1 1.0")], ids=["ellipsoid", "atomic"])
def test_grains_it_cannot_map_are_refused(liggghts, tmp_path, atom_style, extra):
    """Particle kinds without a radius and an angular velocity (the sector maps spheres only)."""
    deck = tmp_path / "in.kind"
    deck.write_text("""
atom_style {style}
boundary f f f
newton off
processors 1 1 *
units si
region box block -0.04 0.04 -0.04 0.04 0 0.01 units box
create_box 1 box
{extra}
fix seam all periodic/sector axis z center 0 0 start 0 angle 90 inner 0.01
run 0
""".format(style=atom_style, extra=extra))
    proc = sc.run_cases.run_deck(liggghts, str(deck), {}, str(tmp_path), check=False)
    assert proc.returncode != 0
    assert "fix periodic/sector: needs spherical grains" in proc.stdout, proc.stdout[-2000:]
