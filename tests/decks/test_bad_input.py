"""Bad input stops LIGGGHTS with an error that names the property and its allowed range, and
the error line reaches a pipe (the launcher's stdout is line-buffered)."""
import os
import shutil

import pytest

import run_cases

LI = run_cases.LINEAR_IRREVERSIBLE
W = run_cases.WILLETT

OUT_OF_RANGE = [
    (LI, {"f0": 0}, "property maxAdhesiveForce (f0, N) must be > 0 for every type pair"),
    (LI, {"f0": -0.001}, "property maxAdhesiveForce (f0, N) must be > 0"),
    (LI, {"kc": 0}, "property adhesionStiffness (k_c, N/m) must be > 0"),
    (LI, {"kc": -5}, "property adhesionStiffness (k_c, N/m) must be > 0"),
    (W, {"Vb": -1e-12}, "property liquidBridgeVolume (V_b, m^3) must be >= 0"),
    (W, {"gamma": 0}, "property surfaceTension (gamma, N/m) must be > 0"),
    (W, {"gamma": -0.02}, "property surfaceTension (gamma, N/m) must be > 0"),
    (W, {"theta": 90}, "property contactAngle (theta, degrees) must be in [0, 90) degrees"),
    (W, {"theta": -5}, "property contactAngle (theta, degrees) must be in [0, 90) degrees"),
]


def _run_failing(liggghts, case, workdir, here=None, **extra):
    variables = {k: case[k] for k in run_cases.DECK_VARS if k in case}
    variables.update(out=os.path.join(workdir, "curve.txt"), **extra)
    if here:
        variables["here"] = here
    proc = run_cases.run_deck(liggghts, "in.force_curve", variables, workdir, check=False)
    assert proc.returncode != 0
    return proc.stdout


@pytest.mark.parametrize("model,override,message", OUT_OF_RANGE,
                         ids=["{}-{}".format(m["cohesion"], "-".join("{}={}".format(*kv) for kv in o.items()))
                              for m, o, _ in OUT_OF_RANGE])
def test_out_of_range_property(liggghts, tmp_path, model, override, message):
    case = run_cases.case(model, "pair", **override)
    output = _run_failing(liggghts, case, str(tmp_path))
    assert "ERROR" in output and message in output, output[-2000:]


MISSING = [(LI, "maxAdhesiveForce"), (LI, "adhesionStiffness"), (W, "liquidBridgeVolume"),
           (W, "surfaceTension"), (W, "contactAngle")]


@pytest.mark.parametrize("model,prop", MISSING, ids=[p for _, p in MISSING])
def test_missing_property(liggghts, tmp_path, model, prop):
    # A copy of the decks whose cohesion file lacks the fix that defines the property.
    here = tmp_path / "decks"
    shutil.copytree(run_cases.HERE, str(here), ignore=shutil.ignore_patterns("*.py", "__pycache__"))
    include = here / "cohesion_{}.in".format(model["cohesion"])
    lines = include.read_text().splitlines()
    kept = [l for l in lines if not (l.startswith("fix ") and " {} ".format(prop) in l)]
    assert len(kept) == len(lines) - 1
    include.write_text("\n".join(kept) + "\n")
    output = _run_failing(liggghts, run_cases.case(model, "pair"), str(tmp_path), here=str(here))
    assert "ERROR" in output and "storing value(s) for {}".format(prop) in output, output[-2000:]


@pytest.mark.parametrize("model", [LI, W], ids=["linear_irreversible", "willett"])
def test_primitive_wall_beyond_skin(liggghts, tmp_path, model):
    """A primitive wall only sees particles within the neighbor skin: a longer bond is refused."""
    here = tmp_path / "decks"
    shutil.copytree(run_cases.HERE, str(here), ignore=shutil.ignore_patterns("*.py", "__pycache__"))
    target = here / "target_plane.in"
    target.write_text(target.read_text().replace("neighbor      $(1.2*v_range+1e-4) bin", "neighbor 1e-6 bin"))
    output = _run_failing(liggghts, run_cases.case(model, "plane"), str(tmp_path), here=str(here))
    assert "bonds to the primitive wall of fix wall (atom type 2) reach" in output
    assert "within the neighbor skin (1e-06 m)" in output


def test_bond_beyond_registered_range(liggghts, tmp_path):
    """A particle that shrinks after init (here `set diameter` and `run ... pre no`, which skips
    the re-init) would need a longer contact distance than was registered: a clear error on the
    rank that sees it (Error::one, MPI_Abort), not a silently dropped bridge."""
    deck = tmp_path / "in.shrink"
    deck.write_text("""
include {setup}
region box block -0.01 0.01 -0.01 0.01 -0.01 0.01 units box
create_box 1 box
neighbor 2e-4 bin
neigh_modify delay 0
fix m1 all property/global kn peratomtypepair 1 100
fix m2 all property/global kt peratomtypepair 1 100
fix m3 all property/global gamman_abs peratomtypepair 1 0
fix m4 all property/global gammat_abs peratomtypepair 1 0
fix m5 all property/global coefficientFriction peratomtypepair 1 0.5
fix m6 all property/global liquidBridgeVolume peratomtypepair 1 42e-12
fix m7 all property/global surfaceTension scalar 0.02
fix m8 all property/global contactAngle peratomtype 20
pair_style gran model hooke/stiffness tangential history cohesion willett/capillary absolute_damping on
pair_coeff * *
timestep 1e-6
create_atoms 1 single 0 0 -0.003 units box
create_atoms 1 single 0 0 0.003 units box
set atom * diameter 0.006 density 2500
fix nve all nve/sphere
run 0
set atom * diameter 2e-5
set atom 1 vz 0.5
run 20000 pre no
""".format(setup=run_cases.GRANULAR_SETUP))
    import subprocess
    proc = subprocess.run([liggghts, "-in", str(deck), "-log", "none"], cwd=str(tmp_path),
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                          errors="replace", env=run_cases.mpi_env())
    assert proc.returncode != 0
    assert "ERROR on proc 0: cohesion willett/capillary: a new bond has rupture distance" in proc.stdout, proc.stdout[-2000:]
    assert "contact_distance_factor" in proc.stdout


@pytest.mark.parametrize("divisions,warned", [(8, True), (25, False)], ids=["t_c/8", "t_c/25"])
def test_step_beyond_the_contact_distance_reserve_is_warned(liggghts, tmp_path, divisions, warned):
    """A 0.5 m/s impact of 4.2 nl bridges: at t_c/8 a step (40 um) exceeds the 10% by which the
    contact distance reaches beyond s_crit (19 um), so the rupture can be missed: one warning
    that says so and names a factor; at the decks' t_c/25 (13 um) none."""
    t_c = 6.43e-4  # s: pi sqrt(m*/k) of two 1 mm grains of density 2000 on k = 100 N/m
    dt = t_c / divisions
    variables = dict(cohesion="willett", Vb=4.2e-12, target="pair", dt=dt, nsteps=int(6e-3 / dt),
                     out=str(tmp_path / "impact.txt"))
    output = run_cases.run_deck(liggghts, "in.impact", variables, str(tmp_path)).stdout
    message = "a bonded pair moves"
    assert (message in output) == warned, output[-2000:]
    if warned:
        assert output.count(message) == 1 and "beyond its rupture distance" in output
        assert "neigh_modify contact_distance_factor" in output
