#!/usr/bin/env python3
"""Scene size against fidelity (issue 5, study 3): how the split-bottom observables move with the
time step, the rotation rate (at the same total rotation), the shear time and averaging window,
against the wall time each costs. All variants shear the same settled packing (one fill), so
only the varied parameter differs; the reference is the first configuration.

    /usr/bin/python3 bench/scene_fidelity.py [--scene demo] [--sector 90] [--nprocs 2]

Tolerance of a "faithful" variant (against the reference): R_c(z) within max(2 sigma, 1 mm) at
every height both fit below the free surface (the top row, where the erf fit is least
constrained, is left out), W(z) there within 30% on average, mu_m (through the origin) within
2 sigma; and the inertial number in the band stays below 1e-2 (quasi-static). Writes
bench/results/scene_fidelity.csv and .png; runs in runs/bench_fidelity.
"""
import argparse
import json
import os
import re
import sys
import time

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)
sys.path.insert(0, os.path.join(ROOT, "bench"))
import benchmeta  # noqa: E402
import splitbottom_runs  # noqa: E402
from postproc import cli  # noqa: E402

ROTATION = 0.06  # turns of the ring in the demo (f_rot 0.05 1/s x 1.2 s); kept when f_rot varies

# name, -var overrides (the reference first)
VARIANTS = [
    ("reference", {}),
    ("dt t_c/25", {"dt_frac": 25}),
    ("dt t_c/100", {"dt_frac": 100}),
    ("f_rot x2", {"f_rot": 0.10, "t_shear": ROTATION / 0.10, "t_avg": 0.5 * ROTATION / 0.10, "dt_out": 0.025}),
    ("f_rot x4", {"f_rot": 0.20, "t_shear": ROTATION / 0.20, "t_avg": 0.5 * ROTATION / 0.20, "dt_out": 0.0125}),
    ("shear 0.6 s, window 0.3 s", {"t_shear": 0.6, "t_avg": 0.3}),
    ("window 0.3 s", {"t_avg": 0.3}),
]


def run(liggghts, args, work, name, overrides, fill):
    out = os.path.join(work, re.sub(r"[^A-Za-z0-9]+", "_", name).strip("_"))
    variables = dict(scene=args.scene, sector=args.sector, out=out, packing_dir=os.path.join(work, "packings"),
                     fill=fill, **overrides)
    _, loops = splitbottom_runs.run(liggghts, work, variables, args.nprocs)
    shear = loops[-2:]
    post = os.path.join(work, "post")
    cli.main([out, "--out", post])
    summary = json.load(open(os.path.join(post, os.path.basename(out), "summary.json")))
    fields = pd.read_csv(os.path.join(post, os.path.basename(out), "fields.csv"))
    in_band = fields[(fields["strain_rate"] > 0.5 * fields["strain_rate"].max())]
    return {"name": name, "shear_s": sum(t for t, _, _ in shear),
            "steps": sum(s for _, s, _ in shear), "grains": shear[-1][2],
            "band": pd.DataFrame(summary["shear_band"]), "locus": summary["yield_locus"],
            "inertial_number_band": float(in_band["inertial_number"].median()) if len(in_band) else float("nan")}


def reload(work, name, csv):
    """A finished variant: its summary from runs/bench_fidelity/post, its cost from the CSV."""
    out = re.sub(r"[^A-Za-z0-9]+", "_", name).strip("_")
    summary = json.load(open(os.path.join(work, "post", out, "summary.json")))
    row = pd.read_csv(csv).set_index("variant").loc[name]
    return {"name": name, "shear_s": float(row["shear_s"]), "steps": int(row["steps"]), "grains": int(row["grains"]),
            "band": pd.DataFrame(summary["shear_band"]), "locus": summary["yield_locus"],
            "inertial_number_band": float(row["inertial_number_band"])}


def compare(ref, var):
    a, b = ref["band"].set_index("z"), var["band"].set_index("z")
    common = a.index.intersection(b.index)
    common = common[common < common.max()]  # below the free surface
    dr = (b.loc[common, "R_c"] - a.loc[common, "R_c"]).abs()
    sig = np.hypot(a.loc[common, "R_c_err"], b.loc[common, "R_c_err"])
    rc_ok = bool(len(common) >= 3 and (dr <= np.maximum(2 * sig, 1e-3)).all())
    w_dev = float(((b.loc[common, "W"] - a.loc[common, "W"]).abs() / a.loc[common, "W"]).mean()) if len(common) else np.nan
    mu_a, mu_b = ref["locus"].get("mu_m_origin"), var["locus"].get("mu_m_origin")
    sa, sb = ref["locus"].get("mu_m_origin_err") or 0, var["locus"].get("mu_m_origin_err") or 0
    mu_ok = mu_a is not None and mu_b is not None and abs(mu_b - mu_a) <= 2 * np.hypot(sa, sb)
    return {"heights_compared": len(common), "max_dR_c_mm": float(dr.max() * 1e3) if len(common) else np.nan,
            "R_c_ok": rc_ok, "mean_dW_rel": w_dev, "W_ok": bool(w_dev <= 0.3), "mu_m_origin": mu_b,
            "mu_m_origin_err": sb, "mu_ok": bool(mu_ok)}


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--liggghts", default=os.path.join(ROOT, "build", "liggghts"))
    p.add_argument("--scene", default="demo")
    p.add_argument("--sector", type=float, default=90)
    p.add_argument("--nprocs", type=int, default=2)
    p.add_argument("--out", default=os.path.join(ROOT, "bench", "results"))
    p.add_argument("--reanalyse", action="store_true", help="compare the runs already made again (no LIGGGHTS)")
    args = p.parse_args(argv)
    started = time.time()
    work = os.path.join(ROOT, "runs", "bench_fidelity")
    os.makedirs(work, exist_ok=True)
    os.makedirs(args.out, exist_ok=True)
    results = []
    for k, (name, overrides) in enumerate(VARIANTS):
        if args.reanalyse:
            results.append(reload(work, name, os.path.join(args.out, "scene_fidelity.csv")))
            continue
        results.append(run(args.liggghts, args, work, name, overrides, fill=1 if k == 0 else 0))
        print(name, "{:.1f} s".format(results[-1]["shear_s"]), flush=True)
    ref = results[0]
    rows = []
    for r in results:
        row = {"variant": r["name"], "shear_s": r["shear_s"], "cost_vs_reference": r["shear_s"] / ref["shear_s"],
               "steps": r["steps"], "grains": r["grains"], "inertial_number_band": r["inertial_number_band"]}
        row.update(compare(ref, r))
        row["faithful"] = bool(row["R_c_ok"] and row["W_ok"] and row["mu_ok"] and r["inertial_number_band"] < 1e-2)
        rows.append(row)
    table = pd.DataFrame(rows)
    table.to_csv(os.path.join(args.out, "scene_fidelity.csv"), index=False)
    plot(results, table, args, os.path.join(args.out, "scene_fidelity.png"))
    benchmeta.write_meta(args.out, "scene_fidelity", started)
    print(table.to_string(index=False))


def plot(results, table, args, path):
    fig, (a, b, c) = plt.subplots(1, 3, figsize=(16, 4.8))
    for r in results:
        band = r["band"]
        a.errorbar(band["z"] * 1e3, band["R_c"] * 1e3, yerr=band["R_c_err"] * 1e3, fmt="o-", ms=3, capsize=2, label=r["name"])
        b.plot(band["z"] * 1e3, band["W"] * 1e3, "o-", ms=3, label=r["name"])
    a.set_xlabel("z [mm]")
    a.set_ylabel("R_c [mm]")
    a.set_title("band centre")
    b.set_xlabel("z [mm]")
    b.set_ylabel("W [mm]")
    b.set_title("band width")
    a.legend(fontsize=7)
    colors = ["C2" if f else "C3" for f in table["faithful"]]
    c.scatter(table["shear_s"], table["max_dR_c_mm"], c=colors)
    for _, row in table.iterrows():
        c.annotate(row["variant"], (row["shear_s"], row["max_dR_c_mm"]), fontsize=7)
    c.set_xlabel("wall time of the shear stage [s] ({} ranks)".format(args.nprocs))
    c.set_ylabel("largest |R_c - R_c(reference)| [mm]")
    c.set_title("fidelity against cost (green: within tolerance)")
    fig.suptitle("{} scene, {:g} degree sector: observables against cost, {}".format(args.scene, args.sector, time.strftime("%Y-%m-%d")))
    fig.tight_layout()
    fig.savefig(path, dpi=110)


if __name__ == "__main__":
    main()
