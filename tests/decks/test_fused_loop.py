"""The fused pair loop (src-plugin/fused/, doc/fused_pair_loop.md) against LIGGGHTS' own loop
(`-var fused_loop 0`, pair_style keyword `fused_loop off`): the split-bottom deck's tiny scene
gives the same trajectory to the last bit (restart files and write_data packings compared byte
for byte) for the filling, for dry, linear/irreversible and willett/capillary shearing, and on 2
ranks in a periodic sector. A change of one part in 1e6 of the friction coefficient gives other
bytes, so the comparison can fail. (Willett's deck runs the fused loop over fix neighlist/bonded's
inner list: compared here without it, -var inner_skin_frac 0, and in
test_the_inner_list_keeps_the_dumps_to_the_last_bit with it.)

With a cohesion model the loop adds a block's bridges on the gap to the grains before its
contacts unless `fused_list_order on` (-var fused_list_order 1), which adds them in the list's
order as LIGGGHTS does: the comparisons with LIGGGHTS' loop take that setting, and
test_grouped_forces_differ_from_the_list_order_by_rounding_only checks the default against it."""
import filecmp
import os
import re
import sys

import pandas as pd
import pytest

import run_cases
from test_splitbottom import run_splitbottom

sys.path.insert(0, os.path.join(run_cases.ROOT, "bench"))

ANNOUNCE = re.compile(r"pair_style gran model hooke/stiffness tangential history cohesion (\S+): (.*) \(doc/fused")


def same_files(a, b, names):
    for name in names:
        assert filecmp.cmp(os.path.join(a, name), os.path.join(b, name), shallow=False), name


def restart_files(out):
    return sorted(n for n in os.listdir(out) if n.startswith("restart."))


@pytest.fixture(scope="module")
def fills(liggghts, tmp_path_factory):
    """The tiny scene filled twice, dry, with each loop."""
    work = tmp_path_factory.mktemp("fused")
    outputs = {}
    for loop in (1, 0):
        outputs[loop] = run_splitbottom(liggghts, work, scene="tiny", model="dry", out=work / "fill{}".format(loop),
                                        packing_dir=work / "packings{}".format(loop), fused_loop=loop)
    return work, outputs


def test_the_filling_is_the_same_to_the_last_bit(fills):
    work, outputs = fills
    same_files(str(work / "packings1"), str(work / "packings0"), ["tiny_sector0.data"])
    assert ANNOUNCE.search(outputs[1]).groups() == ("off", "the fused pair loop")
    assert ANNOUNCE.search(outputs[0]).groups() == ("off", "LIGGGHTS' own pair loop (fused_loop off)")


@pytest.mark.parametrize("model, cohesion", [("dry", "off"), ("linear_irreversible", "linear/irreversible"),
                                             ("willett", "willett/capillary")])
def test_the_shear_is_the_same_to_the_last_bit(liggghts, fills, model, cohesion):
    work, _ = fills
    outs = {}
    model_vars = {"inner_skin_frac": 0} if model == "willett" else {}
    for loop in (1, 0):
        outs[loop] = str(work / "{}_{}".format(model, loop))
        output = run_splitbottom(liggghts, work, scene="tiny", model=model, fill=0, out=outs[loop],
                                 packing_dir=work / "packings1", restart_every=600, fused_loop=loop,
                                 fused_list_order=1, **model_vars)
        assert ANNOUNCE.search(output).group(1) == cohesion
    names = restart_files(outs[1])
    assert len(names) == 2
    same_files(outs[1], outs[0], names + ["particles.1236.dump", "contacts.1236.dump"])


@pytest.mark.parametrize("model", ["dry", "willett"])
def test_two_ranks_in_a_sector_are_the_same_to_the_last_bit(liggghts, tmp_path, model):
    """Dry runs its contacts in blocks (fused/contact_block.h), Willett in them with its lanes: both keep the bits."""
    outs = {}
    model_vars = {"inner_skin_frac": 0} if model == "willett" else {}
    for loop in (1, 0):
        outs[loop] = str(tmp_path / "{}_{}".format(model, loop))
        run_splitbottom(liggghts, tmp_path, nprocs=2, scene="tiny", model=model, sector=90, out=outs[loop],
                        packing_dir=tmp_path / "packings{}".format(loop), restart_every=600, fused_loop=loop,
                        fused_list_order=1, **model_vars)
    same_files(str(tmp_path / "packings1"), str(tmp_path / "packings0"), ["tiny_sector90.data"])
    same_files(outs[1], outs[0], restart_files(outs[1]))


def dumps(out):
    return sorted(n for n in os.listdir(out) if n.endswith(".dump"))


@pytest.mark.parametrize("nprocs", [1, 2])
def test_the_inner_list_keeps_the_dumps_to_the_last_bit(liggghts, fills, nprocs):
    """Willett's deck as it is (the fused loop over fix neighlist/bonded's inner list) against the
    fused loop over the whole cut list, and the same in the list's order against LIGGGHTS' loop,
    in a 90 degree sector: every particle, contact and wall-contact dump the same to the byte.
    (Restart files may differ: a pair without history on the gap outside the inner list keeps
    its contact flag, so LIGGGHTS may store one zero history more or less;
    doc/fix_neighlist_bonded.md.)"""
    work, _ = fills
    outs = {}
    for name, extra in (("inner", {}), ("whole", {"inner_skin_frac": 0}), ("inner_listed", {"fused_list_order": 1}),
                        ("liggghts", {"inner_skin_frac": 0, "fused_loop": 0})):
        outs[name] = str(work / "inner{}_{}".format(nprocs, name))
        run_splitbottom(liggghts, work, nprocs=nprocs, scene="tiny", model="willett", sector=90, out=outs[name],
                        packing_dir=work / "packings_sector", **extra)
    names = dumps(outs["inner"])
    assert len([n for n in names if n.startswith("contacts.")]) >= 2
    same_files(outs["inner"], outs["whole"], names)
    same_files(outs["inner_listed"], outs["liggghts"], names)


def last_particles(out):
    """The last particle dump of a run as an id-sorted frame."""
    import postproc.read
    name = sorted((n for n in dumps(out) if n.startswith("particles.")), key=lambda n: int(n.split(".")[1]))[-1]
    frame = postproc.read.read_dump(os.path.join(out, name))
    return name, frame.sort_values("id").reset_index(drop=True)


def test_grouped_forces_differ_from_the_list_order_by_rounding_only(liggghts, fills):
    """Willett's default (a block's bridges on the gap added before its contacts) against the list's
    order (LIGGGHTS' bits, the tests above): other bytes in the restart files, as the grains' sums
    are rounded in another order, but the same grains to the particle dumps' printed digits
    (1e-6 m here) after 1,236 steps of shear (the surface tension changed by one part in 1,000, in
    the list's order, moves grains by up to 0.19 mm over that time: measured when this was written)."""
    work, _ = fills
    outs = {}
    for order in (0, 1):
        outs[order] = str(work / "order_{}".format(order))
        run_splitbottom(liggghts, work, scene="tiny", model="willett", fill=0, out=outs[order],
                        packing_dir=work / "packings1", restart_every=600, fused_list_order=order)
    names = restart_files(outs[0])
    assert names == restart_files(outs[1]) and len(names) == 2
    assert not all(filecmp.cmp(os.path.join(outs[0], n), os.path.join(outs[1], n), shallow=False) for n in names)
    (name0, grouped), (name1, listed) = last_particles(outs[0]), last_particles(outs[1])
    assert name0 == name1 == "particles.1236.dump"
    assert list(grouped["id"]) == list(listed["id"])
    for axis in ("x", "y", "z"):
        assert (grouped[axis] - listed[axis]).abs().max() < 1e-6


def test_a_different_trajectory_gives_other_bytes(liggghts, fills):
    """The check above can fail: mu 0.01 -> 0.01000001 changes the restart files."""
    work, _ = fills
    outs = {}
    for mu in ("0.01", "0.01000001"):
        outs[mu] = str(work / "mu_{}".format(mu))
        run_splitbottom(liggghts, work, scene="tiny", model="dry", fill=0, out=outs[mu], mu=mu,
                        packing_dir=work / "packings1", restart_every=600)
    name = restart_files(outs["0.01"])[-1]
    assert not filecmp.cmp(os.path.join(outs["0.01"], name), os.path.join(outs["0.01000001"], name), shallow=False)


def test_a_bad_fused_loop_value_is_refused(liggghts, tmp_path):
    deck = tmp_path / "in.bad"
    deck.write_text("include {}\nregion box block 0 1 0 1 0 1 units box\ncreate_box 1 box\n"
                    "pair_style gran model hooke/stiffness tangential history fused_loop maybe\n"
                    .format(run_cases.GRANULAR_SETUP))
    proc = run_cases.run_deck(liggghts, str(deck), {}, str(tmp_path), check=False)
    assert proc.returncode != 0
    assert "fused_loop must be on or off (got 'maybe')" in proc.stdout
    output = run_splitbottom(liggghts, tmp_path, check=False, scene="tiny", fused_loop=2)
    assert "bad_input: fused_loop must be 0 or 1" in output
    deck.write_text(deck.read_text().replace("fused_loop maybe", "fused_list_order yes"))
    proc = run_cases.run_deck(liggghts, str(deck), {}, str(tmp_path), check=False)
    assert proc.returncode != 0
    assert "fused_list_order must be on or off (got 'yes')" in proc.stdout
    output = run_splitbottom(liggghts, tmp_path, check=False, scene="tiny", fused_list_order=2)
    assert "bad_input: fused_list_order must be 0 or 1" in output


def test_the_benchmark_compares_both_loops_on_the_same_grains(liggghts, fills, tmp_path):
    """bench/fused_loop_cost.py (study 20) on the tiny packing: one round on one rank."""
    import fused_loop_cost
    work, _ = fills
    fused_loop_cost.main(["--scene", "tiny", "--packing", str(work / "packings1" / "tiny_sector0.data"),
                          "--var", "sector", "0", "--steps", "300", "--rounds", "1", "--nprocs", "1",
                          "--liggghts", liggghts, "--work", str(tmp_path / "work"), "--out", str(tmp_path),
                          "--name", "fused"])
    ratios = pd.read_csv(tmp_path / "fused_ratios.csv")
    assert list(ratios["same_last_dumps"]) == [True]
    assert (ratios[["dry_speed_up", "willett_speed_up", "willett_over_dry_fused"]] > 0.3).all(axis=None)
    runs = pd.read_csv(tmp_path / "fused.csv")
    assert sorted(runs["variant"]) == ["dry_fused", "dry_generic", "willett_fused", "willett_generic"]


HEATING_DECK = """include {setup}
region box block -0.01 0.01 -0.01 0.01 -0.01 0.01 units box
create_box 1 box
neighbor 6e-4 bin
fix p1 all property/global kn peratomtypepair 1 100
fix p2 all property/global kt peratomtypepair 1 100
fix p3 all property/global gamman peratomtypepair 1 1e-3
fix p4 all property/global gammat peratomtypepair 1 1e-3
fix p5 all property/global coefficientFriction peratomtypepair 1 0.5
fix p6 all property/global liquidBridgeVolume peratomtypepair 1 42e-12
fix p7 all property/global surfaceTension scalar 0.02
fix p8 all property/global contactAngle peratomtype 20
pair_style gran model hooke/stiffness tangential history cohesion willett/capillary heating_tangential_history on
pair_coeff * *
timestep 1e-6
create_atoms 1 single 0 0 0 units box
create_atoms 1 single 0 0 0.00199 units box
set atom * diameter 0.002 density 2500
fix nve all nve/sphere
run 20
"""


def test_heat_tracking_runs_liggghts_loop(liggghts, tmp_path):
    """A setting the fused loop does not do (here heating_tangential_history) runs LIGGGHTS' loop,
    and the deck says so."""
    deck = tmp_path / "in.heating"
    deck.write_text(HEATING_DECK.format(setup=run_cases.GRANULAR_SETUP))
    proc = run_cases.run_deck(liggghts, str(deck), {}, str(tmp_path), check=False)
    assert proc.returncode == 0, proc.stdout[-2000:]
    assert ANNOUNCE.search(proc.stdout).groups() == ("willett/capillary",
                                                    "LIGGGHTS' own pair loop (energy or heat tracking is on)")
