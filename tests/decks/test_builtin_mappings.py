"""The mappings of LIGGGHTS' built-in cohesion models (inputs/models/*.in) do what their comments
say, through LIGGGHTS: luding's pull-off force attracts (LIGGGHTS adds pullOffForce to the normal
force with the sign of a repulsion, so the model file must give it negative)."""
import re

import pytest

import run_cases

DECK = """atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single vel yes
units si
region box block -0.01 0.01 -0.01 0.01 -0.01 0.01 units box
create_box 3 box
neighbor 2e-4 bin
variable kn equal {kn}
variable dq string '"'
fix m_mu all property/global coefficientFriction peratomtypepair 3 0.5 0.5 0.5 0.5 0.5 0.5 0.5 0.5 0.5
include {models}/luding.in
pair_style gran model ${{normal_model}} tangential history ${{cohesion_args}} ${{model_settings}}
pair_coeff * *
create_atoms 1 single 0 0 0 units box
create_atoms 1 single 0 0 {z2} units box
set group all diameter 0.002 density 2500
fix hold all move linear 0 0 0
timestep 1e-6
variable fz2 equal fz[2]
run 1
print "upper grain force ${{fz2}}"
"""


def test_luding_pull_off_force_attracts(liggghts, tmp_path):
    kn, overlap = 100.0, 2e-6
    text = open(run_cases.ROOT + "/inputs/models/luding.in").read()
    f0 = float(re.search(r"pullOffForce peratomtypepair 3 (\S+)", text).group(1))
    deck = tmp_path / "in.luding_pair"
    deck.write_text(DECK.format(kn=kn, models=run_cases.ROOT + "/inputs/models", z2=0.002 - overlap))
    proc = run_cases.run_deck(liggghts, str(deck), {}, str(tmp_path))
    fz = float(re.search(r"upper grain force (\S+)", proc.stdout).group(1))
    # loading branch k1 delta, plus f_0 as LIGGGHTS adds it: the mapping's 1.3 mN attraction
    assert fz == pytest.approx(kn * overlap + f0, rel=1e-6)
    assert f0 == pytest.approx(-0.0013) and fz < 0
