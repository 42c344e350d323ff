#!/usr/bin/env python3
"""The yardstick of bench/same_physics.py, shown: a series' seed-to-seed scatter, observable by
observable (R_c and W at H/4, H/2, 3H/4, mu_m, c), each seed's value, the standard deviation and
its 95% interval. A sigma from n seeds is itself uncertain: with 3 seeds the true sigma may be
0.52 to 6.3 times the one measured (chi-square, 2 degrees of freedom), so a yardstick is
widened with seeds, not trusted. --first K adds the sigma of the series' first K seeds (e.g.
the 3 of an earlier yardstick, now among more).

    /usr/bin/python3 bench/seed_scatter.py --series DIR/paper[,DIR2/paper] --cases willett_42nl \\
        --first 3 --name paper_willett_6seeds

Writes bench/results/seed_scatter_<name>.csv and .meta.json.
"""
import argparse
import os
import sys
import time

import numpy as np
import pandas as pd
from scipy import stats

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)
sys.path.insert(0, os.path.join(ROOT, "bench"))
import benchmeta  # noqa: E402
import same_physics  # noqa: E402


def sigma_interval(sigma, seeds, level=0.95):
    """The interval of the true standard deviation that a sample one of `seeds` values covers at
    `level` (chi-square with seeds - 1 degrees of freedom)."""
    dof = seeds - 1
    low = sigma * np.sqrt(dof / stats.chi2.ppf(0.5 + level / 2, dof))
    high = sigma * np.sqrt(dof / stats.chi2.ppf(0.5 - level / 2, dof))
    return float(low), float(high)


def scatter_table(runs, case, first=None):
    """One row per observable of `case`'s runs ([(seed, observables)], seeds in order): each
    seed's value, the mean, sigma and its 95% interval; sigma_first<K> over the first K seeds."""
    if len(runs) < 2:
        raise ValueError("{}: {} seed(s), a scatter needs 2 or more".format(case, len(runs)))
    rows = []
    for key in runs[0][1]:
        if key == "shear_loop_s":
            continue
        values = np.array([obs[key] for _, obs in runs], dtype=float)
        sigma = float(values.std(ddof=1))
        low, high = sigma_interval(sigma, len(values))
        row = {"case": case, "observable": key, "seeds": len(values), "mean": float(values.mean()), "sigma": sigma,
               "sigma_95_low": low, "sigma_95_high": high}
        if first and 2 <= first < len(values):
            row["sigma_first{}".format(first)] = float(values[:first].std(ddof=1))
        for seed, obs in runs:
            row["s{}".format(seed)] = obs[key]
        rows.append(row)
    return pd.DataFrame(rows)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--series", required=True, help="a bench/paper.py results directory of one scene "
                   "(RESULTS/<scene>), or several comma-separated ones of other seeds, pooled")
    p.add_argument("--cases", default="willett_42nl")
    p.add_argument("--first", type=int, help="also the sigma of the first K seeds")
    p.add_argument("--name", required=True)
    p.add_argument("--out", default=os.path.join(ROOT, "bench", "results"))
    args = p.parse_args(argv)
    started = time.time()
    try:
        loaded = same_physics.load_runs(args.series)
    except ValueError as error:
        p.error(str(error))
    tables = []
    for case in args.cases.split(","):
        runs = [(s["seed"], same_physics.observables(s)) for s, _, _ in loaded.get(case, [])]
        try:
            tables.append(scatter_table(runs, case, args.first))
        except ValueError as error:
            p.error(str(error))
    table = pd.concat(tables, ignore_index=True)
    path = os.path.join(args.out, "seed_scatter_{}.csv".format(args.name))
    table.to_csv(path, index=False, float_format="%.4g")
    with pd.option_context("display.width", 220):
        print(table.to_string(index=False))
    benchmeta.write_meta(args.out, "seed_scatter_{}".format(args.name), started)
    print("wrote", path)


if __name__ == "__main__":
    main()
