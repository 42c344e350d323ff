#!/usr/bin/env python3
"""Study 15: the speed-up from 1 to 2 ranks in steady shear, and a model's cost against dry's on
each number of ranks, from restart files of the paper series' runs (bench/paper.py writes them):
each case's shear stage resumed for --steps steps on 1 rank and on 2, in interleaved rounds
(the order of the ranks and of the cases alternates from round to round, so a drift of the
machine falls on both sides).

Why from restart files: a run spends its time in the steady flow, whose contacts, bridges and
ghost layers are not those of the settled packing that study 8c starts from; and each resume
starts from the same state, so the rounds differ only by the machine.

    /usr/bin/python3 bench/rank_scaling.py dry=/var/tmp/wetgran/paper25/paper/dry_s15485863/restart.0 \\
        willett_42nl=/var/tmp/wetgran/paper/paper/willett_42nl_s15485863/restart.0 --steps 5000 --rounds 3 \\
        [--pause PATTERN] [--add]

CASE is a case of bench/paper.py (its model and variables are the deck's); the restart file's
run_info.json, beside it, gives the step. --pause stops the processes whose command line matches
PATTERN (a long run sharing the cores) during each round.
Writes bench/results/rank_scaling.csv (every resume), rank_scaling_ratios.csv (per round) and
rank_scaling.meta.json.
"""
import argparse
import os
import sys
import time

import pandas as pd

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "bench"))
import balance_cost  # noqa: E402
import benchmeta  # noqa: E402
import paper  # noqa: E402


def ratios(frame):
    """Per round: each case's speed-up 1 -> 2 ranks, and its cost per grain-step over dry's on the
    same number of ranks (when dry was run)."""
    rate = frame.pivot_table(index=["round", "case"], columns="nprocs", values="grain_steps_per_s")
    rows = []
    for (k, case), r in rate.iterrows():
        row = {"round": k, "case": case, "speed_up_1_to_2": r[2] / r[1]}
        for n in (1, 2):
            if (k, "dry") in rate.index:
                row["cost_over_dry_{}_rank".format(n)] = rate.loc[(k, "dry"), n] / r[n]
        rows.append(row)
    return pd.DataFrame(rows)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("restarts", nargs="+", metavar="CASE=RESTART")
    p.add_argument("--scene", default="paper")
    p.add_argument("--steps", type=int, default=5000)
    p.add_argument("--rounds", type=int, default=3)
    p.add_argument("--pause", help="pgrep -f pattern of processes to stop during each round")
    p.add_argument("--add", action="store_true", help="add the rounds to those of OUT/rank_scaling.csv")
    p.add_argument("--liggghts", default=os.path.join(ROOT, "build", "liggghts"))
    p.add_argument("--work", default=os.path.join(ROOT, "runs", "bench_rank_scaling"))
    p.add_argument("--out", default=os.path.join(ROOT, "bench", "results"))
    args = p.parse_args(argv)
    started = time.time()
    cases = []
    for item in args.restarts:
        name, _, restart = item.partition("=")
        if name not in paper.BY_NAME or not os.path.exists(restart):
            p.error("{}: CASE=RESTART with a case of bench/paper.py --list and an existing file".format(item))
        cases.append((paper.BY_NAME[name], os.path.abspath(restart)))
    csv = os.path.join(args.out, "rank_scaling.csv")
    rows = pd.read_csv(csv).to_dict("records") if args.add and os.path.exists(csv) else []
    first = max((r["round"] for r in rows), default=-1) + 1
    for k in range(first, first + args.rounds):
        ranks = (1, 2) if k % 2 == 0 else (2, 1)
        with benchmeta.paused(args.pause):
            for case, restart in (cases if k % 2 == 0 else cases[::-1]):
                for n in ranks:
                    row = balance_cost.resume(os.path.abspath(args.liggghts), restart, args.scene, args.steps, "yes",
                                              os.path.join(args.work, "{}_{}".format(case.name, n)), case.model,
                                              case.variables, n)
                    row.update(round=k, case=case.name, restart=restart)
                    rows.append(row)
                    print("round {} {} on {} rank(s): {:.1f} s for {} steps ({:.3g} grain-steps/s)".format(
                        k, case.name, n, row["seconds"], row["steps"], row["grain_steps_per_s"]), flush=True)
    frame = pd.DataFrame(rows)
    os.makedirs(args.out, exist_ok=True)
    frame.to_csv(csv, index=False, float_format="%.5g")
    table = ratios(frame)
    table.to_csv(os.path.join(args.out, "rank_scaling_ratios.csv"), index=False, float_format="%.4g")
    benchmeta.write_meta(args.out, "rank_scaling", started)
    print(frame.to_string(index=False))
    print(table.to_string(index=False))
    print(table.groupby("case").median(numeric_only=True).drop(columns="round").to_string())


if __name__ == "__main__":
    main()
