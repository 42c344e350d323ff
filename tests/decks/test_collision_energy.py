"""Free head-on collision without damping: the kinetic energy lost equals the analytic adhesive
work of one separation, f0^2/(2 k_c) or the arctan form of the Willett bridge, and converges as
the time step shrinks."""
import pytest

import run_cases

MODELS = [run_cases.LINEAR_IRREVERSIBLE, run_cases.WILLETT]
TIME_STEPS = [4e-6, 1e-6, 2.5e-7]


@pytest.mark.parametrize("model", MODELS, ids=[m["cohesion"] for m in MODELS])
def test_energy_lost_is_adhesive_work(liggghts, tmp_path, model):
    case = run_cases.case(model, "pair")
    errors = []
    for dt in TIME_STEPS:
        lost, work, gap = run_cases.run_collision(liggghts, case, dt, str(tmp_path))
        assert gap > run_cases.bond_range(case)  # the pair flew apart, the bond broke
        errors.append(abs(lost - work) / work)
    # First order in dt (the force jumps at contact): 16x smaller step, at least 8x smaller error.
    assert errors[-1] < errors[0] / 8
    assert errors[-1] < 0.01
