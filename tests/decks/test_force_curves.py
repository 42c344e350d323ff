"""Force-separation curves through LIGGGHTS against the closed forms (WCPT7 2014, eqs. 5-10):
two particles of equal and unequal radii, a primitive plane wall and an STL mesh wall, each
driven through approach, press, retract past rupture, approach again, press, retract. Also with
the walls of the grains' own atom type (as in LIGGGHTS' tutorials), and through LIGGGHTS'
generic contact model (a rolling friction model without an optimized variant)."""
import numpy as np
import pytest

import run_cases
from postproc import force_curve

CASES = run_cases.curve_cases()
ONE_TYPE = [run_cases.case(m, t, wall_type=1) for m in (run_cases.LINEAR_IRREVERSIBLE, run_cases.WILLETT)
            for t in ("plane", "mesh")]
GENERIC = [run_cases.case(m, t, rolling="cdt") for m in (run_cases.LINEAR_IRREVERSIBLE, run_cases.WILLETT)
           for t in ("pair", "mesh")]


@pytest.mark.parametrize("case", CASES + ONE_TYPE + GENERIC, ids=[c["name"] for c in CASES + ONE_TYPE + GENERIC])
def test_curve_matches_closed_form(liggghts, tmp_path, case):
    path, output = run_cases.run_force_curve(liggghts, case, str(tmp_path))
    generic = case.get("rolling", "off") != "off"
    assert ("not located in any whitelist" in output) == generic, "optimized and generic variants mixed up"
    table = force_curve.compare(force_curve.load_curve(path), case)

    smooth = table[table["smooth"]]
    assert smooth[~smooth["event"]]["rel_err"].max() < 1e-9
    # Event steps (bond formed, contact left or regained, rupture): the correction's force, whose
    # interpolated time depends on the previous gap, known here to the printed 15 digits.
    events = smooth[smooth["event"]]
    assert len(events) >= 4 and events["rel_err"].max() < 1e-7
    # Only the few samples that land on contact or rupture (to within 1 pm), and the sample after
    # each, are left out.
    assert (~table["smooth"]).sum() <= 16

    # The path really exercises every branch: two bonds (one per contact), each broken.
    bonded = table["bonded"].to_numpy().astype(int)
    assert np.count_nonzero(np.diff(bonded) == 1) == 2
    assert np.count_nonzero(np.diff(bonded) == -1) == 2
    gap_bonded = smooth[(smooth["delta"] < 0) & smooth["bonded"]]
    assert len(gap_bonded) > 100 and (gap_bonded["measured"] < 0).all()
    # Re-approach after rupture: no force until the pair touches again (after the rupture step,
    # which carries the event correction's impulse).
    first_break = np.flatnonzero(np.diff(bonded) == -1)[0] + 2
    second_bond = np.flatnonzero(np.diff(bonded) == 1)[1] + 1
    assert (table["measured"].iloc[first_break:second_bond] == 0).all()


def test_pair_forces_are_equal_and_opposite(liggghts, tmp_path):
    case = run_cases.case(run_cases.WILLETT, "pair", r1=1.4e-3, r2=0.75e-3)
    path, _ = run_cases.run_force_curve(liggghts, case, str(tmp_path))
    frame = force_curve.load_curve(path)
    assert (frame["fz_target"] == -frame["fz_mover"]).all()


def test_comparison_detects_a_wrong_law(liggghts, tmp_path):
    """The check can fail: the same curve against a 1% different liquid bridge volume."""
    case = run_cases.case(run_cases.WILLETT, "pair")
    path, _ = run_cases.run_force_curve(liggghts, case, str(tmp_path))
    wrong = dict(case, Vb=case["Vb"] * 1.01)
    table = force_curve.compare(force_curve.load_curve(path), wrong)
    assert table[table["smooth"]]["rel_err"].max() > 1e-4


@pytest.mark.parametrize("target", ["pair", "plane"])
def test_dry_pair_has_no_cohesion(liggghts, tmp_path, target):
    """V_b = 0 for a type pair: exactly the elastic force, no bridge, no NaN."""
    case = run_cases.case(run_cases.WILLETT, target, Vb=0.0)
    path, output = run_cases.run_force_curve(liggghts, case, str(tmp_path))
    frame = force_curve.load_curve(path)
    assert np.isfinite(frame.to_numpy()).all()
    delta = force_curve.overlap(frame, target, case["r2"], case["r1"])
    measured = frame["fz_mover"].to_numpy()
    assert (measured[delta <= 0] == 0.0).all()
    np.testing.assert_allclose(measured[delta > 0], case["kn"] * delta[delta > 0], rtol=1e-9)
