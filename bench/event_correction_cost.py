#!/usr/bin/env python3
"""What the event correction costs: the settled box of bench/decks/in.wall_range (5,300 grains,
dry primitive walls) timed dry, and with Willett 42 nl bridges and linear/irreversible bonds
(the paper's f0, k_c), each with the styles' event_correction on and off. Interleaved rounds,
one core; ratios to dry within each round, their median.

    /usr/bin/python3 bench/event_correction_cost.py [--rounds 3] [--steps 2000]

Writes bench/results/event_correction_cost.csv and .meta.json (the packing: runs/bench_wall_range/).
"""
import argparse
import os
import sys
import time

import pandas as pd

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "bench"))
import benchmeta  # noqa: E402
import wall_range_cost  # noqa: E402

CONFIGS = [("dry", {"wet": 0}), ("willett 42 nl, correction on", {"wet": 1, "ec": 1}),
           ("willett 42 nl, correction off", {"wet": 1, "ec": 0}),
           ("linear_irreversible, correction on", {"wet": 2, "ec": 1}),
           ("linear_irreversible, correction off", {"wet": 2, "ec": 0})]


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--liggghts", default=os.path.join(ROOT, "build", "liggghts"))
    p.add_argument("--rounds", type=int, default=3)
    p.add_argument("--steps", type=int, default=2000)
    p.add_argument("--out", default=os.path.join(ROOT, "bench", "results"))
    args = p.parse_args(argv)
    started = time.time()
    work = os.path.join(ROOT, "runs", "bench_wall_range")
    packing = wall_range_cost.packing(args.liggghts, work)
    rows = []
    for k in range(args.rounds):
        for name, variables in CONFIGS:
            row = wall_range_cost.run(args.liggghts, work, dict(variables, fill=0, packing=packing, steps=args.steps))
            rows.append(dict(row, config=name, round=k))
            print("round {} {:38s} {:6.2f} s".format(k, name, row["seconds"]), flush=True)
    table = pd.DataFrame(rows)
    dry = table[table["config"] == "dry"].set_index("round")["seconds"]
    table["ratio_to_dry"] = table["seconds"] / table["round"].map(dry)
    best = table.groupby("config", sort=False).agg(
        grains=("grains", "first"), steps=("steps", "first"), neighbours_per_grain=("neighbours_per_grain", "first"),
        seconds_best=("seconds", "min"), ratio_median=("ratio_to_dry", "median"),
        ratio_min=("ratio_to_dry", "min"), ratio_max=("ratio_to_dry", "max")).reset_index()
    os.makedirs(args.out, exist_ok=True)
    best.to_csv(os.path.join(args.out, "event_correction_cost.csv"), index=False)
    print(best.to_string(index=False))
    benchmeta.write_meta(args.out, "event_correction_cost", started)


if __name__ == "__main__":
    main()
