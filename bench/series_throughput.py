#!/usr/bin/env python3
"""Study 18: how a series of runs is best spread over the machine's two cores: one run on 2 ranks,
or two runs at once on 1 rank each (bench/paper.py --np 1 --parallel 2). From a restart file of
a run in steady shear (the shear stage resumed for --steps steps, as study 15), in interleaved
rounds (the order alternates from round to round), each round: one run on 2 ranks, two runs on
1 rank started together, and one run on 1 rank alone (what sharing the machine costs each).

Per round: the throughput of each layout (grain-steps per second of the machine: the sum over
the runs going at once), the two 1-rank runs' throughput over the 2-rank run's (above 1: a
series is quicker with --parallel 2), the 2-rank run's speed-up over one rank alone, and how
much each of two runs at once keeps of the lone run's speed.

    /usr/bin/python3 bench/series_throughput.py --restart R --var sector 45 --steps 3000 --rounds 3

Writes bench/results/NAME.csv (every run; NAME default series_throughput), NAME_ratios.csv (per
round) and NAME.meta.json.
"""
import argparse
import concurrent.futures
import os
import sys
import time

import pandas as pd

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "bench"))
import balance_cost  # noqa: E402
import benchmeta  # noqa: E402
import paper  # noqa: E402

# layout -> (runs at once, ranks each)
LAYOUTS = {"one_run_2_ranks": (1, 2), "two_runs_1_rank": (2, 1), "one_run_1_rank": (1, 1)}


def layout_runs(args, layout, work):
    """The runs of one layout, those of two_runs_1_rank started together; a row each."""
    count, nprocs = LAYOUTS[layout]
    model_vars = dict(paper.BY_NAME[args.case].variables, **args.deck_vars)
    model = paper.BY_NAME[args.case].model
    with concurrent.futures.ThreadPoolExecutor(count) as pool:
        started = [pool.submit(balance_cost.resume, os.path.abspath(args.liggghts), os.path.abspath(args.restart),
                               args.scene, args.steps, "yes", os.path.join(work, "{}_{}".format(layout, k)), model,
                               model_vars, nprocs) for k in range(count)]
        rows = [s.result() for s in started]
    for k, row in enumerate(rows):
        row.update(layout=layout, run=k)
    return rows


def ratios(frame):
    rows = []
    for k, r in frame.groupby("round"):
        machine = r.groupby("layout")["grain_steps_per_s"].sum()
        alone = machine["one_run_1_rank"]
        rows.append({"round": k,
                     "two_runs_1_rank_over_one_run_2_ranks": machine["two_runs_1_rank"] / machine["one_run_2_ranks"],
                     "speed_up_1_to_2_ranks": machine["one_run_2_ranks"] / alone,
                     "each_of_two_runs_over_alone": machine["two_runs_1_rank"] / 2 / alone,
                     "one_run_2_ranks_gsps": machine["one_run_2_ranks"],
                     "two_runs_1_rank_gsps": machine["two_runs_1_rank"], "one_run_1_rank_gsps": alone})
    return pd.DataFrame(rows)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--restart", required=True, help="restart file of a run in steady shear (run_info.json beside it)")
    p.add_argument("--case", default="dry", help="the bench/paper.py case of the run that wrote it")
    p.add_argument("--scene", default="paper")
    p.add_argument("--var", nargs=2, action="append", default=[], metavar=("NAME", "VALUE"),
                   help="a deck variable of every run (e.g. sector 45 for a run of that sector)")
    p.add_argument("--steps", type=int, default=3000)
    p.add_argument("--rounds", type=int, default=3)
    p.add_argument("--pause", help="pgrep -f pattern of processes to stop during each round")
    benchmeta.add_run_options(p, ROOT, "bench_series_throughput", "series_throughput")
    args = p.parse_args(argv)
    args.deck_vars = dict(args.var)
    if args.case not in paper.BY_NAME:
        p.error("unknown case {}; cases: {}".format(args.case, ", ".join(paper.BY_NAME)))
    if not os.path.exists(args.restart):
        p.error("no such file {}".format(args.restart))
    started = time.time()
    rows = []
    for k in range(args.rounds):
        with benchmeta.paused(args.pause):
            for layout in (list(LAYOUTS) if k % 2 == 0 else list(LAYOUTS)[::-1]):
                for row in layout_runs(args, layout, args.work):
                    row["round"] = k
                    rows.append(row)
                    print("round {} {} (run {}): {:.1f} s for {} steps ({:.3g} grain-steps/s)".format(
                        k, layout, row["run"], row["seconds"], row["steps"], row["grain_steps_per_s"]), flush=True)
    frame = pd.DataFrame(rows)
    frame.to_csv(os.path.join(args.out, args.name + ".csv"), index=False)
    per_round = ratios(frame)
    per_round.to_csv(os.path.join(args.out, args.name + "_ratios.csv"), index=False, float_format="%.4g")
    benchmeta.write_meta(args.out, args.name, started)
    print(per_round.to_string(index=False))
    print(per_round.median(numeric_only=True).to_string())


if __name__ == "__main__":
    main()
