#!/usr/bin/env python3
"""One table of a session's build-against-build trials (each a bench/build_cost.py result in
bench/results/): per trial its rounds, the median and the fastest-run speed-ups of B over A for
dry and Willett 42 nl, and whether every round's last dumps were the same to the byte.

    /usr/bin/python3 bench/tried_table.py --trial build_cost_NAME "what B changed" [--trial ...] \\
        --out bench/results/tried_sessionNN.csv
"""
import argparse
import os
import sys
import time

import pandas as pd

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RESULTS = os.path.join(ROOT, "bench", "results")
sys.path.insert(0, os.path.join(ROOT, "bench"))
import benchmeta  # noqa: E402


def trial_row(results, name, change):
    ratios = pd.read_csv(os.path.join(results, name + "_ratios.csv"))
    if ratios["nprocs"].nunique() != 1:
        sys.exit("{}: runs on {} numbers of ranks; a trial row is one".format(name, ratios["nprocs"].nunique()))
    fastest = pd.read_csv(os.path.join(results, name + "_fastest.csv")).set_index("model")["speed_up_b_over_a"]
    return dict(change=change, rounds=len(ratios),
                dry_median=ratios["dry_speed_up_b_over_a"].median(),
                willett_median=ratios["willett_speed_up_b_over_a"].median(),
                dry_fastest=fastest["dry"], willett_fastest=fastest["willett"],
                same_last_dumps=bool(ratios["same_last_dumps"].all()), results=name)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--trial", nargs=2, action="append", required=True, metavar=("NAME", "CHANGE"),
                   help="a build_cost result's name in --results and what its build B changed")
    p.add_argument("--results", default=RESULTS)
    p.add_argument("--out", required=True)
    args = p.parse_args(argv)
    started = time.time()
    frame = pd.DataFrame([trial_row(args.results, name, change) for name, change in args.trial])
    frame.to_csv(args.out, index=False, float_format="%.4g")
    benchmeta.write_meta(os.path.dirname(os.path.abspath(args.out)), os.path.splitext(os.path.basename(args.out))[0],
                         started)
    print(frame.to_string(index=False))


if __name__ == "__main__":
    main()
