"""fix nve/sphere/gravity (src-plugin/integrate/, doc/fix_nve_sphere_gravity.md): a free fall
against its parabola; grains poured onto a wall against LIGGGHTS' `fix nve/sphere` with `fix
gravity` defined after the wall, byte for byte on 1 and 2 ranks (and a gravity one part in 1e7
stronger gives other bytes, so the comparison can fail); bad arguments stopped with errors that
name them."""
import filecmp

import numpy as np
import pytest

import run_cases

G = 9.81
DT = 1e-5

# A linear contact like the split-bottom deck's (inputs/splitbottom/contact_law.in), with friction 0.5.
MATERIAL = """fix p1 all property/global kn peratomtypepair 1 100
fix p2 all property/global kt peratomtypepair 1 28
fix p3 all property/global gamman_abs peratomtypepair 1 2e-3
fix p4 all property/global gammat_abs peratomtypepair 1 5e-4
fix p5 all property/global coefficientFriction peratomtypepair 1 0.5
pair_style gran model hooke/stiffness tangential history absolute_damping on
pair_coeff * *
timestep {dt}
"""

FALL_DECK = """include {setup}
region box block -0.01 0.01 -0.01 0.01 -0.05 0.01 units box
create_box 1 box
neighbor 2e-4 bin
{material}create_atoms 1 single 0 0 0 units box
set atom * diameter 0.002 density 2500
set atom * vx 0.01
fix fall all nve/sphere/gravity {g} vector 1 0 -1
variable z equal z[1]
variable x equal x[1]
variable vz equal vz[1]
variable vx equal vx[1]
thermo_style custom step v_x v_z v_vx v_vz
thermo_modify format float %.17g
thermo 1000
run {steps}
"""


def thermo_rows(output):
    rows = []
    for line in output.splitlines():
        parts = line.split()
        try:
            values = [float(p) for p in parts]
        except ValueError:
            continue
        if len(values) == 5:
            rows.append(values)
    return np.array(rows)


def test_a_free_fall_follows_the_parabola(liggghts, tmp_path):
    """One grain thrown sideways, gravity along (1, 0, -1): the velocity Verlet steps of a
    constant force are exact, so x and z follow x0 + v0 t + a t^2 / 2 with a = g/sqrt(2) per
    axis to rounding; a gravity without the normalization would be off by 41%."""
    deck = tmp_path / "in.fall"
    deck.write_text(FALL_DECK.format(setup=run_cases.GRANULAR_SETUP, material=MATERIAL.format(dt=DT), g=G, steps=5000))
    rows = thermo_rows(run_cases.run_deck(liggghts, str(deck), {}, str(tmp_path)).stdout)
    assert len(rows) == 6
    t = rows[:, 0] * DT
    a = G / np.sqrt(2.0)
    np.testing.assert_allclose(rows[:, 1], 0.01 * t + 0.5 * a * t * t, rtol=1e-9, atol=1e-15)
    np.testing.assert_allclose(rows[:, 2], -0.5 * a * t * t, rtol=1e-9, atol=1e-15)
    np.testing.assert_allclose(rows[:, 3], 0.01 + a * t, rtol=1e-9)
    np.testing.assert_allclose(rows[:, 4], -a * t, rtol=1e-9, atol=1e-15)


POUR_DECK = """include {setup}
region box block -0.006 0.006 -0.006 0.006 -0.007 0.024 units box
create_box 1 box
neighbor 3e-4 bin
neigh_modify delay 0
{material}lattice sc 0.0025
region fill cylinder z 0 0 0.0045 -0.004 0.022 units box
create_atoms 1 region fill
set atom * diameter 0.002 density 2500
displace_atoms all random 3e-4 3e-4 3e-4 15485863 units box
fix floor all wall/gran model hooke/stiffness tangential history primitive type 1 zplane -0.006 absolute_damping on
fix side all wall/gran model hooke/stiffness tangential history primitive type 1 zcylinder 0.006 0 0 absolute_damping on
thermo_modify lost error
{integrator}
run {steps}
write_data pour.data
"""

LIGGGHTS_PAIR = "fix nve all nve/sphere\nfix gravity all gravity {g} vector 0 0 -1"
FUSED = "fix nve all nve/sphere/gravity {g} vector 0 0 -1"


def pour(liggghts, work, integrator, g, nprocs):
    work.mkdir()
    deck = work / "in.pour"
    deck.write_text(POUR_DECK.format(setup=run_cases.GRANULAR_SETUP, material=MATERIAL.format(dt=DT), steps=10000,
                                     integrator=integrator.format(g=g)))
    run_cases.run_deck(liggghts, str(deck), {}, str(work), nprocs=nprocs)
    return work / "pour.data"


@pytest.mark.parametrize("nprocs", [1, 2])
def test_the_same_trajectory_as_nve_sphere_with_gravity(liggghts, tmp_path, nprocs):
    """90 grains poured onto a floor inside a cylinder for 10,000 steps (0.1 s: they land and
    pile up, touching each other and both walls): the same data file to the byte."""
    reference = pour(liggghts, tmp_path / "liggghts", LIGGGHTS_PAIR, G, nprocs)
    fused = pour(liggghts, tmp_path / "fused", FUSED, G, nprocs)
    assert filecmp.cmp(str(reference), str(fused), shallow=False)
    if nprocs == 1:
        stronger = pour(liggghts, tmp_path / "stronger", FUSED, G * (1 + 1e-7), nprocs)
        assert not filecmp.cmp(str(reference), str(stronger), shallow=False)


@pytest.mark.parametrize("arguments, message", [
    ("9.81 vector 0 0 0", "the direction vector X Y Z must not be zero"),
    ("nine vector 0 0 -1", "MAGNITUDE (the gravitational acceleration) must be a finite number (got nine)"),
    ("9.81 vector 0 0 down", "the direction vector's components must be finite numbers (got down)"),
    ("9.81 0 0 -1", "expected fix ID group nve/sphere/gravity MAGNITUDE vector X Y Z"),
    ("9.81 vector 0 0", "expected fix ID group nve/sphere/gravity MAGNITUDE vector X Y Z"),
], ids=["zero-direction", "magnitude", "component", "no-vector", "too-few"])
def test_bad_arguments_are_named(liggghts, tmp_path, arguments, message):
    deck = tmp_path / "in.bad"
    text = FALL_DECK.format(setup=run_cases.GRANULAR_SETUP, material=MATERIAL.format(dt=DT), g=G, steps=10)
    deck.write_text(text.replace("nve/sphere/gravity {} vector 1 0 -1".format(G), "nve/sphere/gravity " + arguments))
    proc = run_cases.run_deck(liggghts, str(deck), {}, str(tmp_path), check=False)
    assert proc.returncode != 0
    assert "fix nve/sphere/gravity: " + message in proc.stdout, proc.stdout[-1500:]
