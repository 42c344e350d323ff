#!/usr/bin/env python3
"""The coarse-graining width study: fields and fitted R_c, W, mu_m against the kernel width w
on one run, for the Gaussian and Lucy's kernel (and bins of size w for reference), to find the
plateau where they do not depend on w (Weinhart et al., Granular Matter 14, 2012).

    /usr/bin/python3 bench/cg_width_study.py [RUN_DIR] [--out bench/results]

RUN_DIR defaults to runs/demo_dry (written by `bash scripts/main.sh`). Widths from d/4 to 3d
(d the mean diameter); the grid spacing is w/2 (at most 1.25 mm), so that each kernel is
resolved by its grid. R_c and W are read off the fitted profiles at fixed heights (a quarter,
half and three quarters of the filling height H, linear interpolation between cell rows).
Writes cg_width_study.csv and .png.
"""
import argparse
import os
import sys
import time

import numpy as np
import pandas as pd

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)
from postproc import cli, fit  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import benchmeta  # noqa: E402

WIDTHS_PER_DIAMETER = (0.25, 0.35, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0)
HEIGHTS_PER_H = (0.25, 0.5, 0.75)


def one(run_dir, kernel, width, diameter, geometry):
    spacing = min(0.5 * width, 1.25e-3) if kernel != "bins" else width
    argv = [run_dir, "--out", "unused", "--kernel", kernel, "--dr", str(spacing), "--dz", str(spacing)]
    if kernel != "bins":
        argv += ["--width", str(width)]
    args = cli.parse(argv)
    start = time.perf_counter()
    result = cli.coarse_grain(run_dir, args)
    band, locus, table = result["band"], result["locus"], result["fields"]
    row = {"kernel": kernel, "width_m": width, "width_per_d": width / diameter, "spacing_m": spacing,
           "seconds": time.perf_counter() - start}
    for f in HEIGHTS_PER_H:
        z = f * geometry["H"]
        row["R_c_{:.2f}H".format(f)] = fit.band_at_height(band, "R_c", z)
        row["W_{:.2f}H".format(f)] = fit.band_at_height(band, "W", z)
        row["W_err_{:.2f}H".format(f)] = fit.band_at_height(band, "W_err", z)
    for key in ("mu_m", "mu_m_err", "c", "c_err", "mu_m_origin", "mu_m_origin_err", "n_cells"):
        row[key] = locus.get(key)
    # a field in the bulk: mean solid fraction of the cells between a quarter and half of H
    bulk = table[(table["z"] > 0.25 * geometry["H"]) & (table["z"] < 0.5 * geometry["H"])]
    values = bulk["solid_fraction"].dropna()
    row["solid_fraction_bulk"] = float(values.mean()) if len(values) else np.nan
    return row


def plateau(table, rc_tol=1e-4, rel_tol=0.05):
    """The largest w/d up to which R_c(H/2) stays within rc_tol [m] and W(H/2) and mu_m within
    rel_tol of their values at the smallest width, for both smooth kernels."""
    limit = np.inf
    for kernel in ("gauss", "lucy"):
        part = table[table["kernel"] == kernel].sort_values("width_per_d")
        first = part.iloc[0]
        ok = ((part["R_c_0.50H"] - first["R_c_0.50H"]).abs() <= rc_tol) & \
             ((part["W_0.50H"] / first["W_0.50H"] - 1).abs() <= rel_tol) & \
             ((part["mu_m"] / first["mu_m"] - 1).abs() <= rel_tol)
        last_ok = part["width_per_d"][ok.cumprod().astype(bool).to_numpy()]
        limit = min(limit, last_ok.max() if len(last_ok) else part["width_per_d"].min())
    return float(table["width_per_d"].min()), float(limit)


def plot(table, diameter, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 4, figsize=(19, 4.4))
    style = {"gauss": ("tab:orange", "o-"), "lucy": ("tab:green", "s-"), "bins": ("tab:blue", "^--")}
    low, high = plateau(table)
    for kernel, part in table.groupby("kernel"):
        part = part[part["n_cells"] >= 10]  # a yield locus needs cells: bins of 3 d leave 4
        colour, marker = style[kernel]
        x = part["width_per_d"]
        axes[0].plot(x, part["R_c_0.50H"] * 1e3, marker, color=colour, label=kernel)
        axes[1].errorbar(x, part["W_0.50H"] * 1e3, yerr=part["W_err_0.50H"] * 1e3, fmt=marker, color=colour,
                         capsize=3, label=kernel)
        axes[2].errorbar(x, part["mu_m"], yerr=part["mu_m_err"], fmt=marker, color=colour, capsize=3, label=kernel)
        axes[3].plot(x, part["solid_fraction_bulk"], marker, color=colour, label=kernel)
    titles = ["R_c at z = H/2", "W at z = H/2 (fit errors)", "mu_m of the yield locus (fit errors)",
              "solid fraction, bulk (H/4 < z < H/2)"]
    ylabels = ["R_c [mm]", "W [mm]", "mu_m", "solid fraction"]
    for ax, title, ylabel in zip(axes, titles, ylabels):
        ax.set_xscale("log")
        ax.set_xlabel("coarse-graining width w / d  (bins: cell size / d)")
        ax.set_ylabel(ylabel)
        ax.set_title(title, fontsize=10)
        ax.axvspan(low, high, color="0.88", zorder=0)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle("width study on one run (d = {:.2f} mm); grey: the plateau, w <= {:.2g} d, where R_c(H/2) "
                 "stays within 0.1 mm and W(H/2), mu_m within 5% of the smallest width".format(diameter * 1e3, high),
                 fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("run", nargs="?", default=os.path.join(ROOT, "runs", "demo_dry"))
    parser.add_argument("--out", default=os.path.join(ROOT, "bench", "results"))
    args = parser.parse_args(argv)
    if not os.path.exists(os.path.join(args.run, "run_info.json")):
        raise SystemExit("{}: no run (bash scripts/main.sh writes runs/demo_dry)".format(args.run))
    started = time.time()
    info = cli.read.run_info(args.run)
    diameter = 2 * info["mean_radius"]
    rows = []
    cases = [(k, f) for k in ("gauss", "lucy", "bins") for f in WIDTHS_PER_DIAMETER if k != "bins" or f >= 0.5]
    for n, (kernel, f) in enumerate(cases):
        row = one(args.run, kernel, f * diameter, diameter, info["geometry"])
        rows.append(row)
        print("[{}/{}] {:5s} w = {:.2f} d: R_c(H/2) = {:.2f} mm, W(H/2) = {:.2f} mm, mu_m = {:.3f} +- {:.3f} "
              "({:.1f} s)".format(n + 1, len(cases), kernel, f, row["R_c_0.50H"] * 1e3, row["W_0.50H"] * 1e3,
                                  row["mu_m"] or np.nan, row["mu_m_err"] or np.nan, row["seconds"]), flush=True)
    table = pd.DataFrame(rows)
    os.makedirs(args.out, exist_ok=True)
    table.to_csv(os.path.join(args.out, "cg_width_study.csv"), index=False)
    plot(table, diameter, os.path.join(args.out, "cg_width_study.png"))
    low, high = plateau(table)
    print("plateau of the smooth kernels: w from {:.2g} d to {:.2g} d".format(low, high))
    benchmeta.write_meta(args.out, "cg_width_study", started)
    print("wrote", args.out)


if __name__ == "__main__":
    main()
