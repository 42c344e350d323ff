#!/usr/bin/env python3
"""What the walls' share of the bond range costs: a settled box of grains (bench/decks/in.wall_range:
radii 0.8-1.1 mm, one atom type shared with six dry primitive walls, liquidBridgeVolume given for
that type pair) timed dry, with Willett bridges and the contact distance factor the style now
registers (grain pairs only: the walls are dry), and with the factor it registered before
(issue 10: a wall counted as wet whether or not its model had the style, so the factor was set
by the grain-wall range, s_crit(2 r_min) / r_min). The old factor is imposed with
`neigh_modify contact_distance_factor`, which gives the same neighbour lists the old code built.
Interleaved rounds, one core; ratios within each round.

    /usr/bin/python3 bench/wall_range_cost.py [--rounds 3] [--steps 2000]

Writes bench/results/wall_range_cost.csv, .png and .meta.json; the packing is kept in
runs/bench_wall_range/ and reused.
"""
import argparse
import os
import re
import sys
import time

import pandas as pd

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)
sys.path.insert(0, os.path.join(ROOT, "bench"))
sys.path.insert(0, os.path.join(ROOT, "inputs", "verify"))
import benchmeta  # noqa: E402
import run_cases  # noqa: E402
from postproc import cohesion_laws  # noqa: E402

DECK = os.path.join(ROOT, "bench", "decks", "in.wall_range")
R_MIN, VB, THETA = 0.8e-3, 42e-12, 20.0
LOOP = re.compile(r"Loop time of ([\d.e+-]+) on \d+ procs for (\d+) steps with (\d+) atoms")


def factors():
    """(pairs only, as now; walls counted, as before) for the packing's smallest grains."""
    pair = 1.0 + 1.1 * cohesion_laws.willett_rupture_distance(R_MIN, VB, THETA) / (2 * R_MIN)
    wall = 1.0 + 1.1 * cohesion_laws.willett_rupture_distance(2 * R_MIN, VB, THETA) / R_MIN
    return pair, wall


def run(liggghts, work, variables):
    proc = run_cases.run_deck(liggghts, DECK, dict({"here": os.path.dirname(DECK)}, **variables), work)
    seconds, steps, atoms = LOOP.findall(proc.stdout)[-1]
    neighbours = float(re.findall(r"Ave neighs/atom = ([\d.e+-]+)", proc.stdout)[-1])
    registered = re.findall(r"contact distance factor ([\d.e+-]+)", proc.stdout)
    return {"seconds": float(seconds), "steps": int(steps), "grains": int(atoms),
            "neighbours_per_grain": neighbours, "registered_factor": float(registered[0]) if registered else None}


def packing(liggghts, work):
    """The settled box (filled once, then reused): the path of its data file."""
    path = os.path.join(work, "packing.data")
    if not os.path.exists(path):
        print("filling the box (about a minute) ->", path, flush=True)
        run(liggghts, work, {"fill": 1, "packing": path})
    return path


def arguments(doc, argv):
    p = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--liggghts", default=os.path.join(ROOT, "build", "liggghts"))
    p.add_argument("--rounds", type=int, default=3)
    p.add_argument("--steps", type=int, default=2000)
    p.add_argument("--out", default=os.path.join(ROOT, "bench", "results"))
    return p.parse_args(argv)


def timed_rounds(args, configs):
    """Every config (name, deck variables, extra columns; the first is dry) once per round on
    the box, interleaved; per config the first round's sizes, the best time, and the median
    and range of its ratio to dry within the rounds."""
    work = os.path.join(ROOT, "runs", "bench_wall_range")
    box = packing(args.liggghts, work)
    rows = []
    for k in range(args.rounds):
        for name, variables, extra in configs:
            row = run(args.liggghts, work, dict(variables, fill=0, packing=box, steps=args.steps))
            rows.append(dict(row, config=name, round=k, **extra))
            print("round {} {:38s} {:6.2f} s  {:5.2f} neighbours/grain".format(
                k, name, row["seconds"], row["neighbours_per_grain"]), flush=True)
    table = pd.DataFrame(rows)
    dry = table[table["config"] == configs[0][0]].set_index("round")["seconds"]
    table["ratio_to_dry"] = table["seconds"] / table["round"].map(dry)
    firsts = {c: (c, "first") for c in table.columns if c not in ("config", "round", "seconds", "ratio_to_dry")}
    return table.groupby("config", sort=False).agg(
        seconds_best=("seconds", "min"), ratio_median=("ratio_to_dry", "median"),
        ratio_min=("ratio_to_dry", "min"), ratio_max=("ratio_to_dry", "max"), **firsts).reset_index()


def main(argv=None):
    args = arguments(__doc__, argv)
    started = time.time()
    pair, wall = factors()
    configs = [("dry", {"wet": 0}, {"expected_factor": None}),
               ("willett 42 nl, factor now (pairs)", {"wet": 1}, {"expected_factor": pair}),
               ("willett 42 nl, factor before (walls)", {"wet": 1, "cdf": wall}, {"expected_factor": wall})]
    best = timed_rounds(args, configs)
    os.makedirs(args.out, exist_ok=True)
    best.to_csv(os.path.join(args.out, "wall_range_cost.csv"), index=False)
    print(best.to_string(index=False))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.bar(range(len(best)), best["ratio_median"], color=["0.6", "C0", "C3"])
    for x, (r, n) in enumerate(zip(best["ratio_median"], best["neighbours_per_grain"])):
        ax.text(x, r + 0.02, "{:.2f}x\n{:.1f} neighbours/grain".format(r, n), ha="center", fontsize=8)
    ax.set_xticks(range(len(best)))
    ax.set_xticklabels(best["config"], fontsize=8)
    ax.axhline(1.0, color="k", lw=0.5)
    ax.set_ylabel("time per step / dry (median of rounds)")
    ax.set_ylim(0, 1.25 * best["ratio_median"].max())
    ax.set_title("Dry primitive walls: contact distance from the pairs only ({} grains, {} steps, {} rounds)".format(
        int(best["grains"].iloc[0]), args.steps, args.rounds), fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "wall_range_cost.png"), dpi=110)
    benchmeta.write_meta(args.out, "wall_range_cost", started)
    print("wrote", args.out)


if __name__ == "__main__":
    main()
