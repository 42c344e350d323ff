"""python3 -m postproc RUN_DIR [RUN_DIR ...] --out DIR

Coarse-grains each run directory written by inputs/in.splitbottom (dumps + run_info.json) into
continuum fields on an r-z grid, fits the shear band (eq. 11) and the yield locus (eq. 12), and
writes per run DIR/<run>/fields.csv, summary.json and PNG figures, plus comparison figures of
all runs in DIR. Options override what run_info.json says.
"""
import argparse
import json
import os

import numpy as np

from . import fields as fields_mod
from . import fit, grid, plot, progress, read


def parse(argv=None):
    p = argparse.ArgumentParser(prog="python3 -m postproc", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("runs", nargs="+", metavar="RUN_DIR", help="output directories of in.splitbottom")
    p.add_argument("--out", required=True, help="output directory")
    p.add_argument("--frot", type=float, help="rotation frequency [1/s] (default: run_info.json)")
    p.add_argument("--tmin", type=float, help="window start [s] (default: run_info.json)")
    p.add_argument("--tmax", type=float, help="window end [s] (default: run_info.json)")
    p.add_argument("--dr", type=float, default=2.5e-3, help="radial cell size [m] (paper: 2.5e-3)")
    p.add_argument("--dz", type=float, default=2.5e-3, help="vertical cell size [m] (paper: 2.5e-3)")
    p.add_argument("--kernel", choices=["bins", "gauss"], default="bins",
                   help="bins (Heaviside) or a Gaussian of width --width with cutoff 3 width")
    p.add_argument("--width", type=float, help="Gaussian width [m] (default: min(dr, dz)/2)")
    p.add_argument("--sector", type=float, nargs=2, metavar=("START", "END"),
                   help="angular range [degrees] (default: run_info.json, else the full ring)")
    p.add_argument("--rate-threshold", type=float, default=0.08,
                   help="strain rate above which cells enter the yield locus [1/s] (paper: 0.08)")
    p.add_argument("--wall-margin", type=float,
                   help="cells closer than this to the bottom or a cylinder stay out of the yield "
                        "locus [m] (default: two mean diameters; the glued layers there carry no "
                        "wall contacts, so their stress is incomplete)")
    p.add_argument("--min-samples", type=int, default=3,
                   help="cells with fewer grain centres over the window are masked")
    return p.parse_args(argv)


def coarse_grain(run_dir, args):
    """Fields, shear band and yield locus of one run; returns (info, fields, band, locus, last contacts)."""
    info = read.run_info(run_dir)
    if args.frot is not None:
        info["f_rot"] = args.frot
    tmin = args.tmin if args.tmin is not None else info["window"][0]
    tmax = args.tmax if args.tmax is not None else info["window"][1]
    if tmax < tmin:
        raise SystemExit("{}: empty time window: tmin {} > tmax {}".format(run_dir, tmin, tmax))
    sector = args.sector or info.get("sector_deg")
    psi_range = None if sector is None or sector[1] - sector[0] >= 360 else np.radians(sector)
    sweep = 2 * np.pi if psi_range is None else psi_range[1] - psi_range[0]
    periodic = info.get("periodic_sector_deg", 0)
    if 0 < periodic < 360 and psi_range is None:
        # A periodic sector run: every grain is in the sector (to within half a skin between
        # re-neighbourings) and each seam contact is reported once, with its partner's image
        # beyond the face. Nothing is cut by angle: the fields are axisymmetric, an image has the
        # radius and height of the grain it stands for, and the volume is the sector's.
        sweep = np.radians(periodic)
    geometry = info["geometry"]
    g = grid.Grid(geometry["R_i"], geometry["R_o"], 1.5 * geometry["H"], args.dr, args.dz, sweep,
                  args.kernel, args.width)
    cg = fields_mod.CoarseGrainer(g, psi_range)
    last_contacts = None
    for t, parts in read.snapshots_in_window(run_dir, info, tmin, tmax, progress.bar("reading " + run_dir)):
        cg.add_particles(parts["particles"])
        if "pair" in parts:
            cg.add_pair_contacts(parts["pair"])
            last_contacts = parts["pair"]
        if "wall" in parts:
            cg.add_wall_contacts(parts["wall"])
    table = cg.fields(info["density"], 2 * info["mean_radius"], args.min_samples)
    band = fit.shear_band(table, geometry, info["f_rot"])
    margin = args.wall_margin if args.wall_margin is not None else 4 * info["mean_radius"]
    interior = ((table["z"] > margin) & (table["r"] > geometry["R_i"] + margin)
                & (table["r"] < geometry["R_o"] - margin))
    locus = fit.yield_locus(table[interior], args.rate_threshold)
    locus["wall_margin"] = margin
    info["_window_used"] = [tmin, tmax]
    # integral of the density over all cells (masked ones too) against the grains on the grid
    info["_mass_check"] = {"grains_on_grid": cg.mass_in_range / cg.n_snapshots,
                           "field_integral": float(cg.particle_sums[..., 0].sum() / cg.n_snapshots),
                           "in_masked_cells": float(np.nansum(np.where(table["density"].isna(), 1.0, 0.0)
                                                              * cg.particle_sums[..., 0].ravel()) / cg.n_snapshots)}
    return info, table, band, locus, last_contacts


def main(argv=None):
    args = parse(argv)
    os.makedirs(args.out, exist_ok=True)
    done = []
    for run_dir in args.runs:
        try:
            info, table, band, locus, contacts = coarse_grain(run_dir, args)
        except read.DumpError as e:
            raise SystemExit("postproc: {}".format(e))
        name = os.path.basename(os.path.normpath(run_dir))
        out = os.path.join(args.out, name)
        os.makedirs(out, exist_ok=True)
        table.drop(columns=["volume"]).to_csv(os.path.join(out, "fields.csv"), index=False)
        summary = {
            "geometry": {k: info["geometry"][k] for k in ("R_i", "R_s", "R_o", "H")},
            "f_rot": info["f_rot"],
            "shear_band": band.to_dict(orient="records"),
            "yield_locus": {k: locus.get(k) for k in ("mu_m", "mu_m_err", "c", "c_err", "n_cells",
                                                      "mu_m_ci", "c_ci", "mu_m_origin", "mu_m_origin_err",
                                                      "wall_margin")},
            "inputs": {"run_dir": os.path.abspath(run_dir), "scene": info["scene"], "model": info["model"],
                       "model_params": info.get("model_params"), "window": info["_window_used"],
                       "dr": args.dr, "dz": args.dz, "kernel": args.kernel, "width": args.width,
                       "rate_threshold": args.rate_threshold, "min_samples": args.min_samples,
                       "mass_check": info["_mass_check"]},
        }
        with open(os.path.join(out, "summary.json"), "w") as f:
            json.dump(summary, f, indent=2, default=float)
        plot.field_maps(table, band, info, os.path.join(out, "fields.png"))
        plot.shear_band_profiles(table, band, info, os.path.join(out, "shear_band.png"))
        plot.force_overlap(contacts, info, os.path.join(out, "force_overlap.png"))
        plot.yield_locus([(info, table, locus)], os.path.join(out, "yield_locus.png"), args.rate_threshold)
        done.append((info, table, band, locus))
        print("{}: {} heights fitted, mu_m = {}, c = {} Pa -> {}".format(
            name, len(band), locus.get("mu_m"), locus.get("c"), out))
    if len(done) > 1:
        plot.shear_bands([(i, b) for i, _, b, _ in done], os.path.join(args.out, "shear_bands.png"))
        plot.yield_locus([(i, t, l) for i, t, _, l in done], os.path.join(args.out, "yield_loci.png"),
                         args.rate_threshold)
        wet = [(i.get("model_params", {}).get("V_b", 0.0) if i["model"] == "willett" else 0.0, l)
               for i, _, _, l in done if i["model"] in ("willett", "dry") and l.get("c") is not None]
        if len({v for v, _ in wet}) > 1:
            plot.cohesion_against_volume(sorted((v, l["c"], l["c_err"]) for v, l in wet),
                                         os.path.join(args.out, "cohesion_vs_volume.png"))
    print("postproc: wrote {}".format(args.out))
