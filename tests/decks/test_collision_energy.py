"""Free head-on collision without damping: the kinetic energy lost equals the analytic adhesive
work of one separation, f0^2/(2 k_c) or the arctan form of the Willett bridge. With the styles'
event correction (default) the error falls as dt^2; without it (event_correction off) as dt,
because the force jumps (or kinks) inside a step. Each step size is run with the contact at
four places within a step, and the worst is taken."""
import pytest

import run_cases

MODELS = [run_cases.LINEAR_IRREVERSIBLE, run_cases.WILLETT]
TIME_STEPS = [4e-6, 1e-6, 2.5e-7]
PHASES = [0.13, 0.37, 0.61, 0.89]  # where in a step the pair touches
SPEED = 0.5  # m/s, in.collision's default


def worst_error(liggghts, workdir, case, dt, correction):
    worst = 0.0
    for phase in PHASES:
        gap0 = 1e-5 + phase * SPEED * dt
        lost, work, gap = run_cases.run_collision(liggghts, case, dt, workdir, gap0=gap0, event_correction=correction)
        assert gap > run_cases.bond_range(case)  # the pair flew apart, the bond broke
        worst = max(worst, abs(lost - work) / work)
    return worst


@pytest.mark.parametrize("model", MODELS, ids=[m["cohesion"] for m in MODELS])
def test_energy_lost_is_adhesive_work(liggghts, tmp_path, model):
    case = run_cases.case(model, "pair")
    off = [worst_error(liggghts, str(tmp_path), case, dt, "off") for dt in TIME_STEPS]
    on = [worst_error(liggghts, str(tmp_path), case, dt, "on") for dt in TIME_STEPS]
    # 16 times smaller step: without the correction about 16 times smaller error (first order),
    # with it more than 60 times (second order: 256; at 4 us the normal spring's own kink at
    # contact, second order too, adds to the kinetic energy).
    assert 8 < off[0] / off[-1] < 32
    assert on[0] / on[-1] > 60
    assert on[-1] < 1e-4 and on[-1] < off[-1] / 20
