#!/usr/bin/env python3
"""What the event correction costs: the settled box of bench/decks/in.wall_range (5,300 grains,
dry primitive walls) timed dry, and with Willett 42 nl bridges and linear/irreversible bonds
(the paper's f0, k_c), each with the styles' event_correction on and off. Interleaved rounds,
one core; ratios to dry within each round, their median.

    /usr/bin/python3 bench/event_correction_cost.py [--rounds 3] [--steps 2000]

Writes bench/results/event_correction_cost.csv and .meta.json (the packing: runs/bench_wall_range/).
"""
import os
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "bench"))
import benchmeta  # noqa: E402
import wall_range_cost  # noqa: E402

CONFIGS = [("dry", {"wet": 0}, {}), ("willett 42 nl, correction on", {"wet": 1, "ec": 1}, {}),
           ("willett 42 nl, correction off", {"wet": 1, "ec": 0}, {}),
           ("linear_irreversible, correction on", {"wet": 2, "ec": 1}, {}),
           ("linear_irreversible, correction off", {"wet": 2, "ec": 0}, {})]


def main(argv=None):
    args = wall_range_cost.arguments(__doc__, argv)
    started = time.time()
    best = wall_range_cost.timed_rounds(args, CONFIGS)
    os.makedirs(args.out, exist_ok=True)
    best.to_csv(os.path.join(args.out, "event_correction_cost.csv"), index=False)
    print(best.to_string(index=False))
    benchmeta.write_meta(args.out, "event_correction_cost", started)


if __name__ == "__main__":
    main()
