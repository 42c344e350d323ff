#!/usr/bin/env python3
"""Does a change of the deck keep the physics? Compares two series of bench/paper.py runs of the
same cases and seeds (a reference, e.g. the committed results/paper/demo, and a candidate made
after the change, from the same settled packings), observable by observable: R_c and W at H/4,
H/2, 3H/4, mu_m and c. For each, the mean paired difference (candidate - reference, seed by
seed) against the seed-to-seed scatter of the reference (standard deviation over its seeds), and
in units of its own standard error (z); chance alone puts about one observable in five outside
one sigma with 3 seeds, and |z| > 2 in one in twenty. Also the
shear stage's wall time, paired, for the speed-up.

    /usr/bin/python3 bench/same_physics.py --reference results/paper/demo --candidate DIR \\
        --cases dry,willett_42nl --name deck_speed [--label "what changed"]

Writes bench/results/same_physics_<name>.csv and .meta.json.
"""
import argparse
import os
import sys
import time

import numpy as np
import pandas as pd

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)
sys.path.insert(0, os.path.join(ROOT, "bench"))
import benchmeta  # noqa: E402
import paper_report  # noqa: E402
from postproc import fit  # noqa: E402


def observables(summary):
    H = summary["geometry"]["H"]
    values = {"mu_m": summary["yield_locus"]["mu_m"], "c_Pa": summary["yield_locus"]["c"]}
    for f in paper_report.HEIGHTS:
        for column in ("R_c", "W"):
            values["{}_{:.2f}H_mm".format(column, f)] = 1e3 * fit.band_at_height(summary["shear_band"], column, f * H)
    values["shear_loop_s"] = summary["shear_loop_s"]
    return values


def compare(reference, candidate, cases):
    rows = []
    ref_runs, cand_runs = paper_report.load(reference), paper_report.load(candidate)
    for case in cases:
        ref = {s["seed"]: observables(s) for s, _, _ in ref_runs.get(case, [])}
        cand = {s["seed"]: observables(s) for s, _, _ in cand_runs.get(case, [])}
        seeds = sorted(set(ref) & set(cand))
        if len(seeds) < 2:
            print("{}: fewer than 2 seeds in both series, skipped".format(case))
            continue
        for key in ref[seeds[0]]:
            a = np.array([ref[s][key] for s in seeds], dtype=float)
            b = np.array([cand[s][key] for s in seeds], dtype=float)
            row = {"case": case, "observable": key, "seeds": len(seeds), "reference_mean": a.mean(),
                   "candidate_mean": b.mean()}
            if key == "shear_loop_s":
                row["speed_up"] = float(np.mean(a / b))
            else:
                scatter = a.std(ddof=1)
                difference = float((b - a).mean())
                # Two series of n seeds that differ by chance only (chaos makes every change of
                # the trajectory a new realization) differ in their means by sqrt(2/n) sigma,
                # i.e. 0.8 sigma for 3 seeds: about one observable in five falls outside one
                # sigma by chance. z: the difference in units of its own standard error.
                error = np.sqrt((a.var(ddof=1) + b.var(ddof=1)) / len(seeds))
                row.update(mean_difference=difference, seed_scatter=float(scatter),
                           within_scatter=bool(abs(difference) <= scatter),
                           z=difference / error if error > 0 else np.nan)
            rows.append(row)
    return pd.DataFrame(rows)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--reference", required=True)
    p.add_argument("--candidate", required=True)
    p.add_argument("--cases", default="dry,willett_42nl")
    p.add_argument("--name", required=True)
    p.add_argument("--label", default="")
    p.add_argument("--out", default=os.path.join(ROOT, "bench", "results"))
    args = p.parse_args(argv)
    started = time.time()
    table = compare(args.reference, args.candidate, args.cases.split(","))
    table.insert(0, "change", args.label or args.name)
    path = os.path.join(args.out, "same_physics_{}.csv".format(args.name))
    table.to_csv(path, index=False, float_format="%.4g")
    with pd.option_context("display.width", 200):
        print(table.drop(columns=["change"]).to_string(index=False))
    physics = table.dropna(subset=["within_scatter"])
    print("{} of {} observables within the seed-to-seed scatter (one sigma of the reference); "
          "largest |z| {:.2f}".format(int(physics["within_scatter"].sum()), len(physics), physics["z"].abs().max()))
    benchmeta.write_meta(args.out, "same_physics_{}".format(args.name), started)
    print("wrote", path)


if __name__ == "__main__":
    main()
