#!/usr/bin/env python3
"""The sector-against-ring checks of fix periodic/sector, shared by tests/decks/test_sector.py and
bench/sector_cost.py: build the grains (make_grains.py), run in.sector_ring for the sector and
for the full ring of rotated copies, compare the final states (compare.py).

The scene: dimers of touching grains (r = 0.50 and 0.45 mm) on the bottom against the outer
wall of a ring cell (R_i 10 mm, R_o 30 mm), turning at 10 rad/s, hertz + tangential history +
rolling friction epsd2, primitive cylinder and bottom walls, dry or with Willett bridges inside
the dimers. The dimers cross the seam with their contacts and never collide, so the motion is
not chaotic and sector and ring must agree to round-off. In denser, colliding scenes the ring
itself (copy against copy) loses round-off agreement within ~1000 steps: no sector test can be
sharper than that floor, which compare.py reports next to every result.

    python3 inputs/sector/sector_cases.py --liggghts build/liggghts --out runs/sector
"""
import argparse
import json
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "inputs", "verify"))
sys.path.insert(0, HERE)

import compare  # noqa: E402
import run_cases  # noqa: E402

DECK = os.path.join(HERE, "in.sector_ring")
R_OUT = 0.030
OMEGA = 10.0                   # rad/s, the dimers' initial rotation
V_REF = OMEGA * R_OUT          # m/s, velocity scale of the comparison
W_REF = V_REF / 0.00045        # rad/s, spin scale (rolling of the smaller grain)
STEPS = 15000                  # 0.15 s at dt = 1e-5 s
SCENE = {"chain_scale": 0.5, "chain_length": 2, "omega": OMEGA, "overlap": 3e-6, "e": 0.1}
# 'processors 1 1 N' splits the box at equal heights: with these boxes (z from, to) a split lies at
# z = 0.47 mm, between the centres of each dimer's larger (0.497 mm) and smaller grain (0.447 mm).
BOX_Z = {1: (0.0, 0.006), 2: (-0.004, 0.00494), 4: (-0.00283, 0.00377)}
BOUND = 1e-10                  # relative agreement required of sector and ring


def make_grains(workdir, angle, start=0.0, nprocs=1):
    """Writes sector.data and ring.data for the scene into workdir; returns workdir."""
    os.makedirs(workdir, exist_ok=True)
    cmd = [sys.executable, os.path.join(HERE, "make_grains.py"), "--chains", "--angle", str(angle),
           "--start", str(start), "--copies", str(int(round(360.0 / angle))), "--r-out", str(R_OUT),
           "--chain-scale", str(SCENE["chain_scale"]), "--chain-length", str(SCENE["chain_length"]),
           "--omega", str(SCENE["omega"]), "--overlap", str(SCENE["overlap"]),
           "--box-z", str(BOX_Z[nprocs][0]), str(BOX_Z[nprocs][1]), "--out", workdir]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    return workdir


def run(liggghts, workdir, data, sector, out, nprocs=1, check=True, **variables):
    """Runs in.sector_ring; returns (LIGGGHTS' output, seam crossings or None)."""
    v = {"here": HERE, "data": data, "sector": sector, "out": out, "steps": STEPS, "e": SCENE["e"]}
    v.update(variables)
    proc = run_cases.run_deck(liggghts, DECK, v, workdir, nprocs=nprocs, check=check)
    found = re.findall(r"seam crossings: (\d+)", proc.stdout)
    return proc.stdout, (int(found[-1]) if found else None)


def compare_runs(sector_dump, ring_dump, angle, start=0.0):
    return compare.compare(sector_dump, ring_dump, angle, start, R_OUT, V_REF, W_REF)


def worst(result):
    return max(result["position"], result["velocity"], result["omega"])


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--liggghts", default=os.path.join(ROOT, "build", "liggghts"))
    ap.add_argument("--out", default=os.path.join(ROOT, "runs", "sector"))
    a = ap.parse_args()
    results = []
    for cohesion in ("off", "willett"):
        for angle, start in ((90.0, 0.0), (30.0, 10.0)):
            base = os.path.join(a.out, "{}-{:g}".format(cohesion, angle))
            ring_dir = make_grains(os.path.join(base, "grains1"), angle, start)
            ring_out = os.path.join(base, "ring.txt")
            run(a.liggghts, base, os.path.join(ring_dir, "ring.data"), 0, ring_out, cohesion=cohesion)
            for nprocs in (1, 2, 4):
                grains = make_grains(os.path.join(base, "grains{}".format(nprocs)), angle, start, nprocs)
                out = os.path.join(base, "sector-np{}.txt".format(nprocs))
                _, crossings = run(a.liggghts, base, os.path.join(grains, "sector.data"), angle, out,
                                   nprocs=nprocs, start=start, cohesion=cohesion)
                r = compare_runs(out, ring_out, angle, start)
                r.update(cohesion=cohesion, angle=angle, ranks=nprocs, crossings=crossings)
                results.append(r)
                print(json.dumps(r))
    with open(os.path.join(a.out, "summary.json"), "w") as f:
        json.dump(results, f, indent=1)


if __name__ == "__main__":
    main()
