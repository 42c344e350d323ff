"""The split-bottom deck (inputs/in.splitbottom) on the `tiny` scene: a packing filled once,
then every model sheared from it; the same under mpirun -np 2; a 90 degree periodic sector;
bad -var values."""
import json
import os
import re
import subprocess

import numpy as np
import pandas as pd
import pytest

import run_cases
from postproc import cli, read

INPUTS = os.path.join(run_cases.ROOT, "inputs")
MODELS = ["dry", "linear_irreversible", "willett", "sjkr", "easo", "luding"]


def run_splitbottom(liggghts, workdir, nprocs=1, check=True, **variables):
    cmd = [liggghts, "-in", os.path.join(INPUTS, "in.splitbottom"), "-log", "none",
           "-var", "here", INPUTS]
    for key, value in variables.items():
        text = str(value)
        cmd += ["-var", key, " " + text if text.startswith("-") else text]
    if nprocs > 1:
        cmd = run_cases.mpi_command(nprocs) + cmd
    proc = subprocess.run(cmd, cwd=str(workdir), stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          text=True, errors="replace", env=run_cases.mpi_env())
    if check:
        assert proc.returncode == 0, proc.stdout[-3000:]
    return proc.stdout


def read_dump(path):
    """Columns by header name (postproc.dumps), as {name: array}."""
    frame = read.read_dump(path)
    return {name: frame[name].to_numpy() for name in frame.columns}


def snapshots(out, prefix):
    return read.snapshot_files(out, prefix + ".*.dump")


@pytest.fixture(scope="module")
def packing(liggghts, tmp_path_factory):
    """The tiny scene's settled packing, filled once (dry) for all models."""
    work = tmp_path_factory.mktemp("splitbottom")
    output = run_splitbottom(liggghts, work, scene="tiny", model="dry", out=work / "fill_run",
                             packing_dir=work / "packings")
    assert "packing written to" in output
    assert "grains missing after the filling" not in output  # none inserted short or bounced out
    n_grains = int(re.search(r"(\d+) atoms\n", open(work / "packings" / "tiny_sector0.data").read()).group(1))
    return work, n_grains


def check_run(out, n_grains, min_ring=50):
    info = json.load(open(os.path.join(out, "run_info.json")))
    for key in ("scene", "model", "geometry", "f_rot", "density", "mean_radius", "dt", "window"):
        assert key in info
    parts = snapshots(out, "particles")
    contacts = snapshots(out, "contacts")
    walls = snapshots(out, "wall_contacts")
    n_expected = int(round((info["window"][1] - info["window"][0]) / info["dt_out"])) + 1
    assert len(parts) == len(contacts) == len(walls) == n_expected

    omega = 2 * np.pi * info["f_rot"]
    R_s = info["geometry"]["R_s"]
    for path in parts:
        p = read_dump(path)
        assert len(p["id"]) == n_grains  # no grain lost
        values = np.column_stack(list(p.values()))
        assert np.isfinite(values).all()
        # Glued grains outside R_s turn rigidly with the ring: v = omega z x r.
        r = np.hypot(p["x"], p["y"])
        ring = (p["type"] == 2) & (r > R_s)
        assert ring.sum() > min_ring
        # (dumps print 6 significant digits)
        np.testing.assert_allclose(p["vx"][ring], -omega * p["y"][ring], rtol=2e-5, atol=1e-9)
        np.testing.assert_allclose(p["vy"][ring], omega * p["x"][ring], rtol=2e-5, atol=1e-9)
        fixed = (p["type"] == 2) & (r < R_s - 2 * info["r_max"])
        assert np.all(p["vx"][fixed] == 0) and np.all(p["vy"][fixed] == 0)
    for path in contacts:
        c = read_dump(path)
        assert len(c) == len(info["contact_columns"])
        assert len(c["c_pgl[1]"]) > 100
    for path in walls:
        w = read_dump(path)
        assert len(w) == len(info["wall_contact_columns"])
    return info


def probe_ratio(output):
    """Last value of the thermo column c_w_probe: omega of the free grains above the ring."""
    rows = re.findall(r"^\s+\d+\s+[-\d.e+]+\s+[-\d.e+]+\s+\d+\s+\d+\s+([-\d.e+]+)\s*$", output, re.M)
    return float(rows[-1])


@pytest.mark.parametrize("model", MODELS)
def test_every_model_shears_the_tiny_scene(liggghts, packing, model):
    work, n_grains = packing
    out = work / model
    output = run_splitbottom(liggghts, work, scene="tiny", model=model, fill=0, out=out,
                             packing_dir=work / "packings")
    assert "whitelist" not in output
    info = check_run(str(out), n_grains)
    # The glued bottom drags the grains above it (friction 0.01 alone would not).
    assert probe_ratio(output) > 0.7
    if model == "dry":  # postproc on a real LIGGGHTS dump
        post = work / "post"
        cli.main([str(out), "--out", str(post)])
        table = pd.read_csv(post / model / "fields.csv")
        summary = json.load(open(post / model / "summary.json"))
        for png in ("fields.png", "shear_band.png", "force_overlap.png", "yield_locus.png"):
            assert os.path.getsize(post / model / png) > 10000
        g = info["geometry"]
        low = table[(table["z"] < 5e-3) & (table["n_samples"] > 20)]
        omega = low["omega"] / (2 * np.pi * info["f_rot"])
        assert omega[low["r"] < g["R_i"] + 4e-3].mean() < 0.2  # still at the inner wall
        assert omega[low["r"] > g["R_s"] + 3e-3].mean() > 0.7  # turning above the ring
        assert (table["p"].dropna() > 0).mean() > 0.9  # compressed almost everywhere
        mass = summary["inputs"]["mass_check"]
        assert mass["field_integral"] == pytest.approx(mass["grains_on_grid"], rel=1e-9)
        band = summary["shear_band"]
        assert len(band) >= 2 and all(g["R_i"] < b["R_c"] < g["R_o"] for b in band)


def test_glued_grains_stay_out_of_wall_contacts(liggghts, packing):
    """Pins LIGGGHTS' mesh neighbour-list group rule that shear.in relies on."""
    work, _ = packing
    out = work / "dry"
    if not os.path.isdir(out):
        run_splitbottom(liggghts, work, scene="tiny", model="dry", fill=0, out=out,
                        packing_dir=work / "packings")
    p = read_dump(snapshots(str(out), "particles")[-1])
    types = dict(zip(p["id"].astype(int), p["type"].astype(int)))
    w = read_dump(snapshots(str(out), "wall_contacts")[-1])
    info = json.load(open(os.path.join(out, "run_info.json")))
    ids = w["c_wgl[{}]".format(info["wall_contact_columns"].index("id") + 1)].astype(int)
    assert all(types[i] == 1 for i in ids)


@pytest.mark.parametrize("model", ["dry", "willett"])
def test_two_ranks(liggghts, packing, model):
    work, n_grains = packing
    out = work / (model + "_mpi")
    output = run_splitbottom(liggghts, work, nprocs=2, scene="tiny", model=model, fill=0, out=out,
                             packing_dir=work / "packings")
    assert "MPI processor grid" in output and "1 by 1 by 1 MPI processor grid" not in output
    check_run(str(out), n_grains)
    assert probe_ratio(output) > 0.7


def test_resumed_run_goes_on_as_the_uninterrupted_one(liggghts, sector_packing):
    """-var restart_every / -var resume: a run cut short goes on from its last restart file.
    The tiny quarter on 2 ranks, restart files every 309 steps (one output interval), resumed
    from the one at step 927 (restart.0: 309, 618, 927 in turn): at that step the resumed run
    holds the same grains in the same state as the uninterrupted run (to the dumps' 6 digits); at the end they agree to
    what one step's tangential force on the rotating meshes leaves (LIGGGHTS keeps no mesh
    velocity in its restart files), far below the grains' motion."""
    work, n_grains = sector_packing
    full, resumed = work / "uninterrupted", work / "resumed"
    common = dict(nprocs=2, scene="tiny", model="willett", sector=90, fill=0, packing_dir=work / "packings")
    run_splitbottom(liggghts, work, out=full, restart_every=309, **common)
    assert sorted(f for f in os.listdir(full) if f.startswith("restart.")) == ["restart.0", "restart.1"]
    output = run_splitbottom(liggghts, work, out=resumed, resume=1, restart_file=full / "restart.0", **common)
    assert "resuming the shear stage from" in output and "in.splitbottom: done" in output
    assert [os.path.basename(p) for p in snapshots(str(resumed), "particles")] == \
        ["particles.927.dump", "particles.1236.dump"]
    assert json.load(open(resumed / "run_info.json"))["window"] == json.load(open(full / "run_info.json"))["window"]
    # dumps hold 6 digits: a grain mapped through the seam matches to its last digit (1e-7 m)
    for step, tolerance in ((927, 1e-6), (1236, 1e-4)):
        a, b = (into_sector(read.read_dump(str(d / "particles.{}.dump".format(step))).sort_values("id"), 90)
                for d in (full, resumed))
        assert list(a["id"]) == list(b["id"])
        moved = np.abs(a[["x", "y", "z"]].to_numpy() - b[["x", "y", "z"]].to_numpy()).max()
        assert moved <= tolerance, (step, moved)
        if step == 927:
            for columns, digits in ((["vx", "vy", "vz"], 1e-5), (["omegax", "omegay", "omegaz"], 1e-3)):
                assert np.abs(a[columns].to_numpy() - b[columns].to_numpy()).max() <= digits, columns


def into_sector(frame, degrees):
    """Grains turned into [0, degrees) about z, positions and vectors (write_restart maps a grain
    that has just crossed the seam, up to half the skin beyond it, through the seam: the same
    state)."""
    turns = np.floor(np.degrees(np.arctan2(frame["y"], frame["x"])) / degrees)
    angle = -np.radians(degrees) * turns
    c, s = np.cos(angle), np.sin(angle)
    frame = frame.copy()
    for x, y in (("x", "y"), ("vx", "vy"), ("omegax", "omegay")):
        frame[x], frame[y] = c * frame[x] - s * frame[y], s * frame[x] + c * frame[y]
    return frame


@pytest.fixture(scope="module")
def sector_packing(liggghts, tmp_path_factory):
    """The tiny scene as a 90 degree periodic sector, filled once (dry, 2 ranks)."""
    work = tmp_path_factory.mktemp("splitbottom_sector")
    output = run_splitbottom(liggghts, work, nprocs=2, scene="tiny", model="dry", sector=90,
                             out=work / "fill_run", packing_dir=work / "packings")
    assert "slabs along z cut at equal grain counts" in output
    data = open(work / "packings" / "tiny_sector90.data").read()
    return work, int(re.search(r"(\d+) atoms\n", data).group(1))


@pytest.mark.parametrize("model,nprocs", [("dry", 1), ("dry", 2), ("willett", 2)])
def test_sector_scene(liggghts, packing, sector_packing, model, nprocs):
    """A quarter of the tiny cell: a quarter of its grains, none lost, every grain (glued ones
    too, which fix move turns across the seam) in the sector, the drive works, postproc reads
    the sector from run_info.json."""
    work, n_grains = sector_packing
    assert abs(n_grains - packing[1] / 4) < 0.1 * n_grains
    out = work / "{}_np{}".format(model, nprocs)
    output = run_splitbottom(liggghts, work, nprocs=nprocs, scene="tiny", model=model, sector=90, fill=0,
                             out=out, packing_dir=work / "packings")
    info = check_run(str(out), n_grains, min_ring=10)
    assert info["periodic_sector_deg"] == 90
    assert probe_ratio(output) > 0.7
    slack = np.degrees(0.5 * 0.5 * info["r_max"] / info["geometry"]["R_i"])  # half the skin
    for path in snapshots(str(out), "particles"):
        p = read_dump(path)
        phi = np.degrees(np.arctan2(p["y"], p["x"]))
        assert phi.min() > -slack and phi.max() < 90 + slack
    if model == "dry" and nprocs == 1:
        post = work / "post"
        cli.main([str(out), "--out", str(post)])
        summary = json.load(open(post / out.name / "summary.json"))
        mass = summary["inputs"]["mass_check"]
        assert mass["field_integral"] == pytest.approx(mass["grains_on_grid"], rel=1e-9)
        table = pd.read_csv(post / out.name / "fields.csv")
        low = table[(table["z"] < 5e-3) & (table["n_samples"] > 5)]
        omega = low["omega"] / (2 * np.pi * info["f_rot"])
        assert omega[low["r"] > info["geometry"]["R_s"] + 3e-3].mean() > 0.7
        # The solid fraction is the sector's: grains / sector volume, as in the full ring.
        dense = table[(table["z"] > 2e-3) & (table["z"] < 5e-3) & (table["n_samples"] > 5)]
        assert 0.45 < dense["solid_fraction"].median() < 0.7


def test_slabs_recut_by_measured_work(liggghts, sector_packing):
    """-var zbalance work on 2 ranks: the slabs are cut again 2,000 steps into the shear (the
    comm and neighbour bins set up for the new slabs: without, the paper fill crashed in the
    neighbour build); no grain is lost and the run ends."""
    work, n_grains = sector_packing
    out = work / "zbalance_work"
    output = run_splitbottom(liggghts, work, nprocs=2, scene="tiny", model="dry", sector=90, fill=0, out=out,
                             packing_dir=work / "packings", zbalance="work", t_shear=0.05, t_avg=0.01)
    assert "slabs along z cut at equal measured work" in output and "in.splitbottom: done" in output
    check_run(str(out), n_grains, min_ring=10)


BAD = [
    ({"sector": 200}, "sector must be 0 or 360 (the full ring) or in (0, 180] degrees"),
    ({"seed": 32452843}, "seed must be a prime above 10000 other than the particle templates' seeds"),
    ({"r_min": -1e-3}, "need 0 < r_min <= r_max"),
    ({"R_s": 0.01}, "need 0 < R_i < R_s < R_o"),
    ({"R_s": 0.2}, "need 0 < R_i < R_s < R_o"),
    ({"R_i": -0.01}, "need 0 < R_i < R_s < R_o"),
    ({"f_rot": 0}, "need f_rot > 0"),
    ({"dt_frac": 3}, "dt_frac >= 5, fill_dt_frac >= 5"),
    ({"fill_dt_frac": 2}, "dt_frac >= 5, fill_dt_frac >= 5"),
    ({"model": "nosuchmodel"}, "models/nosuchmodel.in"),
    ({"scene": "nosuchscene"}, "scenes/nosuchscene.in"),
]


@pytest.mark.parametrize("override,message", BAD, ids=["-".join(map(str, o.items())) for o, _ in BAD])
def test_bad_var_stops_before_any_run(liggghts, tmp_path, override, message):
    variables = dict(scene="tiny", out=tmp_path / "out", packing_dir=tmp_path / "packings")
    variables.update(override)
    output = run_splitbottom(liggghts, tmp_path, check=False, **variables)
    assert "ERROR" in output and message in output, output[-2000:]
    assert "Setting up run" not in output


def test_vtk_output(liggghts, packing):
    work, _ = packing
    out = work / "vtk"
    run_splitbottom(liggghts, work, scene="tiny", model="dry", fill=0, vtk=1, out=out,
                    packing_dir=work / "packings")
    files = os.listdir(out)
    assert any(f.startswith("particles_") and f.endswith(".vtk") for f in files)
    assert any(f.startswith("mesh_") and f.endswith(".vtk") for f in files)
