"""LIGGGHTS' own tutorial decks (liggghts-doc) with our cohesion styles swapped in for the model
they use, on the pair style and on every wall (tutorial_decks.py): they run through, lose no
grain (`thermo_modify lost error`; the stock binary runs the same shortened decks with their own
models as the control), and show bonds forming and breaking, between grains and with the walls.

- cohesion: LIGGGHTS' cohesion tutorial (sjkr replaced), three primitive walls, one atom type
  for grains and walls; also on 2 MPI ranks;
- movingMeshGran: a bucket (STL mesh) that moves and turns, primitive box walls (the bucket's
  wall is defined after the first run, where LIGGGHTS accepts no wall/gran/local compute, so
  its bonds are not counted);
- conveyor: grains of two sizes from insert/stream onto mesh walls, one with a surface velocity.
"""
import os
import re
import subprocess

import pytest

import run_cases
import tutorial_decks

STOCK = "/usr/bin/liggghts"
# name, deck, smallest template radius [m], run-length scale (the suite's time budget)
TUTORIALS = [("cohesion", "in.cohesion", 0.0015, 1.0),
             ("movingMeshGran", "in.movingMeshGran", 0.04, 0.3),
             ("conveyor", "in.conveyor", 0.015, 0.5)]
RUNS = [(t, s, 1) for t in TUTORIALS for s in ("linear_irreversible", "willett")]
RUNS.append((TUTORIALS[0], "willett", 2))


def _run(executable, deck, nprocs=1):
    cmd = [executable, "-in", os.path.basename(deck), "-log", "none"]
    if nprocs > 1:
        cmd = run_cases.mpi_command(nprocs) + cmd
    proc = subprocess.run(["stdbuf", "-o0"] + cmd, cwd=os.path.dirname(deck), stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, text=True, errors="replace", env=run_cases.mpi_env())
    assert proc.returncode == 0 and "ERROR" not in proc.stdout, proc.stdout[-3000:]
    return int(re.search(r"^final atoms (\d+)", proc.stdout, re.M).group(1)), proc.stdout


@pytest.fixture(scope="module")
def stock_atoms(tmp_path_factory):
    """Grains at the end of each shortened tutorial with its own models, stock LIGGGHTS."""
    atoms = {}
    for name, deck, r_min, scale in TUTORIALS:
        path, _, _ = tutorial_decks.prepare(name, deck, None, str(tmp_path_factory.mktemp("stock")), r_min, scale=scale)
        atoms[name] = _run(STOCK, path)[0]
    return atoms


@pytest.mark.parametrize("tutorial,style,nprocs", RUNS,
                         ids=["{}-{}-np{}".format(t[0], s, n) for t, s, n in RUNS])
def test_tutorial_with_our_style(liggghts, tmp_path, stock_atoms, tutorial, style, nprocs):
    name, deck, r_min, scale = tutorial
    path, primitive, mesh = tutorial_decks.prepare(name, deck, style, str(tmp_path), r_min, scale=scale)
    atoms, output = _run(liggghts, path, nprocs)
    # The same grains inserted as in the stock run, and none lost (lost error) in either.
    assert atoms == stock_atoms[name]

    events = tutorial_decks.observed_bonds(os.path.dirname(path), primitive, mesh)
    for where, seen in events.items():
        assert seen["snapshots"] > 10 and seen["flags"] <= {0.0, 1.0}, (where, seen)
    assert events["pair"]["formed"] > 100 and events["pair"]["ruptured"] > 10, events["pair"]
    walls = [seen for where, seen in events.items() if where != "pair"]
    assert sum(w["formed"] for w in walls) > 10 and sum(w["ruptured"] for w in walls) > 0, events


LIQUID_LINE = re.compile(r"^\s*\d+\s+(\d+)\s+([-\d.e+]+)\s+([-\d.e+]+)\s+([-\d.e+]+)\s+([-\d.e+]+)\s+([-\d.e+]+)\s*$", re.M)


@pytest.mark.parametrize("nprocs", [1, 2])
def test_cohesion_tutorial_with_liquid_migration(liggghts, tmp_path, stock_atoms, nprocs):
    """LIGGGHTS' cohesion tutorial with willett/migration (one atom type for grains and walls,
    grains inserted from templates during the run): every inserted grain gets its film at
    insertion, and at the end films + bridges hold exactly 1% of the grains' volume, after
    bridges formed and ruptured between grains and with the walls."""
    name, deck, r_min, scale = TUTORIALS[0]
    path, _, _ = tutorial_decks.prepare(name, deck, "willett_migration", str(tmp_path), r_min, scale=scale)
    atoms, output = _run(liggghts, path, nprocs)
    assert atoms == stock_atoms[name]
    assert "liquid check done" in output
    n, volume, total, bridges, ruptures, dropped = (float(x) for x in LIQUID_LINE.findall(output)[-1])
    assert int(n) == atoms
    assert total == pytest.approx(tutorial_decks.MIGRATION_FILM_FRACTION * volume, rel=1e-12)
    assert bridges > 50 and ruptures > 10, (bridges, ruptures)
    assert abs(dropped) < 1e-12 * total
