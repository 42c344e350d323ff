#!/usr/bin/env python3
"""What a run's shear stage costs per interacting pair, and one model over another by it: for
each part of the stage (a `run ... upto` between two restart files) that holds contact dumps,
LIGGGHTS' loop and Pair seconds, the touching pairs and the pairs on the gap of those dumps
(compute pair/gran/local: delta > 0 and delta <= 0, the bridges that still pull), and the
nanoseconds per interacting pair and step. Then, part by part (the same steps in both runs),
B over A: per grain-step, in interacting pairs, and per interacting pair.

Why: Willett's cost over dry's per grain-step mixes the loop's overhead with the work that its
physics adds (its bridges on the gap are pairs that dry does not have, and cohesion packs a
few more contacts). Per interacting pair, the overhead alone is left.

    /usr/bin/python3 bench/pair_work.py --a RUNS/paper/dry_s15485863 \\
        --b RUNS/paper/willett_42nl_s15485863 --name NAME

A and B are run directories of bench/paper.py (dumps and run_info.json; the log of each attempt
in <run>_work). Writes bench/results/pair_work_<name>.csv (each part of each run),
pair_work_<name>_ratios.csv (B over A, part by part, and the medians) and .meta.json.
"""
import argparse
import os
import re
import sys
import time

import numpy as np
import pandas as pd

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)
sys.path.insert(0, os.path.join(ROOT, "bench"))
import benchmeta  # noqa: E402
import paper_cost  # noqa: E402
import splitbottom_runs  # noqa: E402
from postproc import read  # noqa: E402

PAIR_TIME = re.compile(r"^Pair\s+time \(%\) = ([\d.e+-]+)", re.M)
# The columns of a pair contact dump of `compute pair/gran/local id pos force contactPoint delta`
# (shear.in's contact_columns in run_info.json; bench/decks/in.stock_loop writes the same).
PAIR_COLUMNS = ["x1", "y1", "z1", "x2", "y2", "z2", "id1", "id2", "periodic", "fx", "fy", "fz", "delta", "cx", "cy",
                "cz"]


def shear_parts(logs):
    """[(first step, last step, loop s, pair s, grains)] of the shear stage's parts over a run's
    attempts (splitbottom_runs.shear_loop_matches), the steps counted from the stage's start."""
    parts, step = [], 0
    for log in logs:
        text = open(log, errors="replace").read()
        for match in splitbottom_runs.shear_loop_matches(text):
            seconds, steps, grains = float(match.group(1)), int(match.group(3)), int(match.group(4))
            pair = PAIR_TIME.search(text, match.end())
            parts.append((step, step + steps, seconds, float(pair.group(1)) if pair else np.nan, grains))
            step += steps
    return parts


def counts_of(path, info):
    """{step: (touching pairs, pairs on the gap)} of one pair contact dump (info: its run's
    run_info.json, which names the columns)."""
    counts = {}
    for _, step, frame in read.iter_snapshots(path):
        kind, named = read.name_contact_columns(frame, info)
        if kind == "pair":
            touching = int((named["delta"] > 0).sum())
            counts[step] = (touching, len(named) - touching)
    return counts


def pair_counts(run_dir):
    """{step: (touching pairs, pairs on the gap)} of a run's pair contact dumps."""
    info = read.run_info(run_dir)
    counts = {}
    for path in read.snapshot_files(run_dir, "contacts.*.dump"):
        counts.update(counts_of(path, info))
    return counts


def last_counts(out_dir):
    """(touching pairs, pairs on the gap) of the last pair contact dump in a run's output
    directory, or (nan, nan) without one."""
    paths = read.snapshot_files(out_dir, "contacts.*.dump")
    if not paths:
        return np.nan, np.nan
    counts = counts_of(paths[-1], read.run_info(out_dir))
    return counts[max(counts)]


def part_table(run_dir, label):
    """One row per shear part of the run with at least one contact dump inside it."""
    parts = shear_parts(paper_cost.run_logs(run_dir + "_work"))
    if not parts:
        raise ValueError("{}: no shear part in the logs of {}_work".format(run_dir, run_dir))
    counts = pair_counts(run_dir)  # (the deck counts the steps from the stage's start)
    rows = []
    for k, (first, last, loop_s, pair_s, grains) in enumerate(parts):
        inside = [c for step, c in counts.items() if first < step <= last]
        if not inside:
            continue
        touching = float(np.mean([t for t, _ in inside]))
        gap = float(np.mean([g for _, g in inside]))
        steps = last - first
        rows.append({"run": label, "part": k, "first_step": first, "last_step": last, "dumps": len(inside),
                     "grains": grains, "loop_s": loop_s, "pair_s": pair_s, "touching": touching,
                     "gap": gap, "interacting": touching + gap,
                     "loop_ns_per_grain_step": 1e9 * loop_s / (steps * grains),
                     "loop_ns_per_pair_step": 1e9 * loop_s / (steps * (touching + gap)),
                     "pair_ns_per_pair_step": 1e9 * pair_s / (steps * (touching + gap))})
    return pd.DataFrame(rows)


def ratios(a, b):
    """B over A for the parts both runs have (the same steps): loop per grain-step, interacting
    pairs, loop and Pair per interacting pair."""
    both = a.merge(b, on=["part", "first_step", "last_step"], suffixes=("_a", "_b"))
    out = both[["part", "first_step", "last_step"]].copy()
    out["loop_b_over_a"] = both["loop_ns_per_grain_step_b"] / both["loop_ns_per_grain_step_a"]
    out["interacting_b_over_a"] = both["interacting_b"] / both["interacting_a"]
    out["touching_b_over_a"] = both["touching_b"] / both["touching_a"]
    out["loop_per_pair_b_over_a"] = both["loop_ns_per_pair_step_b"] / both["loop_ns_per_pair_step_a"]
    out["pair_per_pair_b_over_a"] = both["pair_ns_per_pair_step_b"] / both["pair_ns_per_pair_step_a"]
    return out


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--a", required=True, help="run directory of the reference (e.g. dry)")
    p.add_argument("--b", required=True, help="run directory of the model compared (e.g. Willett 42 nl)")
    p.add_argument("--name", required=True)
    p.add_argument("--out", default=os.path.join(ROOT, "bench", "results"))
    args = p.parse_args(argv)
    started = time.time()
    try:
        tables = [part_table(os.path.abspath(d), label) for d, label in ((args.a, "a"), (args.b, "b"))]
    except (ValueError, read.DumpError) as error:
        p.error(str(error))
    per_part = ratios(*tables)
    if per_part.empty:
        p.error("the two runs have no part with contact dumps in common")
    median = per_part.median(numeric_only=True).to_frame().T.assign(part="median")
    table = pd.concat([per_part, median], ignore_index=True)
    os.makedirs(args.out, exist_ok=True)
    base = os.path.join(args.out, "pair_work_{}".format(args.name))
    parts = pd.concat(tables, ignore_index=True)
    parts.to_csv(base + ".csv", index=False, float_format="%.5g")
    table.to_csv(base + "_ratios.csv", index=False, float_format="%.4g")
    with pd.option_context("display.width", 220):
        print(parts.to_string(index=False, float_format="%.4g"))
        print(table.to_string(index=False, float_format="%.4g"))
    benchmeta.write_meta(args.out, "pair_work_{}".format(args.name), started)
    print("wrote", base + ".csv", "and", base + "_ratios.csv")


if __name__ == "__main__":
    main()
