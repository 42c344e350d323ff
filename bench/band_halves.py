#!/usr/bin/env python3
"""Is a run's shear band steady over its averaging window? Coarse-grains each run over the two
halves of its window (python3 -m postproc --tmin/--tmax) and tabulates R_c(z) and W(z) of each
half beside the whole window's, with mu_m and c: what one run can say about its own scatter when
there is only one seed (the paper scene).

    /usr/bin/python3 bench/band_halves.py LABEL=RUN_DIR [LABEL=RUN_DIR ...] --work DIR --name NAME

A half already coarse-grained in DIR (its summary.json there) is not done again.
Writes bench/results/NAME.csv and NAME.meta.json.
"""
import argparse
import json
import os
import subprocess
import sys
import time

import pandas as pd

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "bench"))
import benchmeta  # noqa: E402


def halves(info):
    """(tmin, tmax) of the window's two halves, the snapshot at the middle in the second; bounds
    half an output interval off the snapshots, so none is counted twice."""
    start, end = info["window"]
    snapshots = round((end - start) / info["dt_out"]) + 1
    middle = start + (snapshots // 2) * info["dt_out"]
    half = info["dt_out"] / 2
    return [(round(start - half, 6), round(middle - half, 6)), (round(middle - half, 6), round(end + half, 6))]


def coarse_grain(run, tmin, tmax, out):
    """summary.json of `run` coarse-grained over [tmin, tmax] into `out` (kept if already there)."""
    summary = os.path.join(out, os.path.basename(os.path.normpath(run)), "summary.json")
    if not os.path.exists(summary):
        subprocess.run([sys.executable, "-m", "postproc", run, "--tmin", str(tmin), "--tmax", str(tmax), "--out", out],
                       cwd=ROOT, check=True, stdout=subprocess.DEVNULL)
    return json.load(open(summary))


def rows_of(label, part, summary):
    locus = summary["yield_locus"]
    return [{"run": label, "part": part, "z_mm": 1e3 * b["z"], "R_c_mm": 1e3 * b["R_c"], "W_mm": 1e3 * b["W"],
             "W_err_mm": 1e3 * b["W_err"], "mu_m": locus["mu_m"], "c_Pa": locus["c"]} for b in summary["shear_band"]]


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("runs", nargs="+", metavar="LABEL=RUN_DIR")
    p.add_argument("--work", required=True, help="where the halves' coarse-grained fields go")
    p.add_argument("--name", default="band_halves")
    p.add_argument("--out", default=os.path.join(ROOT, "bench", "results"))
    args = p.parse_args(argv)
    started = time.time()
    rows = []
    for item in args.runs:
        label, _, run = item.partition("=")
        info = json.load(open(os.path.join(run, "run_info.json")))
        for k, (tmin, tmax) in enumerate(halves(info)):
            where = "{}_{}".format(label.replace("/", ""), tmin)
            summary = coarse_grain(run, tmin, tmax, os.path.join(args.work, where))
            rows += rows_of(label, "{} ({:.2f}-{:.2f} s)".format("first half" if k == 0 else "second half",
                                                                 tmin, tmax), summary)
    table = pd.DataFrame(rows)
    os.makedirs(args.out, exist_ok=True)
    table.to_csv(os.path.join(args.out, args.name + ".csv"), index=False, float_format="%.4g")
    benchmeta.write_meta(args.out, args.name, started)
    wide = table.pivot_table(index="z_mm", columns=["run", "part"], values="W_mm")
    with pd.option_context("display.width", 200, "display.precision", 2):
        print("W(z) [mm]\n", wide)


if __name__ == "__main__":
    main()
