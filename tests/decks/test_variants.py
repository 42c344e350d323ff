"""Every optimized variant that the package registers runs, for a pair style, a primitive wall
and a mesh wall, without LIGGGHTS' "not located in any whitelist ... unoptimized" warning:
normal {hooke, hooke/stiffness, hertz, hertz/stiffness} x tangential {no_history, history} x
cohesion {linear/irreversible, willett/capillary, sjkr, sjkr2, easo/capillary/viscous} x rolling
{off, epsd2}, and luding's normal model with cohesion off. One deck, one `clear` per variant."""
import itertools
import os
import subprocess

import run_cases

NORMALS = ["hooke", "hooke/stiffness", "hertz", "hertz/stiffness"]
TANGENTIALS = ["no_history", "history"]
COHESIONS = ["linear/irreversible", "willett/capillary", "sjkr", "sjkr2", "easo/capillary/viscous"]
ROLLINGS = [None, "epsd2"]
MESH = os.path.join(run_cases.ROOT, "meshes", "verify_plane.stl")

# Every property any of these models reads; types: 1 particles, 2 walls.
PROPERTIES = """
fix p01 all property/global youngsModulus peratomtype 5e6 5e6
fix p02 all property/global poissonsRatio peratomtype 0.3 0.3
fix p03 all property/global coefficientRestitution peratomtypepair 2 0.5 0.5 0.5 0.5
fix p04 all property/global coefficientFriction peratomtypepair 2 0.5 0.5 0.5 0.5
fix p05 all property/global characteristicVelocity scalar 1.0
fix p06 all property/global kn peratomtypepair 2 100 100 100 100
fix p07 all property/global kt peratomtypepair 2 100 100 100 100
fix p08 all property/global gamman peratomtypepair 2 1e-3 1e-3 1e-3 1e-3
fix p09 all property/global gammat peratomtypepair 2 1e-3 1e-3 1e-3 1e-3
fix p10 all property/global coefficientRollingFriction peratomtypepair 2 0.1 0.1 0.1 0.1
fix p11 all property/global cohesionEnergyDensity peratomtypepair 2 1000 1000 1000 1000
fix p12 all property/global surfaceLiquidContentInitial scalar 0.01
fix p13 all property/global fluidViscosity scalar 0.001
fix p14 all property/global minSeparationDistanceRatio scalar 1.01
fix p15 all property/global maxSeparationDistanceRatio scalar 1.1
fix p16 all property/global surfaceTension scalar 0.02
fix p17 all property/global contactAngle peratomtype 20 20
fix p18 all property/global maxAdhesiveForce peratomtypepair 2 0.0013 0.0013 0.0013 0.0013
fix p19 all property/global adhesionStiffness peratomtypepair 2 50 50 50 50
fix p20 all property/global liquidBridgeVolume peratomtypepair 2 42e-12 42e-12 42e-12 42e-12
fix p21 all property/global LoadingStiffness peratomtypepair 2 100 100 100 100
fix p22 all property/global UnloadingStiffness peratomtypepair 2 500 500 500 500
fix p23 all property/global coefficientAdhesionStiffness peratomtypepair 2 0.5 0.5 0.5 0.5
fix p24 all property/global coefficientPlasticityDepth peratomtypepair 2 0.05 0.05 0.05 0.05
fix p25 all property/global pullOffForce peratomtypepair 2 0.001 0.001 0.001 0.001
"""

BLOCK = """
clear
include {setup}
region box block -0.01 0.01 -0.01 0.01 -0.002 0.01 units box
create_box 2 box
neighbor 6e-4 bin
neigh_modify delay 0
{properties}
pair_style gran {model}
pair_coeff * *
fix plane all wall/gran {model} primitive type 2 zplane 0.0
fix mesh all mesh/surface file {mesh} type 2 move 0 0 0.004
fix meshwall all wall/gran {model} mesh n_meshes 1 meshes mesh
timestep 1e-6
create_atoms 1 single -0.003 0.003 0.00099 units box
create_atoms 1 single -0.003 0.003 0.00298 units box
create_atoms 1 single 0.003 -0.003 0.00501 units box
set atom * diameter 0.002 density 2500
fix nve all nve/sphere
run 20
print "variant-done {model}"
"""


def variants():
    for n, t, c, r in itertools.product(NORMALS, TANGENTIALS, COHESIONS, ROLLINGS):
        model = "model {} tangential {} cohesion {}".format(n, t, c)
        yield model + (" rolling_friction {}".format(r) if r else "")
    for t, r in itertools.product(TANGENTIALS, ROLLINGS):
        yield "model luding tangential {}".format(t) + (" rolling_friction {}".format(r) if r else "")


def test_every_registered_variant_runs_optimized(liggghts, tmp_path):
    models = list(variants())
    deck = tmp_path / "in.variants"
    deck.write_text("".join(BLOCK.format(properties=PROPERTIES, model=m, mesh=MESH, setup=run_cases.GRANULAR_SETUP) for m in models))
    proc = subprocess.run([liggghts, "-in", str(deck), "-log", "none"], cwd=str(tmp_path),
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, errors="replace",
                          env=run_cases.mpi_env())
    tail = proc.stdout[-3000:]
    assert proc.returncode == 0, tail
    assert proc.stdout.count("variant-done") == len(models) == 84, tail
    assert "whitelist" not in proc.stdout
    assert "Style collision" not in proc.stdout
