#!/usr/bin/env python3
"""What a step of the shear stage is made of, per model: LIGGGHTS' own timing table of the timed
part of runs resumed from restart files (Pair, Neigh, Comm, Outpt, Other; LIGGGHTS 3.8 books the
fixes in Other: walls, moves, integration, fix neighlist/bonded), its neighbour list builds and
the ghosts per rank, over interleaved rounds; then per category the medians, Willett 42 nl over
dry, and each category's share of the difference between the two.

    /usr/bin/python3 bench/step_breakdown.py --liggghts build/liggghts \\
        --dry R/dry_s15485863/restart.1 --willett R/willett_42nl_s15485863/restart.1 \\
        --scene paper --steps 4000 --rounds 3 --work W --out bench/results --name step_breakdown_paper

Writes NAME_runs.csv (one row per run) and NAME.csv (one row per category). A timing, not a
test: the two models' restart files are each model's own trajectory at the same step.
"""
import argparse
import os
import re
import sys
import time

import pandas as pd

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "bench"))
import balance_cost  # noqa: E402
import benchmeta  # noqa: E402
import paper  # noqa: E402

CATEGORIES = ("Pair", "Neigh", "Comm", "Outpt", "Other")
NUMBER = r"([-\d.e+]+)"
TIMING = {name: re.compile(r"^{} +time \(%\) = {} ".format(name, NUMBER), re.M) for name in CATEGORIES}
PER_RANK = {"ghosts": re.compile(r"^Nghost: +{} ave".format(NUMBER), re.M),
            "listed_pairs": re.compile(r"^Neighs: +{} ave".format(NUMBER), re.M)}
BUILDS = re.compile(r"^Neighbor list builds = (\d+)", re.M)


def timing_table(log):
    """The timing table after the shear stage's first loop (the timed part of a resumed run)."""
    shearing = log.find("in.splitbottom: shearing")
    start = log.find("Loop time", shearing) if shearing >= 0 else -1
    if start < 0:
        sys.exit("no shear-stage loop in the log")
    end = log.find("Dangerous builds", start)
    block = log[start:end]
    row = {name.lower() + "_s": float(TIMING[name].search(block).group(1)) for name in CATEGORIES}
    row.update({key: float(pattern.search(block).group(1)) for key, pattern in PER_RANK.items()})
    row["builds"] = int(BUILDS.search(block).group(1))
    return row


def summary(runs):
    """Per category: the models' medians, Willett over dry, and the share of the difference."""
    medians = runs.groupby("model").median(numeric_only=True)
    dry, willett = medians.loc["dry"], medians.loc["willett"]
    difference = willett["seconds"] - dry["seconds"]
    rows = []
    for name in ("seconds",) + tuple(c.lower() + "_s" for c in CATEGORIES) + ("builds", "ghosts", "listed_pairs"):
        row = dict(quantity=name, dry=dry[name], willett=willett[name],
                   willett_over_dry=willett[name] / dry[name] if dry[name] else float("nan"))
        if name == "seconds" or name.endswith("_s"):
            row["share_of_difference"] = (willett[name] - dry[name]) / difference
        rows.append(row)
    return pd.DataFrame(rows)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    benchmeta.add_run_options(p, ROOT, "step_breakdown", "step_breakdown")
    p.add_argument("--dry", required=True, help="a restart file of the dry model's shear stage")
    p.add_argument("--willett", required=True, help="a restart file of Willett 42 nl's shear stage")
    p.add_argument("--scene", default="paper")
    p.add_argument("--steps", type=int, default=4000)
    p.add_argument("--rounds", type=int, default=3)
    p.add_argument("--nprocs", type=int, default=2)
    args = p.parse_args(argv)
    started = time.time()
    restarts = dict(dry=args.dry, willett=args.willett)
    rows = []
    for k in range(args.rounds):
        for model in ("dry", "willett") if k % 2 == 0 else ("willett", "dry"):
            work = os.path.join(args.work, model)
            model_vars = dict(paper.BY_NAME["willett_42nl"].variables) if model == "willett" else {}
            row = balance_cost.resume(os.path.abspath(args.liggghts), os.path.abspath(restarts[model]), args.scene,
                                      args.steps, "yes", work, model, model_vars, args.nprocs)
            row.update(timing_table(open(os.path.join(work, "log.liggghts"), errors="replace").read()), round=k)
            rows.append(row)
            print("round {} {}: {:.2f} s for {} steps, Pair {:.2f} s, Other {:.2f} s, {} builds".format(
                k, model, row["seconds"], row["steps"], row["pair_s"], row["other_s"], row["builds"]), flush=True)
    runs = pd.DataFrame(rows)
    table = summary(runs)
    os.makedirs(args.out, exist_ok=True)
    runs.to_csv(os.path.join(args.out, args.name + "_runs.csv"), index=False)
    table.to_csv(os.path.join(args.out, args.name + ".csv"), index=False)
    benchmeta.write_meta(args.out, args.name, started)
    print(table.to_string(index=False))


if __name__ == "__main__":
    main()
