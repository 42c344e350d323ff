#!/usr/bin/env python3
"""Study 20: the fused pair loop (doc/fused_pair_loop.md) against LIGGGHTS' own loop
(`-var fused_loop 0`) in the shear stage: dry and Willett 42 nl (cut list) with each loop, on the
same grains, on each number of ranks, in interleaved rounds (bench/neighlist_cost.py's runner).
Per round and number of ranks: the fused loop's speed-up for each model, Willett's cost over dry
with each loop, and whether each pair's last particle dumps are the same to the byte (they must be:
Willett's fused runs add the forces in the list's order, `-var fused_list_order 1`, as LIGGGHTS'
loop does; the deck's default groups them, which is faster, bench/build_cost.py study 37b).

    /usr/bin/python3 bench/fused_loop_cost.py --scene demo --packing P --steps 6000
    /usr/bin/python3 bench/fused_loop_cost.py --scene paper --dry R --willett R --var sector 45

Writes bench/results/NAME.csv (every run; NAME default fused_loop_cost), NAME_ratios.csv (per
round) and NAME.meta.json.
"""
import argparse
import os
import sys
import time

import pandas as pd

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "bench"))
import benchmeta  # noqa: E402
import neighlist_cost  # noqa: E402

VARIANTS = [("dry_fused", "dry", {}), ("dry_generic", "dry", {"fused_loop": 0}),
            ("willett_fused", "willett", {"neighlist_bonded": 1, "fused_list_order": 1}),
            ("willett_generic", "willett", {"neighlist_bonded": 1, "fused_loop": 0})]
SAME = [("dry_generic", "dry_fused"), ("willett_generic", "willett_fused")]


def ratios(frame):
    rows = []
    for (k, n), r in frame.groupby(["round", "nprocs"]):
        rate = r.set_index("variant")["grain_steps_per_s"]
        same = r.set_index("variant")["same_last_dump"]
        rows.append({"round": k, "nprocs": n,
                     "dry_speed_up": rate["dry_fused"] / rate["dry_generic"],
                     "willett_speed_up": rate["willett_fused"] / rate["willett_generic"],
                     "willett_over_dry_fused": rate["dry_fused"] / rate["willett_fused"],
                     "willett_over_dry_generic": rate["dry_generic"] / rate["willett_generic"],
                     "same_last_dumps": bool(same["dry_fused"]) and bool(same["willett_fused"])})
    return pd.DataFrame(rows)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    neighlist_cost.add_start_options(p)
    benchmeta.add_run_options(p, ROOT, "bench_fused", "fused_loop_cost")
    args = p.parse_args(argv)
    neighlist_cost.check_start_options(p, args)
    started = time.time()
    rows = neighlist_cost.run_rounds(args, VARIANTS, {"dry": args.dry, "willett": args.willett}, SAME)
    neighlist_cost.write_results(args, rows, ratios, started)


if __name__ == "__main__":
    main()
