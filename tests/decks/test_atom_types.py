"""The contact distance the styles register covers every type pair that can meet, whatever the
assignment of atom types: grains of two types and sizes, a primitive wall and a mesh wall of
their own types or of the grains' type, dry walls next to a wet pair style, and grains that are
inserted later, smaller than any present at init. Each instance of a style (the pair style, each
fix wall/gran) prints the factor it registers; the tests compare it with the closed form
(eq. 8) and count the neighbours that it costs."""
import os
import re
import subprocess

import pytest

import run_cases
import tutorial_decks
from postproc import cohesion_laws

RESERVE = 1.1  # src-plugin/cohesion_range.h: kRangeReserve
RADIUS = {1: 1.0e-3, 2: 0.5e-3}  # grain types
THETA = {1: 20.0, 2: 30.0, 3: 10.0, 4: 40.0}  # degrees, per type
# liquidBridgeVolume [m^3] of type pairs (symmetric); types 3 and 4: the walls.
VB = {(1, 1): 42e-12, (1, 2): 20e-12, (2, 2): 4.2e-12, (1, 3): 30e-12, (2, 3): 10e-12,
      (1, 4): 130e-12, (2, 4): 60e-12, (3, 3): 0.0, (3, 4): 0.0, (4, 4): 0.0}

DECK = """
include {setup}
region box block -0.012 0.012 -0.012 0.012 -0.001 0.02 units box
create_box 4 box
neighbor 5e-4 bin
neigh_modify delay 0
fix m1 all property/global kn peratomtypepair 4 {ones}
fix m2 all property/global kt peratomtypepair 4 {ones}
fix m3 all property/global gamman_abs peratomtypepair 4 {zeros}
fix m4 all property/global gammat_abs peratomtypepair 4 {zeros}
fix m5 all property/global coefficientFriction peratomtypepair 4 {ones}
fix m6 all property/global liquidBridgeVolume peratomtypepair 4 {vb}
fix m7 all property/global surfaceTension scalar 0.02
fix m8 all property/global contactAngle peratomtype {theta}
pair_style gran model hooke/stiffness tangential history cohesion willett/capillary absolute_damping on
pair_coeff * *
fix bottom all wall/gran model hooke/stiffness tangential history cohesion {wall_cohesion} primitive type {plane_type} zplane -0.001 absolute_damping on
fix lid all mesh/surface file {mesh} type {mesh_type} move 0 0 0.019
fix lidwall all wall/gran model hooke/stiffness tangential history cohesion {wall_cohesion} mesh n_meshes 1 meshes lid absolute_damping on
timestep 1e-6
lattice sc 0.003 origin 0.5 0.5 0.5
region grains block -0.009 0.009 -0.009 0.009 0 0.018 units box
create_atoms 1 region grains
set type 1 type/fraction 2 0.5 10007
set type 1 diameter {d1} density 2500
set type 2 diameter {d2} density 2500
run 0
"""


def _vb(i, j):
    return VB[(min(i, j), max(i, j))]


def _matrix(value):
    return " ".join(str(value(i, j)) for i in range(1, 5) for j in range(1, 5))


def _run(liggghts, tmp_path, text):
    deck = tmp_path / "in.types"
    deck.write_text(text)
    proc = subprocess.run([liggghts, "-in", str(deck), "-log", "none"], cwd=str(tmp_path),
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, errors="replace",
                          env=run_cases.mpi_env())
    assert proc.returncode == 0, proc.stdout[-3000:]
    return proc.stdout


def _factors(output):
    """{instance: factor} from the lines the styles print."""
    return {m.group(1): float(m.group(2)) for m in
            re.finditer(r"cohesion \S+ \((pair style|fix \S+)\): contact distance factor (\S+)", output)}


def _neighbours(output):
    return int(re.search(r"Total # of neighbors = (\d+)", output).group(1))


def _pair_factor():
    best = 1.0
    for i in RADIUS:
        for j in RADIUS:
            r_eff = cohesion_laws.effective_radius(RADIUS[i], RADIUS[j])
            s = cohesion_laws.willett_rupture_distance(r_eff, _vb(i, j), 0.5 * (THETA[i] + THETA[j]))
            best = max(best, 1.0 + RESERVE * s / (RADIUS[i] + RADIUS[j]))
    return best


def _wall_factor(wall_type):
    best = 1.0
    for i in RADIUS:
        if _vb(i, wall_type) > 0:
            s = cohesion_laws.willett_rupture_distance(2.0 * RADIUS[i], _vb(i, wall_type),
                                                       0.5 * (THETA[i] + THETA[wall_type]))
            best = max(best, 1.0 + RESERVE * s / RADIUS[i])
    return best


def _deck(wall_cohesion="willett/capillary", plane_type=3, mesh_type=4):
    return DECK.format(setup=run_cases.GRANULAR_SETUP, ones=_matrix(lambda i, j: 100),
                       zeros=_matrix(lambda i, j: 0), vb=_matrix(_vb),
                       theta=" ".join(str(THETA[t]) for t in range(1, 5)), wall_cohesion=wall_cohesion,
                       plane_type=plane_type, mesh_type=mesh_type,
                       mesh=os.path.join(run_cases.ROOT, "meshes", "verify_plane.stl"),
                       d1=2 * RADIUS[1], d2=2 * RADIUS[2])


def test_every_type_pair_and_wall_is_covered(liggghts, tmp_path):
    """Two grain types of two sizes, walls of types 3 (primitive) and 4 (mesh): each instance
    registers the largest factor of its own type pairs, at the smallest radius of each type."""
    factors = _factors(_run(liggghts, tmp_path, _deck()))
    expected = {"pair style": _pair_factor(), "fix bottom": _wall_factor(3), "fix lidwall": _wall_factor(4)}
    assert expected["pair style"] < expected["fix bottom"] < expected["fix lidwall"]  # each widens the lists
    assert factors.keys() == expected.keys()
    for name, value in expected.items():
        assert factors[name] == pytest.approx(value, rel=1e-5), name


def test_walls_of_the_grains_type(liggghts, tmp_path):
    """Walls sharing type 1 with the grains (the tutorials' way): the wall range of type 1 and
    of type 2 grains against type 1 counts; nothing is skipped."""
    factors = _factors(_run(liggghts, tmp_path, _deck(plane_type=1, mesh_type=1)))
    assert factors["pair style"] == pytest.approx(_pair_factor(), rel=1e-5)
    # Both walls have type 1: the first registers, the second adds nothing and stays silent.
    assert factors["fix bottom"] == pytest.approx(_wall_factor(1), rel=1e-5)
    assert "fix lidwall" not in factors


def test_dry_walls_do_not_widen_the_neighbour_lists(liggghts, tmp_path):
    """Walls whose contact model has no cohesion register nothing, although liquidBridgeVolume
    is given for their type pairs; the pair lists then hold fewer pairs (lattice spacing 3 mm
    between 2 mm grains: within the wet walls' reach, beyond the dry walls')."""
    wet = _run(liggghts, tmp_path, _deck())
    dry = _run(liggghts, tmp_path, _deck(wall_cohesion="off"))
    assert _factors(dry) == {"pair style": pytest.approx(_pair_factor(), rel=1e-5)}
    assert _neighbours(dry) < _neighbours(wet)


SMALL_LATER = """
include {setup}
region box block -0.01 0.01 -0.01 0.01 0 0.02 units box
create_box 1 box
neighbor 5e-4 bin
neigh_modify delay 0
fix m1 all property/global kn peratomtypepair 1 100
fix m2 all property/global kt peratomtypepair 1 100
fix m3 all property/global gamman_abs peratomtypepair 1 0.001
fix m4 all property/global gammat_abs peratomtypepair 1 0.001
fix m5 all property/global coefficientFriction peratomtypepair 1 0.5
fix m6 all property/global liquidBridgeVolume peratomtypepair 1 4.2e-12
fix m7 all property/global surfaceTension scalar 0.02
fix m8 all property/global contactAngle peratomtype 20
pair_style gran model hooke/stiffness tangential history cohesion willett/capillary absolute_damping on
pair_coeff * *
fix floor all wall/gran model hooke/stiffness tangential history primitive type 1 zplane 0 absolute_damping on
timestep 2e-6
fix gravity all gravity 9.81 vector 0 0 -1
create_atoms 1 single 0 0 0.002 units box
set atom 1 diameter 0.004 density 2500
fix small all particletemplate/sphere 15485863 atom_type 1 density constant 2500 radius constant {r_small}
fix dist all particledistribution/discrete 15485867 1 small 1.0
region drop block -0.004 0.004 -0.004 0.004 0.006 0.012 units box
fix ins all insert/pack seed 32452843 distributiontemplate dist insert_every once overlapcheck yes all_in yes vel constant 0 0 -1.0 particles_in_region 150 region drop
fix nve all nve/sphere
compute bonds all pair/gran/local id history
dump bonds all local 2000 bonds.* c_bonds[1] c_bonds[2] c_bonds[4]
thermo_style custom step atoms
thermo 5000
run 20000
"""


def test_grains_inserted_later_smaller_than_any_present(liggghts, tmp_path):
    """One 2 mm grain at init, 0.25 mm grains inserted at the first step: the template's radius
    sets the factor, and the small grains' bridges form and break without the range error."""
    r_small = 0.25e-3
    output = _run(liggghts, tmp_path, SMALL_LATER.format(setup=run_cases.GRANULAR_SETUP, r_small=r_small))
    s = cohesion_laws.willett_rupture_distance(r_small, 4.2e-12, 20.0)
    assert _factors(output)["pair style"] == pytest.approx(1.0 + RESERVE * s / (2 * r_small), rel=1e-5)
    events = tutorial_decks.bond_events(tutorial_decks._snapshots(str(tmp_path / "bonds.*")), unordered=True)
    assert events["formed"] > 20 and events["ruptured"] > 0, events
