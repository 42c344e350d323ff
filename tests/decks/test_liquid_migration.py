"""cohesion willett/migration and fix liquid/migration through LIGGGHTS: two grains form and
rupture a bridge (films after each event as the rules say, the force on the gap and its work
against the closed forms with the bridge's own volume), a grain and a plane or mesh wall, the
minimal volume, liquid moving along a chain of grains, conservation of the total liquid in the
sheared tiny quarter on 1, 2 and 4 ranks with seam crossings and across a restart split, bad
input."""
import os
import re

import numpy as np
import pandas as pd
import pytest

import run_cases
from postproc import cohesion_laws, force_curve
from test_splitbottom import run_splitbottom

WM = run_cases.WILLETT_MIGRATION
LIQUID_COLUMNS = ["step", "film_1", "film_2", "bridged_1", "bridged_2", "total", "in_bridges", "bridges"]
CHAIN_COLUMNS = ["step", "film_A", "film_B", "film_C", "bridged_A", "bridged_B", "bridged_C", "total", "bridges"]
TOTAL_RTOL = 1e-12


def grain_volume(r):
    return 4.0 / 3.0 * np.pi * r ** 3


def run_curve(liggghts, tmp_path, target, **overrides):
    """in.force_curve with the migration model, every step; (curve frame, liquid frame, case)."""
    case = run_cases.case(WM, target, **overrides)
    path, _ = run_cases.run_force_curve(liggghts, case, str(tmp_path), every=1)
    liquid = pd.read_csv(path + ".liquid", comment="#", sep=r"\s+", names=LIQUID_COLUMNS)
    return force_curve.load_curve(path), liquid, case


def bridge_spans(bridges):
    """(first, last) row of every run of rows with a live bridge."""
    live = np.concatenate([[0], (bridges > 0).astype(int), [0]])
    starts = np.flatnonzero(np.diff(live) == 1)
    ends = np.flatnonzero(np.diff(live) == -1) - 1
    return list(zip(starts, ends))


def check_gap_force_and_work(curve, liquid, case, r_eff, target):
    """On the gap of each bridge: the measured force is eq. 7 with that bridge's volume (the
    sum of what both grains gave), and its work from contact to rupture is the closed form."""
    delta = force_curve.overlap(curve, target, case["r2"], case["r1"])
    force = curve["fz_mover"].to_numpy()
    spans = bridge_spans(liquid["bridges"].to_numpy())
    assert len(spans) == 2, spans  # one bridge per contact
    for first, last in spans:
        volume = liquid["in_bridges"].iloc[first]
        assert (liquid["in_bridges"].iloc[first:last + 1] == volume).all()
        gap = -delta[first:last + 1]
        on_gap = np.flatnonzero(gap > 0)
        # leave out the step that left contact and the last one (the event correction's steps)
        steady = on_gap[(on_gap > on_gap[0]) & (on_gap < len(gap) - 1)]
        assert len(steady) > 1000
        expected = cohesion_laws.willett_gap_force(gap[steady], r_eff, volume, case["gamma"], case["theta"])
        # fz_mover: the mover is above, the bridge pulls it down (negative)
        np.testing.assert_allclose(force[first:last + 1][steady], expected, rtol=1e-9)
        # work of the retraction: sum of force times the step's gap increment, contact to rupture
        rows = slice(first + on_gap[0], last + 2)
        s = -delta[rows]
        work = -np.sum(force[rows][1:] * np.diff(s))
        closed = cohesion_laws.willett_work(r_eff, volume, case["gamma"], case["theta"])
        assert abs(work - closed) < 1e-3 * closed, (work, closed)


def test_pair_bridge_takes_from_both_films_and_gives_half_back(liggghts, tmp_path):
    """Grains of 1 and 0.8 mm with 1% films (41.9 and 21.4 nl), V_max 50 nl: each bridge takes
    50 nl from the films in proportion, each rupture gives 25 nl to each grain."""
    curve, liquid, case = run_curve(liggghts, tmp_path, "pair", r1=0.8e-3, Vmax=50e-12)
    vmax = case["Vmax"]
    films = np.array([case["film_fraction"] * grain_volume(case["r2"]),   # atom 1: the mover
                      case["film_fraction"] * grain_volume(case["r1"])])  # atom 2: the target
    np.testing.assert_allclose(liquid[["film_1", "film_2"]].iloc[0], films, rtol=1e-14)
    for first, last in bridge_spans(liquid["bridges"].to_numpy()):
        shares = vmax * films / films.sum()
        np.testing.assert_allclose(liquid[["bridged_1", "bridged_2"]].iloc[first], shares, rtol=1e-12)
        np.testing.assert_allclose(liquid[["film_1", "film_2"]].iloc[first], films - shares, rtol=1e-12)
        films = films - shares + vmax / 2
        np.testing.assert_allclose(liquid[["film_1", "film_2"]].iloc[last + 1], films, rtol=1e-12)
        assert (liquid[["bridged_1", "bridged_2"]].iloc[last + 1] == 0).all()
    np.testing.assert_allclose(liquid["total"], liquid["total"].iloc[0], rtol=TOTAL_RTOL)
    r_eff = cohesion_laws.effective_radius(case["r1"], case["r2"])
    check_gap_force_and_work(curve, liquid, case, r_eff, "pair")


@pytest.mark.parametrize("target", ["plane", "mesh"])
def test_wall_bridge_takes_from_the_grain_only_and_gives_all_back(liggghts, tmp_path, target):
    curve, liquid, case = run_curve(liggghts, tmp_path, target, Vmax=50e-12)
    film = case["film_fraction"] * grain_volume(case["r2"])  # 41.9 nl < V_max: all of it
    spans = bridge_spans(liquid["bridges"].to_numpy())
    for first, last in spans:
        assert liquid["film_1"].iloc[first] == 0.0
        assert liquid["bridged_1"].iloc[first] == pytest.approx(film, rel=1e-14)
        assert liquid["film_1"].iloc[last + 1] == pytest.approx(film, rel=1e-14)
    check_gap_force_and_work(curve, liquid, case, cohesion_laws.effective_radius(case["r2"]), target)


def test_films_below_the_minimal_volume_form_no_bridge(liggghts, tmp_path):
    """V_min 70 nl above the 63.3 nl both films hold: no bridge, no force off contact."""
    curve, liquid, case = run_curve(liggghts, tmp_path, "pair", r1=0.8e-3, Vmax=100e-12, Vmin=70e-12)
    assert (liquid["bridges"] == 0).all() and (liquid["in_bridges"] == 0).all()
    assert (liquid["film_1"] == liquid["film_1"].iloc[0]).all()
    delta = force_curve.overlap(curve, "pair", case["r2"], case["r1"])
    assert (curve["fz_mover"].to_numpy()[delta < 0] == 0).all()


def run_chain(liggghts, tmp_path, **variables):
    out = os.path.join(str(tmp_path), "chain.txt")
    proc = run_cases.run_deck(liggghts, "in.migration_chain", dict(out=out, **variables), str(tmp_path),
                              check=False)
    return proc, (pd.read_csv(out, comment="#", sep=r"\s+", names=CHAIN_COLUMNS) if proc.returncode == 0 else None)


def test_liquid_moves_along_a_chain_of_grains(liggghts, tmp_path):
    """A wet grain A, dry B and C: B touches A (the bridge takes A's 41.9 nl, below V_max),
    ruptures (half each), touches C (the bridge takes B's half), ruptures (a quarter each)..."""
    proc, chain = run_chain(liggghts, tmp_path)
    assert proc.returncode == 0, proc.stdout[-2000:]
    f = 0.01 * grain_volume(1e-3)
    free = chain[chain["bridges"] == 0]
    # the distinct states between bridges, in order
    states = free[["film_A", "film_B", "film_C"]].drop_duplicates().to_numpy()
    expected = [[f, 0, 0], [f / 2, f / 2, 0], [f / 2, f / 4, f / 4], [3 * f / 8, 3 * f / 8, f / 4]]
    np.testing.assert_allclose(states[:4], expected, rtol=1e-13, atol=1e-25)
    assert len(states) >= 6 and (states[-1] > 0).all()  # C got liquid that started on A
    np.testing.assert_allclose(chain["total"], f, rtol=TOTAL_RTOL)


def test_output_passes_are_not_counted(liggghts, tmp_path):
    """compute pair/gran/local (a contact dump) makes LIGGGHTS run the contact models once more
    after the step: thermo, printed after the dumps, shows the same bridges as the step."""
    proc, chain = run_chain(liggghts, tmp_path, dump_contacts=1)
    assert proc.returncode == 0, proc.stdout[-2000:]
    thermo = {int(m[0]): float(m[1]) for m in re.findall(r"^\s+(\d+)\s+([-\d.e+]+)\s+[-\d.e+]+\s*$",
                                                          proc.stdout, re.M)}
    steps = [s for s in chain["step"] if s in thermo]
    assert len(steps) > 100 and chain["bridges"].max() == 1
    assert [thermo[s] for s in steps] == list(chain.set_index("step").loc[steps, "bridges"])


def test_a_grain_set_in_the_deck_keeps_its_film(liggghts, tmp_path):
    proc, chain = run_chain(liggghts, tmp_path, set_film_C=1, film_C=5e-12)
    assert proc.returncode == 0, proc.stdout[-2000:]
    assert chain["film_C"].iloc[0] == 5e-12
    np.testing.assert_allclose(chain["total"], 0.01 * grain_volume(1e-3) + 5e-12, rtol=TOTAL_RTOL)


LIQUID_LOG = ["step", "total", "films", "in_bridges", "bridges", "ruptures", "dropped"]


def read_liquid_log(out):
    return pd.read_csv(os.path.join(str(out), "liquid.txt"), comment="#", sep=r"\s+", names=LIQUID_LOG)


@pytest.fixture(scope="module")
def sheared(liggghts, tmp_path_factory):
    """The tiny quarter (sector 90) sheared with willett/migration on 1, 2 and 4 ranks from one
    packing (filled once, dry); also on 2 ranks with restart files, resumed from one of them."""
    work = tmp_path_factory.mktemp("migration")
    runs = {}
    common = dict(scene="tiny", model="willett_migration", sector=90, t_shear=0.04, packing_dir=work / "packings")
    for nprocs in (1, 2, 4):
        out = work / "np{}".format(nprocs)
        output = run_splitbottom(liggghts, work, nprocs=nprocs, fill=2, out=out, **common)
        runs[nprocs] = (read_liquid_log(out), output)
    full, resumed = work / "restarts", work / "resumed"
    run_splitbottom(liggghts, work, nprocs=2, fill=0, out=full, restart_every=618, **common)
    output = run_splitbottom(liggghts, work, nprocs=2, fill=0, out=resumed, resume=1,
                             restart_file=full / "restart.0", **common)
    assert "resuming the shear stage from" in output
    runs["restarts"] = (read_liquid_log(full), None)
    runs["resumed"] = (read_liquid_log(resumed), output)
    return runs


@pytest.mark.parametrize("nprocs", [1, 2, 4])
def test_total_liquid_is_conserved_in_the_sheared_sector(sheared, nprocs):
    log, output = sheared[nprocs]
    crossings = int(re.search(r"seam crossings (\d+)", output).group(1))
    assert crossings > 10
    assert log["ruptures"].iloc[-1] > 300 and (log["bridges"] > 500).all()
    total = log["total"].iloc[0]
    np.testing.assert_allclose(log["total"], total, rtol=TOTAL_RTOL)
    np.testing.assert_allclose(log["films"] + log["in_bridges"], total, rtol=TOTAL_RTOL)
    # no bridge ended without its rupture being seen
    assert (log["dropped"].abs() < TOTAL_RTOL * total).all()
    # every rank count starts from the same grains with the same films
    assert total == pytest.approx(sheared[1][0]["total"].iloc[0], rel=TOTAL_RTOL)
    assert log["films"].iloc[-1] > 0.3 * total  # liquid came back from ruptured bridges


def test_a_restart_split_keeps_the_liquid(sheared):
    """Resumed from the restart file at step 1854 (restart.0: 618, then 1854): same total, and at the
    first logged step after it the same films and bridges as the uninterrupted run (the one step
    of stale mesh velocity after a restart, doc/splitbottom.md, moves a few grains only)."""
    full, _ = sheared["restarts"]
    resumed, _ = sheared["resumed"]
    assert resumed["step"].iloc[0] > 1854 and resumed["step"].iloc[0] <= 1854 + 62  # logged every 62 steps
    np.testing.assert_allclose(resumed["total"], full["total"].iloc[0], rtol=TOTAL_RTOL)
    same = full[full["step"] == resumed["step"].iloc[0]].iloc[0]
    first = resumed.iloc[0]
    assert first["films"] == pytest.approx(same["films"], rel=1e-3)
    assert abs(first["bridges"] - same["bridges"]) <= 3


BAD = [({"Vmax": -1e-12}, "property liquidBridgeVolumeMax (V_max, m^3) must be >= 0"),
       ({"Vmin": -1e-12}, "property liquidBridgeVolumeMin (V_min, m^3) must be >= 0"),
       ({"Vmin": 50e-12}, "property liquidBridgeVolumeMin (V_min, m^3) must be <= liquidBridgeVolumeMax"),
       ({"film_fraction": -0.01}, "film_fraction of atom type 1 (film volume over grain volume) must be a number >= 0"),
       ({"gamma": 0}, "property surfaceTension (gamma, N/m) must be > 0"),
       ({"theta": 90}, "property contactAngle (theta, degrees) must be in [0, 90) degrees")]


@pytest.mark.parametrize("override,message", BAD, ids=["-".join("{}={}".format(*kv) for kv in o.items()) for o, _ in BAD])
def test_bad_property_stops_with_its_name_and_range(liggghts, tmp_path, override, message):
    case = run_cases.case(WM, "pair", **override)
    variables = {k: case[k] for k in run_cases.DECK_VARS if k in case}
    variables["out"] = os.path.join(str(tmp_path), "curve.txt")
    proc = run_cases.run_deck(liggghts, "in.force_curve", variables, str(tmp_path), check=False)
    assert proc.returncode != 0 and "ERROR" in proc.stdout and message in proc.stdout, proc.stdout[-2000:]


def test_negative_film_of_a_grain_is_refused(liggghts, tmp_path):
    proc, _ = run_chain(liggghts, tmp_path, set_film_C=1, film_C=-1e-12)
    assert proc.returncode != 0
    assert "property liquidFilm (film volume, m^3) must be >= 0; grain 3 has -1e-12" in proc.stdout


@pytest.mark.parametrize("missing,message", [
    ("liquid/migration", "cohesion willett/migration takes its bridges' liquid from the grains' films"),
    ("liquidBridgeVolumeMax", "storing value(s) for liquidBridgeVolumeMax"),
    ("liquidBridgeVolumeMin", "storing value(s) for liquidBridgeVolumeMin")])
def test_missing_fix_or_property_is_named(liggghts, tmp_path, missing, message):
    deck = (tmp_path / "in.chain")
    text = open(os.path.join(run_cases.HERE, "in.migration_chain")).read()
    kept = [l for l in text.splitlines() if not (l.startswith("fix ") and " {} ".format(missing) in l)]
    assert len(kept) == len(text.splitlines()) - 1
    deck.write_text("\n".join(kept) + "\n")
    proc = run_cases.run_deck(liggghts, str(deck), {"out": str(tmp_path / "chain.txt")}, str(tmp_path), check=False)
    assert proc.returncode != 0 and message in proc.stdout, proc.stdout[-2000:]
