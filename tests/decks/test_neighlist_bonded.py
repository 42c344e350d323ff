"""fix neighlist/bonded (doc/fix_neighlist_bonded.md): cutting the pair list to the pairs that
can interact before the next rebuild leaves the trajectory unchanged to the last bit, keeps
exactly the pairs within the dry reach plus those with a contact history, and refuses the
models it cannot serve; its inner list (inner_skin), which the fused pair loop walks, leaves the
trajectory unchanged too, on 1 and 2 ranks, also when only a ghost's motion calls for a new one."""
import os
import re

import numpy as np
import pytest
from scipy.spatial import cKDTree

import run_cases
from test_splitbottom import run_splitbottom

DECK = os.path.join(run_cases.HERE, "in.neighlist_bonded")
PLAIN_FIX = '"fix trim all neighlist/bonded touching_first ${touching_first}"'


def _run(liggghts, workdir, nprocs=1, **variables):
    variables = dict({"out": os.path.join(str(workdir), "final.txt")}, **variables)
    proc = run_cases.run_deck(liggghts, DECK, variables, str(workdir), nprocs=nprocs)
    return proc.stdout, variables["out"]


def _thermo_pairs(out):
    """(listed, kept) of the last rebuild, from the deck's print file, every 1000 steps."""
    rows = np.loadtxt(out + ".thermo", ndmin=2)
    return rows[:, 0], rows[:, 1]


def _thermo_inner(out):
    """(pairs in the inner list at its last making, inner lists made), every 1000 steps."""
    rows = np.loadtxt(out + ".thermo", ndmin=2)
    return rows[:, 2], rows[:, 3]


def _builds(log):
    return int(re.search(r"Neighbor list builds = (\d+)", log).group(1))


@pytest.mark.parametrize("cohesion", ["willett/capillary", "linear/irreversible"])
def test_same_trajectory_to_the_bit(liggghts, tmp_path, cohesion):
    _, plain = _run(liggghts, tmp_path / "plain", trim=0, cohesion=cohesion)
    _, trimmed = _run(liggghts, tmp_path / "trimmed", trim=1, cohesion=cohesion)
    with open(plain) as a, open(trimmed) as b:
        assert a.read() == b.read()
    listed, kept = _thermo_pairs(trimmed)
    assert listed[-1] > 0 and np.all(kept <= listed)
    if cohesion == "willett/capillary":  # bridges reach 40% of a small radius: much to cut
        assert kept[-1] < 0.85 * listed[-1], (listed, kept)


def test_same_trajectory_on_two_ranks(liggghts, tmp_path):
    _, plain = _run(liggghts, tmp_path / "plain", nprocs=2, trim=0, steps=15000)
    _, trimmed = _run(liggghts, tmp_path / "trimmed", nprocs=2, trim=1, steps=15000)
    with open(plain) as a, open(trimmed) as b:
        assert a.read() == b.read()


@pytest.mark.parametrize("cohesion,inner_steps", [("willett/capillary", 0), ("linear/irreversible", 0),
                                                  ("willett/capillary", 100)])
def test_inner_list_same_trajectory_to_the_bit(liggghts, tmp_path, cohesion, inner_steps):
    """The fused pair loop walking the fix's inner list (a quarter of the skin) against it walking
    the whole cut list. (Either of two faults made on purpose, the inner reach of a pair without
    history without the inner skin, or a trigger at twice the inner skin, changes the trajectory
    of the Willett case within 10,000 steps.) With inner_steps 100, the falling grains' shares of
    the skin come from their speeds (0.1 m/s: 50 um, against the skin's 25 um a grain)."""
    common = dict(trim=1, fused=1, cohesion=cohesion, steps=10000)
    log_whole, whole = _run(liggghts, tmp_path / "whole", inner_skin_frac=0, **common)
    log_inner, inner = _run(liggghts, tmp_path / "inner", inner_skin_frac=0.1, inner_steps=inner_steps, **common)
    assert "the fused pair loop" in log_inner
    with open(whole) as a, open(inner) as b:
        assert a.read() == b.read()
    _, kept = _thermo_pairs(inner)
    pairs, made = _thermo_inner(inner)
    assert 0 < pairs[-1] < kept[-1], (pairs, kept)
    # Made anew between LIGGGHTS' rebuilds, not only at them.
    assert made[-1] > (2 if inner_steps == 0 else 1) * _builds(log_inner), (made[-1], _builds(log_inner))
    if inner_steps:  # and less often than with every grain's share half the skin
        _, uniform = _run(liggghts, tmp_path / "uniform", inner_skin_frac=0.1, **common)
        assert made[-1] < 0.8 * _thermo_inner(uniform)[1][-1], (made, _thermo_inner(uniform))


def test_inner_list_same_trajectory_on_two_ranks(liggghts, tmp_path):
    common = dict(trim=1, fused=1, steps=15000)
    _, whole = _run(liggghts, tmp_path / "whole", nprocs=2, inner_skin_frac=0, **common)
    _, inner = _run(liggghts, tmp_path / "inner", nprocs=2, inner_skin_frac=0.1, **common)
    with open(whole) as a, open(inner) as b:
        assert a.read() == b.read()


def test_touching_first_reorders_the_sums_only(liggghts, tmp_path):
    """touching_first yes: LIGGGHTS' own loop over the reordered list and the fused loop adding in
    the list's order give the same bits (the fix, not the loop, chose the order); against the
    list in LIGGGHTS' order the same pairs are kept and the grains differ by rounding only: the
    bytes differ (the order did change), the positions agree to 1e-12 m after 6,000 steps (a pair
    dropped from the end of each row, a fault made on purpose, moves grains by microns; 2,000 steps
    later rounding alone has grown to 1e-8 m in this pour)."""
    common = dict(trim=1, fused=1, steps=6000, inner_skin_frac=0.1, inner_steps=100)
    _, liggghts_loop = _run(liggghts, tmp_path / "liggghts", touching_first="yes", loop=0, **common)
    _, fused_in_order = _run(liggghts, tmp_path / "ordered", touching_first="yes", order=1, **common)
    with open(liggghts_loop) as a, open(fused_in_order) as b:
        assert a.read() == b.read()
    _, grouped = _run(liggghts, tmp_path / "grouped", touching_first="yes", **common)
    _, as_built = _run(liggghts, tmp_path / "as_built", touching_first="no", **common)
    with open(grouped) as a, open(as_built) as b:
        assert a.read() != b.read()
    first, second = _last_snapshot(grouped), _last_snapshot(as_built)
    assert np.array_equal(first[:, 0], second[:, 0])
    apart = np.abs(first[:, 1:4] - second[:, 1:4]).max(axis=1)
    assert apart.max() < 1e-12 and np.count_nonzero(apart) > 50, (apart.max(), np.count_nonzero(apart))
    assert np.array_equal(_thermo_pairs(grouped)[1][:1], _thermo_pairs(as_built)[1][:1])


@pytest.mark.parametrize("inner_steps", [0, 150])
def test_inner_list_follows_the_ghosts(liggghts, tmp_path, inner_steps):
    """inputs/verify/in.inner_list_ghosts: a grain at rest on rank 0 and one coming at it from rank
    1, a ghost on rank 0; LIGGGHTS' list is not rebuilt before they touch, so rank 0 must make its
    inner list anew on the ghost's motion. (Watching the owned grains only, a fault made on
    purpose, gives other bytes here and passes the pour above; with inner_steps 150, so does a
    reach of the inner skin instead of the two grains' shares of it.)"""
    deck = os.path.join(run_cases.HERE, "in.inner_list_ghosts")
    outs = {}
    for frac in (0, 0.02):
        outs[frac] = str(tmp_path / "final_{}.txt".format(frac))
        variables = {"inner_skin_frac": frac, "inner_steps": inner_steps, "out": outs[frac]}
        run_cases.run_deck(liggghts, deck, variables, str(tmp_path), nprocs=2)
    grains = np.loadtxt(open(outs[0]).read().splitlines()[-2:])  # the last snapshot's two grains
    assert grains[0, 6] < -0.1, grains  # the grain at rest was hit
    with open(outs[0]) as a, open(outs[0.02]) as b:
        assert a.read() == b.read()


def _last_snapshot(path):
    lines = open(path).read().splitlines()
    start = max(k for k, line in enumerate(lines) if line.startswith("ITEM: ATOMS")) + 1
    return np.array([[float(v) for v in line.split()] for line in lines[start:]])


def _last_local(path):
    lines = open(path).read().splitlines()
    start = max(k for k, line in enumerate(lines) if line.startswith("ITEM: ENTRIES")) + 1
    return np.array([[float(v) for v in line.split()] for line in lines[start:]], ndmin=2)


def test_keeps_dry_reach_and_pairs_with_history(liggghts, tmp_path):
    """With a rebuild every step the list is that of the last step's positions: the fix must
    keep the pairs within r_i + r_j + skin and the bridges on the gap (pairs with a force in
    compute pair/gran/local), and nothing else."""
    r = 0.0005
    skin_frac = 0.05  # a thin skin: many bridges reach beyond it
    _, path = _run(liggghts, tmp_path, trim=1, every=1, check="no", skin_frac=skin_frac, steps=12000)
    grains = _last_snapshot(path)
    ids, xyz, radius = grains[:, 0].astype(int), grains[:, 1:4], grains[:, 10]
    skin = skin_frac * r
    pairs = cKDTree(xyz).query_pairs(2 * radius.max() + skin, output_type="ndarray")
    gap = np.linalg.norm(xyz[pairs[:, 0]] - xyz[pairs[:, 1]], axis=1) - radius[pairs].sum(axis=1)
    dry = {tuple(sorted(p)) for p in ids[pairs[gap <= skin]]}
    contacts = _last_local(path + ".contacts")
    with_force = {tuple(sorted(p)) for p in contacts[:, 6:8].astype(int)}
    expected = len(dry | with_force)
    _, kept = _thermo_pairs(path)
    # A bridge that broke in the last step still had its history at the rebuild (and a force in
    # the step that breaks it, with the event correction): allow a handful.
    assert abs(kept[-1] - expected) <= max(3, 0.002 * expected), (kept[-1], expected, len(dry))
    assert len(with_force - dry) > 20  # bridges on the gap beyond the dry reach exist here


@pytest.mark.parametrize("deck,message", [
    ("cohesion sjkr", "cohesion model must be willett/capillary or linear/irreversible"),
    ("group", "the group must be all"),
    ("argument", "expected fix ID all neighlist/bonded [inner_skin S [inner_steps N]] [touching_first yes|no]"),
    ("touching_first", "touching_first must be yes or no (got 'maybe')"),
    ("keyword order", "expected fix ID all neighlist/bonded [inner_skin S [inner_steps N]] [touching_first yes|no]"),
    ("inner_skin 0", "inner_skin must be a length > 0 and at most the neighbour skin (got '0')"),
    ("inner_steps -1", "inner_steps must be a number of steps from 0 to 1e9 (got '-1')"),
    ("inner_skin thick", "inner_skin (0.00025) must be > 0 and at most the neighbour skin (0.0002)"),
])
def test_refuses(liggghts, tmp_path, deck, message):
    text = open(DECK).read()
    if deck == "cohesion sjkr":
        variables = {"cohesion": "sjkr", "trim": 1}
        text = text.replace("fix m_kc all", "fix m_ced all property/global cohesionEnergyDensity "
                            "peratomtypepair 2 1e3 1e3 1e3 1e3\nfix m_kc all")
    elif deck == "group":
        variables = {"trim": 1}
        text = text.replace("variable inner_skin equal", "group walls type 2\nvariable inner_skin equal")
        text = text.replace("fix trim all neighlist/bonded", "fix trim walls neighlist/bonded")
    elif deck == "argument":
        variables = {"trim": 1}
        text = text.replace(PLAIN_FIX, '"fix trim all neighlist/bonded 0.001"')
    elif deck == "touching_first":
        variables = {"trim": 1, "touching_first": "maybe"}
    elif deck == "keyword order":  # touching_first before inner_skin
        variables = {"trim": 1}
        text = text.replace(PLAIN_FIX, '"fix trim all neighlist/bonded touching_first yes inner_skin 1e-5"')
    elif deck == "inner_steps -1":
        variables = {"trim": 1, "fused": 1, "inner_skin_frac": 0.1, "inner_steps": -1}
    elif deck == "inner_skin 0":
        variables = {"trim": 1, "fused": 1}
        text = text.replace(PLAIN_FIX, '"fix trim all neighlist/bonded inner_skin 0"')
    else:
        variables = {"trim": 1, "fused": 1, "inner_skin_frac": 0.5}  # skin 0.4 r
    altered = tmp_path / "in.altered"
    altered.write_text(text)
    variables.update(out=str(tmp_path / "final.txt"), steps=10)
    proc = run_cases.run_deck(liggghts, str(altered), variables, str(tmp_path), check=False)
    assert proc.returncode != 0 and "ERROR" in proc.stdout and message in proc.stdout, proc.stdout[-2000:]


def test_the_deck_refuses_negative_inner_steps(liggghts, tmp_path):
    """inputs/models/willett.in stops on inner_steps < 0 with its name, before the fix sees it."""
    output = run_splitbottom(liggghts, tmp_path, check=False, scene="tiny", model="willett", inner_steps=-5)
    assert "bad_input: inner_steps (fix neighlist/bonded inner_steps, a number of steps) must be >= 0" in output


def test_the_deck_refuses_a_bad_touching_first(liggghts, tmp_path):
    """inputs/models/willett.in stops on touching_first other than 0 or 1 with its name."""
    output = run_splitbottom(liggghts, tmp_path, check=False, scene="tiny", model="willett", touching_first=2)
    assert "bad_input: touching_first (fix neighlist/bonded touching_first) must be 0 or 1" in output
