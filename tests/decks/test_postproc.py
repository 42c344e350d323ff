"""postproc (the coarse-graining) on synthetic LIGGGHTS dumps with known answers, and its
errors on bad input. The run of a real LIGGGHTS dump is in test_splitbottom.py."""
import json
import os

import numpy as np
import pandas as pd
import pytest

import run_cases  # noqa: F401  (puts the repository on sys.path)
from postproc import cli, fields, fit, grid, read

GEOMETRY = {"R_i": 0.015, "R_s": 0.030, "R_o": 0.045, "H": 0.020}
DT = 1e-5
RHO = 2000.0


def write_run(run_dir, snapshots, contacts=None, window=(0.0, 1.0), f_rot=0.1):
    """A run directory as in.splitbottom writes it: particle dumps (+ pair contact dumps)."""
    os.makedirs(run_dir, exist_ok=True)
    info = {"scene": "synthetic", "model": "dry", "model_params": {}, "geometry": GEOMETRY,
            "f_rot": f_rot, "density": RHO, "mean_radius": 1e-3, "dt": DT, "window": list(window),
            "dt_out": 0.1, "types": {"free": 1, "glued": 2, "wall": 3},
            "contact_columns": ["x1", "y1", "z1", "x2", "y2", "z2", "id1", "id2", "periodic",
                                "fx", "fy", "fz", "delta", "cx", "cy", "cz"],
            "wall_contact_columns": ["cx", "cy", "cz", "x", "y", "z", "mesh", "tri", "id", "fx", "fy", "fz", "delta"]}
    with open(os.path.join(run_dir, "run_info.json"), "w") as f:
        json.dump(info, f)
    for k, frame in enumerate(snapshots):
        step = 1000 * (k + 1)
        with open(os.path.join(run_dir, "particles.{}.dump".format(step)), "w") as f:
            f.write("ITEM: TIMESTEP\n{}\nITEM: NUMBER OF ATOMS\n{}\nITEM: BOX BOUNDS ff ff ff\n"
                    "-1 1\n-1 1\n-1 1\nITEM: ATOMS {}\n".format(step, len(frame), " ".join(frame.columns)))
            np.savetxt(f, frame.to_numpy(), fmt="%.17g")
        if contacts is not None:
            c = contacts[k]
            with open(os.path.join(run_dir, "contacts.{}.dump".format(step)), "w") as f:
                f.write("ITEM: TIMESTEP\n{}\nITEM: NUMBER OF ENTRIES\n{}\nITEM: BOX BOUNDS ff ff ff\n"
                        "-1 1\n-1 1\n-1 1\nITEM: ENTRIES {}\n".format(
                            step, len(c), " ".join("c_pgl[{}]".format(i + 1) for i in range(c.shape[1]))))
                np.savetxt(f, c, fmt="%.17g")
    return info


def grains(n, seed, velocity):
    """n grains uniformly in the annulus of GEOMETRY below H, velocity(x, y, z) -> (vx, vy, vz)."""
    rng = np.random.default_rng(seed)
    r = np.sqrt(rng.uniform(GEOMETRY["R_i"] ** 2, GEOMETRY["R_o"] ** 2, n))
    psi = rng.uniform(0, 2 * np.pi, n)
    x, y, z = r * np.cos(psi), r * np.sin(psi), rng.uniform(0, GEOMETRY["H"], n)
    vx, vy, vz = velocity(x, y, z)
    radius = np.full(n, 1e-3)
    return pd.DataFrame({"id": np.arange(1, n + 1), "type": np.ones(n), "x": x, "y": y, "z": z,
                         "vx": vx, "vy": vy, "vz": vz, "omegax": 0 * x, "omegay": 0 * x, "omegaz": 0 * x,
                         "radius": radius, "mass": RHO * 4 / 3 * np.pi * radius ** 3})


def run_cli(run_dir, out, *extra):
    cli.main([str(run_dir), "--out", str(out)] + list(extra))
    name = os.path.basename(os.path.normpath(str(run_dir)))
    table = pd.read_csv(os.path.join(str(out), name, "fields.csv"))
    summary = json.load(open(os.path.join(str(out), name, "summary.json")))
    return table, summary


def test_rigid_rotation(tmp_path):
    omega = 0.7
    frames = [grains(20000, s, lambda x, y, z: (-omega * y, omega * x, 0 * z)) for s in (1, 2)]
    write_run(tmp_path / "run", frames)
    table, summary = run_cli(tmp_path / "run", tmp_path / "out")
    inner = table[table["n_samples"] > 50]
    np.testing.assert_allclose(inner["omega"], omega, rtol=1e-9)
    assert np.nanmax(inner["strain_rate"]) < 1e-9
    for column in ("r", "z", "solid_fraction", "density", "omega", "strain_rate", "p", "tau",
                   "viscosity", "inertial_number", "n_samples"):
        assert column in table.columns
    assert set(summary) >= {"geometry", "f_rot", "shear_band", "yield_locus", "inputs"}


def test_erf_profile_is_recovered(tmp_path):
    r_c, w, f_rot = 0.031, 0.006, 0.1
    wall = 2 * np.pi * f_rot

    def velocity(x, y, z):
        r = np.hypot(x, y)
        om = wall * fit.erf_profile(r, r_c, w)
        return -om * y, om * x, 0 * z

    write_run(tmp_path / "run", [grains(60000, 3, velocity)], f_rot=f_rot)
    _, summary = run_cli(tmp_path / "run", tmp_path / "out", "--dr", "2.5e-3", "--dz", "5e-3")
    band = pd.DataFrame(summary["shear_band"])
    assert len(band) >= 3
    # bin averages of a curved profile: within a small fraction of the 2.5 mm bin
    assert np.abs(band["R_c"] - r_c).max() < 0.05 * 2.5e-3
    assert np.abs(band["W"] - w).max() < 0.1 * 2.5e-3


@pytest.mark.parametrize("backend", ["numpy", "compiled"])
@pytest.mark.parametrize("kernel", ["bins", "gauss", "lucy"])
def test_mass_is_conserved(kernel, backend):
    g = grid.Grid(GEOMETRY["R_i"], GEOMETRY["R_o"], 1.5 * GEOMETRY["H"], 2.5e-3, 2.5e-3, kernel=kernel,
                  width=1.2e-3, backend=backend)
    cg = fields.CoarseGrainer(g)
    frame = grains(5000, 4, lambda x, y, z: (0 * x, 0 * x, 0 * x))
    # keep the centres a cutoff (3.35 widths for Lucy) inside the grid: no kernel weight is cut off
    r = np.hypot(frame["x"], frame["y"])
    frame = frame[(r > GEOMETRY["R_i"] + 5e-3) & (r < GEOMETRY["R_o"] - 5e-3) & (frame["z"] > 5e-3)]
    cg.add_particles(frame)
    table = cg.fields(RHO, 2e-3, min_samples=0)
    total = np.nansum(table["density"] * table["volume"])
    assert total == pytest.approx(frame["mass"].sum(), rel=1e-12)


def test_isotropic_load_gives_pressure_from_contact_forces():
    """Short contacts along e_r, e_psi and e_z at each cell centre, each with force F along its
    branch of length L: sigma = diag(F L) * count / V, so p = count F L / V."""
    g = grid.Grid(GEOMETRY["R_i"], GEOMETRY["R_o"], GEOMETRY["H"], 5e-3, 5e-3)
    cg = fields.CoarseGrainer(g)
    force, length, per_cell = 2e-3, 1e-4, 7
    starts, ends, forces = [], [], []
    rng = np.random.default_rng(5)
    for rc in g.r:
        for zc in g.z:
            for psi in rng.uniform(0, 2 * np.pi, per_cell):
                centre = np.array([rc * np.cos(psi), rc * np.sin(psi), zc])
                for e in (np.array([np.cos(psi), np.sin(psi), 0]), np.array([-np.sin(psi), np.cos(psi), 0]),
                          np.array([0, 0, 1.0])):
                    starts.append(centre - 0.5 * length * e)
                    ends.append(centre + 0.5 * length * e)
                    forces.append(force * e)
    cg.add_branches(np.array(starts), np.array(ends), np.array(forces))
    cg.add_particles(grains(3000, 6, lambda x, y, z: (0 * x, 0 * x, 0 * x)))  # at rest: no kinetic part
    table = cg.fields(RHO, 2e-3, min_samples=0)
    expected = per_cell * force * length / table["volume"]
    # 1e-5: the e_psi branches are straight chords, their sample points see e_psi turn by L/r
    np.testing.assert_allclose(table["p"], expected, rtol=1e-5)
    np.testing.assert_allclose(table["sigma_rr"], expected, rtol=1e-5)
    np.testing.assert_allclose(table["sigma_zz"], expected, rtol=1e-5)
    assert np.all(np.abs(table["tau"]) < 1e-6 * expected)


def test_linear_yield_locus_is_recovered():
    rng = np.random.default_rng(7)
    p = rng.uniform(50, 500, 200)
    table = pd.DataFrame({"p": p, "tau": 0.14 * p + 12.0 + rng.normal(0, 0.5, p.size),
                          "strain_rate": rng.uniform(0.1, 1.0, p.size)})
    table.loc[:20, "strain_rate"] = 0.01  # below the threshold: left out
    locus = fit.yield_locus(table, 0.08)
    assert locus["n_cells"] == p.size - 21
    assert abs(locus["mu_m"] - 0.14) < 3 * locus["mu_m_err"] and locus["mu_m_err"] < 0.005
    assert abs(locus["c"] - 12.0) < 3 * locus["c_err"]
    dry = fit.yield_locus(table.assign(tau=0.14 * p), 0.08)
    assert dry["mu_m_origin"] == pytest.approx(0.14) and abs(dry["c"]) < 1e-9


def test_empty_cells_are_masked_not_zero(tmp_path):
    frame = grains(3000, 8, lambda x, y, z: (0 * x, 0 * x, 0 * x))
    write_run(tmp_path / "run", [frame[frame["z"] < 0.01]])  # nothing above 10 mm
    table, _ = run_cli(tmp_path / "run", tmp_path / "out")
    high = table[table["z"] > 0.015]
    assert len(high) and high["density"].isna().all() and (high["n_samples"] == 0).all()


def _write(path, text):
    with open(path, "w") as f:
        f.write(text)


@pytest.mark.parametrize("text,message", [
    ("garbage\n", "no 'ITEM: TIMESTEP' line"),
    ("ITEM: TIMESTEP\n1000\nITEM: NUMBER OF ATOMS\n3\nITEM: ATOMS id x\n1 0.1\n2 0.2\n", "truncated: 2 rows of 3"),
    ("ITEM: TIMESTEP\n1000\nITEM: NUMBER OF ATOMS\n1\nITEM: ATOMS\n1 0.1\n", "names no columns"),
    ("ITEM: TIMESTEP\n1000\nITEM: NUMBER OF ATOMS\n1\nITEM: ATOMS id x\n1 abc\n", "not a number"),
    ("ITEM: TIMESTEP\n1000\nITEM: NUMBER OF ATOMS\n1\n", "no 'ITEM: ATOMS' or 'ITEM: ENTRIES' header"),
])
def test_malformed_dumps_name_the_file_and_the_problem(tmp_path, text, message):
    path = tmp_path / "particles.1000.dump"
    _write(path, text)
    with pytest.raises(read.DumpError) as err:
        list(read.iter_snapshots(str(path)))
    assert str(path) in str(err.value) and message in str(err.value)


def test_missing_columns_and_empty_window(tmp_path):
    frame = grains(100, 9, lambda x, y, z: (0 * x, 0 * x, 0 * x))
    write_run(tmp_path / "run", [frame.drop(columns=["mass"])])
    with pytest.raises(SystemExit) as err:
        cli.main([str(tmp_path / "run"), "--out", str(tmp_path / "out")])
    assert "lacks the columns ['mass']" in str(err.value)
    write_run(tmp_path / "run2", [frame])
    with pytest.raises(SystemExit) as err:
        cli.main([str(tmp_path / "run2"), "--out", str(tmp_path / "out"), "--tmin", "5", "--tmax", "6"])
    assert "no snapshot in the time window [5.0, 6.0]" in str(err.value)


def test_many_snapshots_in_one_file(tmp_path):
    frames = [grains(500, s, lambda x, y, z: (0 * x, 0 * x, 0 * x)) for s in (10, 11)]
    write_run(tmp_path / "run", frames)
    a, b = (tmp_path / "run" / "particles.{}.dump".format(s) for s in (1000, 2000))
    joined = tmp_path / "run" / "all.dump"
    _write(joined, open(a).read() + open(b).read())
    os.remove(a)
    os.remove(b)
    snaps = list(read.iter_snapshots(str(joined)))
    assert [s for _, s, _ in snaps] == [1000, 2000] and all(len(f) == 500 for _, _, f in snaps)
    table, _ = run_cli(tmp_path / "run", tmp_path / "out")
    assert table["n_samples"].sum() == pytest.approx(1000, abs=30)  # a few centres off the grid


@pytest.mark.parametrize("backend", ["numpy", "compiled"])
def test_liquid_fields_hold_the_grains_liquid_and_split_at_the_band(tmp_path, backend):
    """Liquid migration dumps (f_liquidFilm, f_liquidBridges): the liquid per volume integrates
    to the grains' liquid; a band wetter than the rest shows as a saturation ratio above 1, and
    the CLI writes the liquid maps and the split into summary.json."""
    from postproc import liquid
    frame = grains(6000, 7, lambda x, y, z: (0 * x, 0 * x, 0 * x))
    r = np.hypot(frame["x"], frame["y"])
    wet = np.abs(r - 0.5 * (GEOMETRY["R_i"] + GEOMETRY["R_o"])) < 3e-3
    frame["f_liquidFilm"] = np.where(wet, 3e-11, 1e-11)
    frame["f_liquidBridges"] = np.where(wet, 2e-11, 0.5e-11)
    g = grid.Grid(GEOMETRY["R_i"], GEOMETRY["R_o"], 1.5 * GEOMETRY["H"], 2.5e-3, 2.5e-3, backend=backend)
    cg = fields.CoarseGrainer(g)
    cg.add_particles(frame)
    table = cg.fields(RHO, 2e-3, min_samples=0)
    in_grid = (frame["z"] < 1.5 * GEOMETRY["H"])
    for column, dumped in (("liquid_film", "f_liquidFilm"), ("liquid_bridges", "f_liquidBridges")):
        assert np.nansum(table[column] * table["volume"]) == pytest.approx(frame[dumped][in_grid].sum(), rel=1e-12)
    centre = 0.5 * (GEOMETRY["R_i"] + GEOMETRY["R_o"])
    band = pd.DataFrame({"z": [0.0, GEOMETRY["H"]], "R_c": [centre, centre], "W": [3e-3, 3e-3]})
    split = liquid.band_and_outside(table, band)
    assert split["saturation_ratio"] > 2.0
    assert split["band"]["liquid_bridges"] > split["outside"]["liquid_bridges"]
    # through the CLI (grains at rest: no band is fitted, all cells count as outside it)
    run = tmp_path / "run"
    write_run(str(run), [frame, frame])
    _, summary = run_cli(run, tmp_path / "out")
    assert "liquid" in summary and summary["liquid"]["outside"]["saturation"] > 0
    assert os.path.exists(os.path.join(str(tmp_path / "out"), "run", "liquid.png"))
