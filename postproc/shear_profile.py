"""Angular velocity of a split-bottom run, averaged over the angle and the output window on an
r-z grid, and the shear band of eq. 11 (WCPT7 2014): at each height
omega(r) / (2 pi f_rot) = (1 + erf((r - R_c) / W)) / 2, fitted with scipy.

    python3 -m postproc.shear_profile runs/demo_dry --out runs/demo_dry/analysis

This is the angular-velocity part of the coarse-graining only (bins, free grains, number
average); stress, pressure and the yield locus are not computed here.
"""
import argparse
import json
import os

import numpy as np
import pandas as pd
from scipy.optimize import curve_fit
from scipy.special import erf

from . import dumps


def omega_field(run_dir, dr=2.5e-3, dz=2.5e-3):
    """Mean omega/(2 pi f_rot) of the free grains per (r, z) bin over all snapshots of the run.
    Returns a DataFrame with r, z (bin centres), omega_ratio, n_samples."""
    info = dumps.run_info(run_dir)
    files = dumps.snapshot_files(run_dir, "particles.*.dump")
    if not files:
        raise ValueError("{}: no particles.*.dump".format(run_dir))
    g = info["geometry"]
    r_edges = np.arange(g["R_i"], g["R_o"] + dr, dr)
    z_edges = np.arange(0.0, g["H"] * 1.25 + dz, dz)
    total = np.zeros((len(r_edges) - 1, len(z_edges) - 1))
    count = np.zeros_like(total)
    omega_wall = 2.0 * np.pi * info["f_rot"]
    for path in files:
        p = dumps.read_dump(path)
        p = p[p["type"] == info["types"]["free"]]
        r = np.hypot(p["x"], p["y"]).to_numpy()
        omega = (p["x"] * p["vy"] - p["y"] * p["vx"]).to_numpy() / (r * r)
        s, _, _ = np.histogram2d(r, p["z"].to_numpy(), bins=(r_edges, z_edges), weights=omega / omega_wall)
        n, _, _ = np.histogram2d(r, p["z"].to_numpy(), bins=(r_edges, z_edges))
        total += s
        count += n
    rc, zc = 0.5 * (r_edges[1:] + r_edges[:-1]), 0.5 * (z_edges[1:] + z_edges[:-1])
    R, Z = np.meshgrid(rc, zc, indexing="ij")
    with np.errstate(invalid="ignore"):
        mean = np.where(count > 0, total / np.maximum(count, 1), np.nan)
    return pd.DataFrame({"r": R.ravel(), "z": Z.ravel(), "omega_ratio": mean.ravel(),
                         "n_samples": count.ravel().astype(int)})


def erf_profile(r, r_c, w):
    return 0.5 * (1.0 + erf((r - r_c) / w))


def fit_shear_band(field, geometry, min_samples=5):
    """R_c(z), W(z) with standard errors from the fit of eq. 11 in each layer with data."""
    rows = []
    for z, layer in field.groupby("z"):
        layer = layer[(layer["n_samples"] >= min_samples) & layer["omega_ratio"].notna()]
        if len(layer) < 4:
            continue
        try:
            p, cov = curve_fit(erf_profile, layer["r"], layer["omega_ratio"],
                               p0=(geometry["R_s"], 0.1 * (geometry["R_o"] - geometry["R_i"])),
                               bounds=([geometry["R_i"], 1e-4], [geometry["R_o"], geometry["R_o"]]))
        except RuntimeError:
            continue
        err = np.sqrt(np.diag(cov))
        rows.append({"z": z, "R_c": p[0], "R_c_err": err[0], "W": p[1], "W_err": err[1]})
    return pd.DataFrame(rows)


def plot(field, band, info, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    g = info["geometry"]
    fig, (ax0, ax1) = plt.subplots(1, 2, figsize=(13, 4.8))
    grid = field.pivot(index="z", columns="r", values="omega_ratio")
    mesh = ax0.pcolormesh(grid.columns * 1e3, grid.index * 1e3, grid.to_numpy(), cmap="viridis",
                          vmin=0, vmax=1, shading="nearest")
    fig.colorbar(mesh, ax=ax0, label="omega / (2 pi f_rot)")
    if len(band):
        ax0.plot(band["R_c"] * 1e3, band["z"] * 1e3, "w-", lw=2, label="R_c")
        ax0.plot((band["R_c"] - band["W"]) * 1e3, band["z"] * 1e3, "w--", lw=1, label="R_c -/+ W")
        ax0.plot((band["R_c"] + band["W"]) * 1e3, band["z"] * 1e3, "w--", lw=1)
        ax0.legend(loc="upper left", fontsize=8, facecolor="0.3", labelcolor="w")
    ax0.axvline(g["R_s"] * 1e3, color="r", lw=1, ls=":")
    ax0.set_xlabel("r [mm]")
    ax0.set_ylabel("z [mm]")
    ax0.set_title("{} / {}: angular velocity (free grains, window average)".format(info["scene"], info["model"]), fontsize=9)

    for z, layer in list(field.groupby("z"))[::2][:6]:
        layer = layer[layer["omega_ratio"].notna()]
        line, = ax1.plot(layer["r"] * 1e3, layer["omega_ratio"], "o", ms=3, label="z = {:.1f} mm".format(z * 1e3))
        fit = band[np.isclose(band["z"], z)]
        if len(fit):
            r = np.linspace(g["R_i"], g["R_o"], 200)
            ax1.plot(r * 1e3, erf_profile(r, fit["R_c"].iloc[0], fit["W"].iloc[0]), "-", color=line.get_color(), lw=1)
    ax1.axvline(g["R_s"] * 1e3, color="r", lw=1, ls=":")
    ax1.set_xlabel("r [mm]")
    ax1.set_ylabel("omega / (2 pi f_rot)")
    ax1.set_title("profiles and erf fits (eq. 11)", fontsize=9)
    ax1.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("run_dir", help="output directory of in.splitbottom (dumps + run_info.json)")
    parser.add_argument("--out", help="where to write (default RUN_DIR/analysis)")
    parser.add_argument("--dr", type=float, default=2.5e-3, help="radial bin size [m] (paper: 2.5e-3)")
    parser.add_argument("--dz", type=float, default=2.5e-3, help="vertical bin size [m] (paper: 2.5e-3)")
    args = parser.parse_args(argv)
    out = args.out or os.path.join(args.run_dir, "analysis")
    os.makedirs(out, exist_ok=True)
    info = dumps.run_info(args.run_dir)
    field = omega_field(args.run_dir, args.dr, args.dz)
    band = fit_shear_band(field, info["geometry"])
    field.to_csv(os.path.join(out, "omega_field.csv"), index=False)
    plot(field, band, info, os.path.join(out, "shear_band.png"))
    summary = {"geometry": info["geometry"], "f_rot": info["f_rot"], "scene": info["scene"],
               "model": info["model"], "shear_band": band.to_dict(orient="records"),
               "inputs": {"dr": args.dr, "dz": args.dz, "window": info["window"]}}
    with open(os.path.join(out, "summary.json"), "w") as f:
        json.dump(summary, f, indent=2)
    print("shear band of {}: {}".format(args.run_dir, ", ".join(
        "z={:.1f} mm R_c={:.1f}+-{:.1f} mm W={:.1f} mm".format(r["z"] * 1e3, r["R_c"] * 1e3, r["R_c_err"] * 1e3, r["W"] * 1e3)
        for r in summary["shear_band"])))
    print("wrote {}".format(out))


if __name__ == "__main__":
    main()
