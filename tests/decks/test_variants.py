"""Every optimized variant that the package registers runs, for a pair style, a primitive wall
and a mesh wall, without LIGGGHTS' "not located in any whitelist ... unoptimized" warning:
normal {hooke, hooke/stiffness, hertz, hertz/stiffness} x tangential {no_history, history} x
cohesion {linear/irreversible, willett/capillary, sjkr, sjkr2, easo/capillary/viscous} x rolling
{off, epsd2}, and luding's normal model with cohesion off. One deck, one `clear` per variant.

Every other sub-model that LIGGGHTS 3.8 ships runs with our styles through the generic contact
model (register_generic.cpp), with LIGGGHTS' warning and our note; surface superquadric, which
this build lacks, stops with an error naming the combination."""
import itertools
import os
import subprocess

import pytest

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
fix p26 all property/global coefficientRollingViscousDamping peratomtypepair 2 0.1 0.1 0.1 0.1
fix p27 all property/global coefficientMaxElasticStiffness peratomtypepair 2 2 2 2 2
fix p28 all property/global surfaceEnergy peratomtypepair 2 0.01 0.01 0.01 0.01
fix p29 all property/global adhesionExponent scalar 1.5
fix p30 all property/global overlapExponent scalar 1.5
fix p31 all property/global FluidViscosity peratomtypepair 2 0.001 0.001 0.001 0.001
fix p32 all property/global FrictionViscosity peratomtypepair 2 0.001 0.001 0.001 0.001
fix p33 all property/global coeffFrictionStiffness peratomtypepair 2 0.5 0.5 0.5 0.5
fix p34 all property/global rollingStiffness scalar 10
fix p35 all property/global coeffRollingStiffness peratomtypepair 2 0.1 0.1 0.1 0.1
fix p36 all property/global coefficientYieldRatio peratomtype 0.5 0.5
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
{surface_fix}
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


def _block(model):
    # LIGGGHTS' multicontact surface model needs its fix (see its hydrogel tutorial).
    surface_fix = "fix mc all multicontact/halfspace geometric_prefactor 1.125" if "multicontact" in model else ""
    return BLOCK.format(properties=PROPERTIES, model=model, mesh=MESH, setup=run_cases.GRANULAR_SETUP,
                        surface_fix=surface_fix)


def _run_blocks(liggghts, tmp_path, models):
    deck = tmp_path / "in.variants"
    deck.write_text("".join(_block(m) for m in models))
    return subprocess.run([liggghts, "-in", str(deck), "-log", "none"], cwd=str(tmp_path),
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, errors="replace",
                          env=run_cases.mpi_env())


def test_every_registered_variant_runs_optimized(liggghts, tmp_path):
    models = list(variants())
    proc = _run_blocks(liggghts, tmp_path, models)
    tail = proc.stdout[-3000:]
    assert proc.returncode == 0, tail
    assert proc.stdout.count("variant-done") == len(models) == 84, tail
    assert "whitelist" not in proc.stdout
    assert "Style collision" not in proc.stdout


# Every sub-model of LIGGGHTS 3.8 at least once, the others at an optimized base (hertz, history).
ALL_NORMALS = NORMALS + ["hooke/hysteresis", "luding", "thornton_ning", "edinburgh", "edinburgh/stiffness"]
ALL_TANGENTIALS = [None, "no_history", "history", "tan_luding"]  # None: tangential off
ALL_ROLLINGS = [None, "cdt", "epsd", "epsd2", "epsd3", "luding"]
OUR_STYLES = ["linear/irreversible", "willett/capillary"]


def _model(normal="hertz", tangential="history", cohesion="willett/capillary", rolling=None, surface=None):
    words = ["model", normal] + (["tangential", tangential] if tangential else []) + ["cohesion", cohesion]
    words += (["rolling_friction", rolling] if rolling else []) + (["surface", surface] if surface else [])
    return " ".join(words)


def other_combinations():
    models = []
    for c in OUR_STYLES:
        models += [_model(normal=n, cohesion=c) for n in ALL_NORMALS]
        models += [_model(tangential=t, cohesion=c) for t in ALL_TANGENTIALS]
        models += [_model(rolling=r, cohesion=c) for r in ALL_ROLLINGS]
        models += [_model(cohesion=c, surface="multicontact")]
    return list(dict.fromkeys(models))


def test_every_sub_model_runs_with_our_styles(liggghts, tmp_path):
    models = other_combinations()
    generic = [m for m in models if m not in set(variants())]
    proc = _run_blocks(liggghts, tmp_path, models)
    assert proc.returncode == 0, proc.stdout[-3000:]
    assert proc.stdout.count("variant-done") == len(models)
    # Pair, primitive wall and mesh wall of each generic block: LIGGGHTS' warning and our note.
    assert proc.stdout.count("not located in any whitelist") == 3 * len(generic) == 3 * 24
    assert proc.stdout.count("has no optimized variant in this build") == 3 * len(generic)
    for named in ("model hertz tangential off cohesion willett/capillary rolling_friction off surface default",
                  "model hertz tangential history cohesion linear/irreversible rolling_friction cdt surface default",
                  "model hertz tangential history cohesion willett/capillary rolling_friction off surface multicontact"):
        assert "(" + named + ") has no optimized variant" in proc.stdout, named
    assert "Style collision" not in proc.stdout


@pytest.mark.parametrize("where", ["pair", "wall"])
def test_unsupported_surface_model_stops_with_its_combination(liggghts, tmp_path, where):
    """Debian's LIGGGHTS has no superquadric particles: the combination is named, with what works."""
    superquadric = _model(surface="superquadric")
    deck = _block(superquadric)
    if where == "wall":
        deck = deck.replace("pair_style gran " + superquadric, "pair_style gran " + _model())
    (tmp_path / "in.unsupported").write_text(deck)
    proc = subprocess.run([liggghts, "-in", "in.unsupported", "-log", "none"], cwd=str(tmp_path),
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, errors="replace",
                          env=run_cases.mpi_env())
    assert proc.returncode != 0
    named = "pair_style gran" if where == "pair" else "fix plane wall/gran"
    message = (named + " (model hertz tangential history cohesion willett/capillary rolling_friction off "
               "surface superquadric): this LIGGGHTS build has no superquadric particles")
    assert message in proc.stdout, proc.stdout[-2000:]
    assert "Use surface default" in proc.stdout and "optimized: normal {hooke, hooke/stiffness" in proc.stdout
