#!/usr/bin/env python3
"""Does a change of the deck keep the physics? Compares two series of bench/paper.py runs of the
same cases and seeds (a reference, e.g. the committed results/paper/demo, and a candidate made
after the change, from the same settled packings), observable by observable: R_c and W at H/4,
H/2, 3H/4, mu_m and c. For each, the mean paired difference (candidate - reference, seed by
seed) against the seed-to-seed scatter of the reference (standard deviation over its seeds), and
in units of its own standard error (z); chance alone puts about one observable in five outside
one sigma with 3 seeds. p_chance: how often chance alone gives that |z| or more, by Student's t,
as the sigma is itself estimated from a few seeds (yardstick_seeds); the last line says how often
the smallest p of all observables is that small by chance. Also the
shear stage's wall time, paired, for the speed-up. With one seed in both (the paper scene),
--scatter-from names a series of several seeds whose scatter judges the single difference; with
one seed in the reference and several in the candidate (and no --scatter-from), the candidate's
mean is set against the reference's value and judged by the candidate's own scatter. --rejudge
CSV --scatter-from DIR judges the one-seed differences recorded in an earlier result anew, by
DIR's scatter (when its runs are gone and a better yardstick has been measured).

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
from scipy import stats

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


def load_runs(series):
    """paper_report.load of one series directory, or of several comma-separated ones pooled into
    one yardstick (series of other seeds, e.g. seeds added later); a seed in two is refused."""
    runs = {}
    for directory in series.split(","):
        for case, found in paper_report.load(directory).items():
            runs.setdefault(case, []).extend(found)
    for case, found in runs.items():
        seeds = [summary["seed"] for summary, _, _ in found]
        if len(set(seeds)) != len(seeds):
            raise ValueError("{}: a seed in two of the series {} ({})".format(case, series, sorted(seeds)))
        found.sort(key=lambda run: run[0]["seed"])
    return runs


def yardstick(series, case):
    """({observable: standard deviation over the seeds}, number of seeds) of `case` in a series
    (or several pooled, load_runs); no deviations with fewer than 2 seeds."""
    runs = [observables(s) for s, _, _ in load_runs(series).get(case, [])]
    if len(runs) < 2:
        return {}, len(runs)
    return {key: float(np.std([r[key] for r in runs], ddof=1)) for key in runs[0]}, len(runs)


def chance(z, dof):
    """The chance of a |z| as large or larger from chance alone, two-sided, when the sigma that z
    is in units of was estimated from dof + 1 seeds: Student's t with dof degrees of freedom
    (with 3 seeds, |z| = 3 happens one time in ten, not one in 370 as for a known sigma)."""
    if not dof or dof < 1 or not z == z:
        return np.nan
    return float(2.0 * stats.t.sf(abs(z), dof))


def one_seed_verdict(difference, scatter, seeds=None):
    """One seed's difference against a seed-to-seed scatter (of `seeds` seeds, if known): the
    difference of two independent realizations has a standard deviation of sqrt(2) times that
    scatter."""
    z = difference / (np.sqrt(2) * scatter) if scatter > 0 else np.nan
    return dict(mean_difference=difference, seed_scatter=scatter,
                within_scatter=bool(abs(difference) <= scatter) if scatter == scatter else np.nan,
                z=z, yardstick_seeds=seeds if seeds else np.nan, p_chance=chance(z, seeds - 1 if seeds else None))


def compare_one_seed(case, seed, ref, cand, yardstick, yardstick_seeds=None):
    """One seed in both series: the difference is one realization of chance (or of the change);
    it is judged against the seed-to-seed scatter of another series (`yardstick`, e.g. the
    3-seed demo series of the same case, of `yardstick_seeds` seeds), by one_seed_verdict."""
    rows = []
    for key in ref:
        row = {"case": case, "observable": key, "seeds": 1, "reference_mean": ref[key], "candidate_mean": cand[key]}
        if key == "shear_loop_s":
            row["speed_up"] = ref[key] / cand[key]
        else:
            row.update(one_seed_verdict(cand[key] - ref[key], yardstick.get(key, np.nan), yardstick_seeds))
        rows.append(row)
    return rows


def compare_mean_to_one(case, ref, cands):
    """One seed in the reference, several in the candidate (e.g. the quarter's one paper-scale run
    against a cheaper scene's seeds): the candidate's mean against the reference's one value,
    judged by the candidate's own seed scatter sigma; if the two series share it, the difference
    of one realization and a mean of n has a standard deviation of sigma sqrt(1 + 1/n)."""
    rows = []
    for key in ref:
        values = np.array([c[key] for c in cands], dtype=float)
        row = {"case": case, "observable": key, "seeds": "1 vs {}".format(len(values)), "reference_mean": ref[key],
               "candidate_mean": values.mean()}
        if key == "shear_loop_s":
            row["speed_up"] = ref[key] / values.mean()
        else:
            scatter = values.std(ddof=1)
            difference = values.mean() - ref[key]
            z = difference / (scatter * np.sqrt(1 + 1 / len(values))) if scatter > 0 else np.nan
            row.update(mean_difference=difference, seed_scatter=scatter, within_scatter=bool(abs(difference) <= scatter),
                       z=z, yardstick_seeds=len(values), p_chance=chance(z, len(values) - 1))
        rows.append(row)
    return rows


def rejudge(recorded, scatter_from, cases):
    """Recorded one-seed differences (an earlier same_physics CSV, whose runs may be gone) judged
    anew by the seed-to-seed scatter of `scatter_from` (one_seed_verdict)."""
    rows = []
    earlier = pd.read_csv(recorded)
    for case in cases:
        scatter, seeds = yardstick(scatter_from, case)
        for _, old in earlier[(earlier["case"] == case) & (earlier["seeds"].astype(str) == "1")].iterrows():
            row = {"case": case, "observable": old["observable"], "seeds": 1,
                   "reference_mean": old["reference_mean"], "candidate_mean": old["candidate_mean"]}
            if old["observable"] == "shear_loop_s":
                row["speed_up"] = old["speed_up"]
            else:
                row.update(one_seed_verdict(old["mean_difference"], scatter.get(old["observable"], np.nan), seeds))
            rows.append(row)
    return pd.DataFrame(rows)


def compare_paired(case, ref, cand, seeds):
    """Several seeds in both series (seed -> observables each): the mean of the paired
    differences, judged by the reference's scatter (within_scatter) and by its own standard error
    (z), with Welch's degrees of freedom for p_chance."""
    rows = []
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
            z = difference / error if error > 0 else np.nan
            # (Welch's degrees of freedom for the two series' variances.)
            dof = (error ** 4 / ((a.var(ddof=1) ** 2 + b.var(ddof=1) ** 2) / (len(seeds) ** 2 * (len(seeds) - 1)))
                   if error > 0 else None)
            row.update(mean_difference=difference, seed_scatter=float(scatter),
                       within_scatter=bool(abs(difference) <= scatter),
                       z=z, yardstick_seeds=len(seeds), p_chance=chance(z, dof))
        rows.append(row)
    return rows


def compare(reference, candidate, cases, scatter_from=None):
    rows = []
    ref_runs, cand_runs = paper_report.load(reference), paper_report.load(candidate)
    for case in cases:
        ref = {s["seed"]: observables(s) for s, _, _ in ref_runs.get(case, [])}
        cand = {s["seed"]: observables(s) for s, _, _ in cand_runs.get(case, [])}
        seeds = sorted(set(ref) & set(cand))
        if len(ref) == 1 and len(cand) >= 2 and not scatter_from:
            rows += compare_mean_to_one(case, next(iter(ref.values())), list(cand.values()))
            continue
        if len(seeds) == 1 and scatter_from:
            scatter, count = yardstick(scatter_from, case)
            rows += compare_one_seed(case, seeds[0], ref[seeds[0]], cand[seeds[0]], scatter, count)
            continue
        if len(seeds) < 2:
            print("{}: fewer than 2 seeds in both series (and no --scatter-from), skipped".format(case))
            continue
        rows += compare_paired(case, ref, cand, seeds)
    return pd.DataFrame(rows)


def family_chance(physics):
    """A line on the smallest chance among the observables judged: with K of them, chance alone
    gives one at p or below in 1 - (1 - p)^K of changes (Sidak), e.g. 0.34 for p = 0.05 and K = 8.
    (As if the K were independent; mu_m and c come from one fit and R_c, W from one band, so the
    true chance is somewhat smaller.)"""
    p = physics["p_chance"].dropna() if "p_chance" in physics else pd.Series(dtype=float)
    if p.empty:
        return "no chance computed (the yardstick's number of seeds is not known)"
    smallest, k = float(p.min()), len(p)
    return ("smallest chance {:.3g} ({}); one of {} observables at that chance or below in {:.2f} of changes "
            "that keep the physics".format(smallest, physics.loc[p.idxmin(), "observable"], k,
                                           1.0 - (1.0 - smallest) ** k))


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--reference")
    p.add_argument("--candidate")
    p.add_argument("--rejudge", metavar="CSV", help="instead of --reference and --candidate: the one-seed "
                   "differences of an earlier same_physics CSV, judged anew by --scatter-from's scatter")
    p.add_argument("--cases", default="dry,willett_42nl")
    p.add_argument("--name", required=True)
    p.add_argument("--label", default="")
    p.add_argument("--scatter-from", help="with one seed in both series: the series (2 seeds or more) whose "
                   "seed-to-seed scatter judges the difference, e.g. results/paper/demo; several "
                   "comma-separated series of other seeds are pooled")
    p.add_argument("--out", default=os.path.join(ROOT, "bench", "results"))
    args = p.parse_args(argv)
    started = time.time()
    if args.rejudge and not args.scatter_from:
        p.error("--rejudge needs --scatter-from")
    if not args.rejudge and not (args.reference and args.candidate):
        p.error("give --reference and --candidate, or --rejudge and --scatter-from")
    try:
        if args.rejudge:
            table = rejudge(args.rejudge, args.scatter_from, args.cases.split(","))
        else:
            table = compare(args.reference, args.candidate, args.cases.split(","), args.scatter_from)
    except ValueError as error:  # (a seed in two pooled series)
        p.error(str(error))
    table.insert(0, "change", args.label or args.name)
    os.makedirs(args.out, exist_ok=True)
    path = os.path.join(args.out, "same_physics_{}.csv".format(args.name))
    table.to_csv(path, index=False, float_format="%.4g")
    with pd.option_context("display.width", 200):
        print(table.drop(columns=["change"]).to_string(index=False))
    physics = table.dropna(subset=["within_scatter"])
    print("{} of {} observables within the seed-to-seed scatter (one sigma of the reference); "
          "largest |z| {:.2f}".format(int(physics["within_scatter"].sum()), len(physics), physics["z"].abs().max()))
    print(family_chance(physics))
    benchmeta.write_meta(args.out, "same_physics_{}".format(args.name), started)
    print("wrote", path)


if __name__ == "__main__":
    main()
