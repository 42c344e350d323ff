"""The same two-particle curve under `mpirun -np 2` with the pair straddling the processor
boundary, and across write_restart/read_restart in the middle of a bond."""
import os
import shutil
import subprocess

import numpy as np
import pytest

import run_cases
from postproc import force_curve

MODELS = [run_cases.LINEAR_IRREVERSIBLE, run_cases.WILLETT]


def _ids(models):
    return [m["cohesion"] for m in models]


@pytest.mark.skipif(shutil.which("mpirun") is None, reason="needs mpirun (openmpi-bin)")
@pytest.mark.parametrize("model", MODELS, ids=_ids(MODELS))
def test_two_ranks_give_the_same_curve(liggghts, tmp_path, model):
    case = run_cases.case(model, "pair", r1=1.4e-3, r2=0.75e-3)
    serial, _ = run_cases.run_force_curve(liggghts, case, str(tmp_path / "serial"))
    # Grid 1 1 2 splits the box at z = 0: the target particle (below) and the mover (above)
    # live on different ranks and see each other as ghosts.
    parallel, output = run_cases.run_force_curve(liggghts, case, str(tmp_path / "mpi"), nprocs=2,
                                                 procs="1 1 2")
    assert "1 by 1 by 2 MPI processor grid" in output
    a, b = force_curve.load_curve(serial), force_curve.load_curve(parallel)
    assert len(a) == len(b)
    np.testing.assert_array_equal(a.to_numpy(), b.to_numpy())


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
