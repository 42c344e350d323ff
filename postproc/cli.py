"""python3 -m postproc RUN_DIR [RUN_DIR ...] --out DIR

Coarse-grains each run directory written by inputs/in.splitbottom (dumps + run_info.json) into
continuum fields on an r-z grid, fits the shear band (eq. 11) and the yield locus (eq. 12), and
writes per run DIR/<run>/fields.csv, fields.vtr (ParaView), summary.json, summary.md (the
fitted numbers with their errors) and PNG figures, plus comparison figures of all runs in DIR.
With --every N also one field set per N snapshots (DIR/<run>/time/) and the shear band's
evolution. Options override what run_info.json says.
"""
import argparse
import json
import os

import numpy as np
import pandas as pd

from . import fields as fields_mod
from . import fit, grid, liquid, plot, progress, read, report, vtk_out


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
    p.add_argument("--kernel", choices=list(grid.KERNELS), default="bins",
                   help="bins (Heaviside), a Gaussian (cutoff 3 width) or Lucy's polynomial (cutoff "
                        "3.35 width), both of standard deviation --width")
    p.add_argument("--width", type=float, help="kernel width (standard deviation) [m] (default: min(dr, dz)/2)")
    p.add_argument("--backend", choices=["auto", "compiled", "numpy"], default="auto",
                   help="deposition kernel: compiled (build/postproc, default when built) or numpy (the reference)")
    p.add_argument("--every", type=int, metavar="N",
                   help="also fields per window of N snapshots (DIR/<run>/time/), and the band's evolution")
    p.add_argument("--vtk-3d", action="store_true",
                   help="also fields_3d.vts: the r-z fields revolved over the angular range")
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


def _band_and_locus(table, info, args):
    geometry = info["geometry"]
    band = fit.shear_band(table, geometry, info["f_rot"])
    margin = args.wall_margin if args.wall_margin is not None else 4 * info["mean_radius"]
    locus = fit.yield_locus(fit.away_from_walls(table, geometry, margin), args.rate_threshold)
    locus["wall_margin"] = margin
    return band, locus


def coarse_grain(run_dir, args):
    """Fields, shear band and yield locus of one run, as a dict: info, grid, psi_range, fields,
    band, locus, contacts (the last pair contacts) and, with --every, windows: a list of
    (t_first, t_last, n_snapshots, fields, band)."""
    info = read.run_info(run_dir)
    if args.frot is not None:
        info["f_rot"] = args.frot
    tmin = args.tmin if args.tmin is not None else info["window"][0]
    tmax = args.tmax if args.tmax is not None else info["window"][1]
    if tmax < tmin:
        raise SystemExit("{}: empty time window: tmin {} > tmax {}".format(run_dir, tmin, tmax))
    if args.every is not None and args.every < 1:
        raise SystemExit("--every must be 1 or more snapshots (got {})".format(args.every))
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
    try:
        g = grid.Grid(geometry["R_i"], geometry["R_o"], 1.5 * geometry["H"], args.dr, args.dz, sweep,
                      args.kernel, args.width, args.backend)
    except (ValueError, RuntimeError) as e:
        raise SystemExit("postproc: {}".format(e))
    total = fields_mod.CoarseGrainer(g, psi_range)
    window, windows, t_first = fields_mod.CoarseGrainer(g, psi_range), [], None
    last_contacts = None
    diameter = 2 * info["mean_radius"]

    def close_window(t_last):
        table = window.fields(info["density"], diameter, args.min_samples)
        windows.append((t_first, t_last, window.n_snapshots, table,
                        fit.shear_band(table, geometry, info["f_rot"])))
        total.merge(window)

    t = None
    for t, parts in read.snapshots_in_window(run_dir, info, tmin, tmax, progress.bar("reading " + run_dir)):
        if t_first is None:
            t_first = t
        window.add_particles(parts["particles"])
        if "pair" in parts:
            window.add_pair_contacts(parts["pair"])
            last_contacts = parts["pair"]
        if "wall" in parts:
            window.add_wall_contacts(parts["wall"])
        if args.every is not None and window.n_snapshots == args.every:
            close_window(t)
            window, t_first = fields_mod.CoarseGrainer(g, psi_range), None
    if args.every is not None and window.n_snapshots:
        close_window(t)
    elif args.every is None:
        total.merge(window)
    table = total.fields(info["density"], diameter, args.min_samples)
    band, locus = _band_and_locus(table, info, args)
    info["_window_used"] = [tmin, tmax]
    # integral of the density over all cells (masked ones too) against the grains on the grid
    info["_mass_check"] = {"grains_on_grid": total.mass_in_range / total.n_snapshots,
                           "field_integral": float(total.particle_sums[..., 0].sum() / total.n_snapshots),
                           "in_masked_cells": float(np.nansum(np.where(table["density"].isna(), 1.0, 0.0)
                                                              * total.particle_sums[..., 0].ravel()) / total.n_snapshots)}
    return {"info": info, "grid": g, "psi_range": psi_range, "fields": table, "band": band, "locus": locus,
            "contacts": last_contacts, "windows": windows if args.every is not None else None,
            "run_dir": run_dir}


def write_windows(result, out):
    """--every: fields per window in out/time/, the band per window in band_evolution.csv and .png."""
    directory = os.path.join(out, "time")
    os.makedirs(directory, exist_ok=True)
    rows = []
    for k, (t_first, t_last, n, table, band) in enumerate(result["windows"]):
        table.drop(columns=["volume"]).to_csv(os.path.join(directory, "fields_{:03d}.csv".format(k)), index=False)
        for row in band.to_dict(orient="records"):
            rows.append(dict(window=k, t_first=t_first, t_last=t_last, n_snapshots=n, **row))
    evolution = pd.DataFrame(rows, columns=["window", "t_first", "t_last", "n_snapshots", "z", "R_c", "R_c_err",
                                            "W", "W_err"])
    evolution.to_csv(os.path.join(out, "band_evolution.csv"), index=False)
    plot.band_evolution(evolution, result["info"], os.path.join(out, "band_evolution.png"))
    if "liquid" in result["fields"].columns:
        windows = liquid.per_window(result["windows"])
        windows.to_csv(os.path.join(out, "liquid_evolution.csv"), index=False)
        plot.liquid_evolution(liquid.read_log(result["run_dir"]), windows, result["info"],
                              os.path.join(out, "liquid_evolution.png"))


def main(argv=None):
    args = parse(argv)
    os.makedirs(args.out, exist_ok=True)
    done = []
    for run_dir in args.runs:
        try:
            result = coarse_grain(run_dir, args)
        except read.DumpError as e:
            raise SystemExit("postproc: {}".format(e))
        info, table, band, locus = result["info"], result["fields"], result["band"], result["locus"]
        name = os.path.basename(os.path.normpath(run_dir))
        out = os.path.join(args.out, name)
        os.makedirs(out, exist_ok=True)
        table.drop(columns=["volume"]).to_csv(os.path.join(out, "fields.csv"), index=False)
        vtk_out.write_rz(table.drop(columns=["volume"]), result["grid"], os.path.join(out, "fields.vtr"))
        if args.vtk_3d:
            vtk_out.write_revolved(table.drop(columns=["volume"]), result["grid"], result["psi_range"]
                                   if result["psi_range"] is not None else _periodic_range(info),
                                   os.path.join(out, "fields_3d.vts"))
        summary = {
            "geometry": {k: info["geometry"][k] for k in ("R_i", "R_s", "R_o", "H")},
            "f_rot": info["f_rot"],
            "shear_band": band.to_dict(orient="records"),
            "yield_locus": {k: locus.get(k) for k in ("mu_m", "mu_m_err", "c", "c_err", "n_cells",
                                                      "mu_m_ci", "c_ci", "mu_m_origin", "mu_m_origin_err",
                                                      "wall_margin")},
            "inputs": {"run_dir": os.path.abspath(run_dir), "scene": info["scene"], "model": info["model"],
                       "model_params": info.get("model_params"), "window": info["_window_used"],
                       "dr": args.dr, "dz": args.dz, "kernel": args.kernel, "width": result["grid"].width,
                       "backend": result["grid"].backend,
                       "rate_threshold": args.rate_threshold, "min_samples": args.min_samples,
                       "mass_check": info["_mass_check"]},
        }
        split = liquid.band_and_outside(table, band)
        if split is not None:
            summary["liquid"] = split
            plot.liquid_maps(table, band, info, os.path.join(out, "liquid.png"), split)
            if result["windows"] is None:
                plot.liquid_evolution(liquid.read_log(run_dir), None, info, os.path.join(out, "liquid_evolution.png"))
        with open(os.path.join(out, "summary.json"), "w") as f:
            json.dump(summary, f, indent=2, default=float)
        with open(os.path.join(out, "summary.md"), "w") as f:
            f.write("# {}: {} scene, model {}, t in [{:g}, {:g}] s, {} kernel\n\n".format(
                name, info["scene"], info["model"], *info["_window_used"], args.kernel))
            f.write("\n".join(report.headline(summary)) + "\n")
        plot.field_maps(table, band, info, os.path.join(out, "fields.png"))
        plot.shear_band_profiles(table, band, info, os.path.join(out, "shear_band.png"))
        plot.force_overlap(result["contacts"], info, os.path.join(out, "force_overlap.png"))
        plot.yield_locus([(info, table, locus)], os.path.join(out, "yield_locus.png"), args.rate_threshold)
        if result["windows"] is not None:
            write_windows(result, out)
        done.append((info, table, band, locus))
        print("{}: {} heights fitted, mu_m = {}, c = {} -> {}".format(
            name, len(band), report.with_error(locus.get("mu_m"), locus.get("mu_m_err")),
            report.with_error(locus.get("c"), locus.get("c_err"), "Pa"), out))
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


def _periodic_range(info):
    """The angular range of a periodic sector run (radians), None for the full ring."""
    periodic = info.get("periodic_sector_deg", 0)
    return (0.0, np.radians(periodic)) if 0 < periodic < 360 else None
