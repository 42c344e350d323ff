"""The same two-particle curve under `mpirun -np 2` with the pair straddling the processor
boundary or migrating across it while bonded, and across write_restart/read_restart in the
middle of a bond."""
import numpy as np
import pytest

import run_cases
from postproc import force_curve

MODELS = [run_cases.LINEAR_IRREVERSIBLE, run_cases.WILLETT]


def _ids(models):
    return [m["cohesion"] for m in models]


@pytest.mark.parametrize("model", MODELS, ids=_ids(MODELS))
@pytest.mark.parametrize("layout", ["straddle", "migrate"])
def test_two_ranks_give_the_same_curve(liggghts, tmp_path, model, layout):
    case = run_cases.case(model, "pair", r1=1.4e-3, r2=0.75e-3)
    serial, _ = run_cases.run_force_curve(liggghts, case, str(tmp_path / "serial"))
    # Grid 1 1 2 splits the box at z = zshift. straddle: at z = 0, the target particle (below)
    # and the mover (above) live on different ranks for the whole run and see each other as
    # ghosts. migrate: half-way into the bond's range above the target, so the mover crosses to
    # the target's rank, with its bond, while bonded, and back.
    zshift = 0.0 if layout == "straddle" else case["r2"] + 0.5 * run_cases.bond_range(case)
    parallel, output = run_cases.run_force_curve(liggghts, case, str(tmp_path / "mpi"), nprocs=2,
                                                 procs="1 1 2", zshift=zshift)
    assert "1 by 1 by 2 MPI processor grid" in output
    a, b = force_curve.load_curve(serial), force_curve.load_curve(parallel)
    assert len(a) == len(b)
    np.testing.assert_array_equal(a.to_numpy(), b.to_numpy())
    if layout == "migrate":  # the mover did cross the split while bonded
        table = force_curve.compare(a, case)
        z = a["z_mover"].to_numpy()
        crossing = np.flatnonzero(np.diff(np.sign(z - zshift)) != 0)
        assert table["bonded"].iloc[crossing].sum() >= 2


@pytest.mark.parametrize("model", MODELS, ids=_ids(MODELS))
@pytest.mark.parametrize("target", ["pair", "plane"])
def test_restart_mid_bond_gives_the_same_curve(liggghts, tmp_path, model, target):
    case = run_cases.case(model, target)
    whole, _ = run_cases.run_force_curve(liggghts, case, str(tmp_path / "whole"))
    table = force_curve.compare(force_curve.load_curve(whole), case)
    # Split in the middle of the first stretch of a bond across a gap.
    stretch = table[(table["delta"] < 0) & table["bonded"]]
    split = int(stretch["step"].iloc[len(stretch) // 4])

    work = tmp_path / "split"
    restart = str(work / "mid.restart")
    first, _ = run_cases.run_force_curve(liggghts, dict(case, name="first"), str(work),
                                         restart_at=split, restart_file=restart)
    second, _ = run_cases.run_force_curve(liggghts, dict(case, name="second"), str(work),
                                          resume=1, restart_file=restart)
    joined = np.vstack([force_curve.load_curve(first).to_numpy(), force_curve.load_curve(second).to_numpy()])
    np.testing.assert_array_equal(joined, force_curve.load_curve(whole).to_numpy())
    assert force_curve.load_curve(second)["fz_mover"].iloc[0] < 0  # resumed while bonded


@pytest.mark.parametrize("target", ["pair", "plane"])
def test_a_type_pair_made_dry_between_runs_loses_its_bridges(liggghts, tmp_path, target):
    """willett/capillary computes a bridge's constants from the present run's properties: resumed
    in the middle of the first press, bridged, with V_b = 0 for the type pair, the contact is the
    bare spring from the first step on (no bridge's pull, no NaN), and so is everything after.
    (Resumed on the gap instead, the pair would leave LIGGGHTS' list, and its history, before it
    touches again: that would not test the model.)"""
    case = run_cases.case(run_cases.WILLETT, target)
    whole, _ = run_cases.run_force_curve(liggghts, case, str(tmp_path / "whole"))
    table = force_curve.compare(force_curve.load_curve(whole), case)
    press = table[(table["delta"] > 0) & table["bonded"]]
    split = int(press["step"].iloc[len(press) // 4])

    work = tmp_path / "split"
    restart = str(work / "mid.restart")
    run_cases.run_force_curve(liggghts, dict(case, name="first"), str(work), restart_at=split, restart_file=restart)
    dry = dict(case, name="second", Vb=0.0)
    second, _ = run_cases.run_force_curve(liggghts, dry, str(work), resume=1, restart_file=restart,
                                          path_Vb=case["Vb"])
    frame = force_curve.load_curve(second)
    assert np.isfinite(frame.to_numpy()).all()
    delta = force_curve.overlap(frame, target, case["r2"], case["r1"])
    measured = frame["fz_mover"].to_numpy()
    assert delta[0] > 0 and (delta <= 0).any()  # resumed in contact, then apart
    assert (measured[delta <= 0] == 0.0).all()
    # (The overlap is computed from positions printed to 15 digits: 1e-14 N at the smallest.)
    np.testing.assert_allclose(measured[delta > 0], case["kn"] * delta[delta > 0], rtol=1e-9, atol=1e-13)
