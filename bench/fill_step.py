#!/usr/bin/env python3
"""The filling's time step: packings poured and settled at t_c/50 against t_c/25 (deck variable
fill_dt_frac), seed by seed, from two series of bench/paper.py (their packings_s<seed>/ and the
logs of the runs that made them): what the packings are (grains, glued grains, bed height, bulk
solid fraction, settling time) and what the filling cost (its loop time on the stated ranks).

    /usr/bin/python3 bench/fill_step.py --reference runs/paper_check/runs --candidate RUNS \
        [--scene demo] [--label "..."]

Writes bench/results/fill_step.csv and fill_step.meta.json; the observables after the shear are
compared by bench/same_physics.py (study 10's table format).
"""
import argparse
import glob
import os
import re
import sys
import time

import numpy as np
import pandas as pd

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "bench"))
import benchmeta  # noqa: E402
import splitbottom_runs  # noqa: E402

SETTLED = re.compile(r"^in\.splitbottom: settled at t = ([\d.e+-]+) s", re.M)


def packing_facts(grains, r_max, R_i, R_o):
    """Bed height (median height of the top 2% of grain tops) and the bulk solid fraction
    (grain volume with centres in the middle half of the bed, 3 r_max from the cylinders, over
    that region's volume; the sector angle from the grains' own spread)."""
    r = grains["diameter"] / 2
    top = np.sort(grains["z"] + r)
    height = float(np.median(top[int(0.98 * len(top)):]))
    radius = np.hypot(grains["x"], grains["y"])
    angle = np.arctan2(grains["y"], grains["x"])
    sector = float(np.round(np.degrees(angle.max() - angle.min()) / 15.0) * 15.0)
    r_lo, r_hi, z_lo, z_hi = R_i + 3 * r_max, R_o - 3 * r_max, 0.25 * height, 0.75 * height
    inside = (radius > r_lo) & (radius < r_hi) & (grains["z"] > z_lo) & (grains["z"] < z_hi)
    volume = np.radians(sector) / 2 * (r_hi ** 2 - r_lo ** 2) * (z_hi - z_lo)
    fraction = float((4.0 / 3.0 * np.pi * r[inside] ** 3).sum() / volume)
    return {"grains": len(grains), "glued": int((grains["type"] == 2).sum()), "bed_height_mm": 1e3 * height,
            "bulk_solid_fraction": fraction}


def fill_log(runs, scene, seed):
    """Settling time, fill step and fill loop seconds from the log of the run that made the packing."""
    for log in sorted(glob.glob(os.path.join(runs, scene, "*_s{}_work".format(seed), "log.*"))):
        text = open(log, errors="replace").read()
        settled = SETTLED.search(text)
        if not settled:
            continue
        fill = text[text.index("in.splitbottom: filling"):settled.start()]
        seconds = sum(t for t, _, _ in splitbottom_runs.loops(fill))
        steps = splitbottom_runs.TIMESTEP.findall(text[:settled.start()])
        return {"settled_at_s": float(settled.group(1)), "fill_dt_s": float(steps[-1]) if steps else np.nan,
                "fill_loop_s": seconds, "fill_steps": sum(n for _, n, _ in splitbottom_runs.loops(fill))}
    return {}


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--reference", required=True, help="runs directory of the reference series (bench/paper.py --runs)")
    p.add_argument("--candidate", required=True, help="runs directory of the candidate series")
    p.add_argument("--scene", default="demo")
    p.add_argument("--label", default="fill at t_c/25 against t_c/50")
    p.add_argument("--R-i", type=float, default=0.0147)
    p.add_argument("--R-o", type=float, default=0.050)
    p.add_argument("--r-max", type=float, default=1.467e-3)
    p.add_argument("--name", default="fill_step", help="results name: bench/results/NAME.csv")
    p.add_argument("--out", default=os.path.join(ROOT, "bench", "results"))
    args = p.parse_args(argv)
    started = time.time()
    rows = []
    for which, runs in (("reference", args.reference), ("candidate", args.candidate)):
        for directory in sorted(glob.glob(os.path.join(runs, args.scene, "packings_s*"))):
            seed = int(directory.rsplit("_s", 1)[1])
            data = glob.glob(os.path.join(directory, "*.data"))
            if not data:
                continue
            row = {"series": which, "seed": seed}
            row.update(packing_facts(splitbottom_runs.read_packing(data[0])[0], args.r_max, args.R_i, args.R_o))
            row.update(fill_log(runs, args.scene, seed))
            rows.append(row)
    frame = pd.DataFrame(rows)
    seeds = set(frame.loc[frame.series == "reference", "seed"]) & set(frame.loc[frame.series == "candidate", "seed"])
    frame = frame[frame.seed.isin(seeds)].sort_values(["series", "seed"])
    frame.insert(0, "change", args.label)
    os.makedirs(args.out, exist_ok=True)
    frame.to_csv(os.path.join(args.out, args.name + ".csv"), index=False)
    benchmeta.write_meta(args.out, args.name, started)
    print(frame.to_string(index=False))
    means = frame.groupby("series")[["bed_height_mm", "bulk_solid_fraction", "settled_at_s", "fill_loop_s"]].agg(
        ["mean", "std"])
    print(means.to_string())


if __name__ == "__main__":
    main()
