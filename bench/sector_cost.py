#!/usr/bin/env python3
"""Cost and fidelity of periodic sectors of the split-bottom cell against the full ring, in one
run: the same scene (filled and sheared) as the full ring and as sectors of decreasing angle,
each on the same number of ranks; the shear stage's wall time per simulated second, its ratio
to the full ring (ideal: angle / 360), the time per grain-step (the seam's overhead), and the
observables of each (R_c(z), W(z) of the shear band, mu_m of the yield locus through the origin)
with their fit errors.

    /usr/bin/python3 bench/sector_cost.py [--scene demo] [--sectors 360 90 45 30] [--nprocs 2]

Writes bench/results/sector_cost.csv, sector_band.csv and sector_cost.png; runs in runs/bench_sector.
Each sector is filled anew (its own random packing), so the observables differ by their
statistics, which is what the comparison is about.
"""
import argparse
import json
import os
import sys
import time

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "bench"))
import benchmeta  # noqa: E402
sys.path.insert(0, ROOT)
import splitbottom_runs  # noqa: E402
from postproc import cli  # noqa: E402


def run_scene(liggghts, scene, sector, nprocs, work, extra, seed):
    out = os.path.join(work, "{}_sector{:g}_seed{}".format(scene, sector, seed))
    variables = dict(scene=scene, sector=sector, out=out, packing_dir=os.path.join(work, "packings_seed{}".format(seed)),
                     seed=seed, **extra)
    start = time.time()
    text, loops = splitbottom_runs.run(liggghts, work, variables, nprocs)
    wall = time.time() - start
    shear = loops[-2:]  # the shear stage: before the window, and the window
    info = json.load(open(os.path.join(out, "run_info.json")))
    return out, {
        "sector_deg": sector, "seed": seed, "nprocs": nprocs, "grains": shear[-1][2],
        "shear_steps": sum(s for _, s, _ in shear), "shear_s": sum(t for t, _, _ in shear),
        "fill_s": sum(t for t, _, _ in loops[:-2]), "wall_s": wall, "t_shear": info["t_shear"]}


def short_cost(liggghts, scene, sectors, packing_dir, work, t_shear, rounds):
    """Shear-only cost on the packings of the main runs, on 1 and 2 ranks, interleaved, best of
    `rounds`: separates the seam's own overhead (1 rank) from that of decomposing along z."""
    rows = []
    for k in range(rounds):
        for nprocs in (1, 2):
            for sector in sectors:
                packing = os.path.join(packing_dir, "{}_sector{}.data".format(scene, sector))
                out = os.path.join(work, "short_{:g}_np{}".format(sector, nprocs))
                variables = dict(scene=scene, sector=sector, fill=0, packing=packing, out=out, t_shear=t_shear,
                                 t_avg=t_shear / 2, dt_out=t_shear / 2)
                _, loops = splitbottom_runs.run(liggghts, work, variables, nprocs)
                seconds, steps, grains = loops[0]
                rows.append({"sector_deg": sector, "nprocs": nprocs, "round": k, "seconds": seconds, "steps": steps,
                             "grains": grains, "us_per_grain_step": 1e6 * seconds * nprocs / (steps * grains)})
                print(json.dumps(rows[-1]), flush=True)
    table = pd.DataFrame(rows).groupby(["sector_deg", "nprocs"]).agg(
        seconds=("seconds", "min"), spread=("seconds", lambda x: x.max() / x.min() - 1.0), steps=("steps", "first"),
        grains=("grains", "first"), us_per_grain_step=("us_per_grain_step", "min")).reset_index()
    for nprocs in (1, 2):
        mine = table["nprocs"] == nprocs
        full = table[mine & (table["sector_deg"] >= 360)]["seconds"].iloc[0]
        full_gs = table[mine & (table["sector_deg"] >= 360)]["us_per_grain_step"].iloc[0]
        table.loc[mine, "cost_vs_full"] = table.loc[mine, "seconds"] / full
        table.loc[mine, "grain_step_cost_vs_full"] = table.loc[mine, "us_per_grain_step"] / full_gs
    return table


def observables(out, post):
    cli.main([out, "--out", post])
    name = os.path.basename(out)
    summary = json.load(open(os.path.join(post, name, "summary.json")))
    band = pd.DataFrame(summary["shear_band"])
    locus = summary["yield_locus"]
    return band, locus


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--liggghts", default=os.path.join(ROOT, "build", "liggghts"))
    p.add_argument("--scene", default="demo")
    p.add_argument("--sectors", type=float, nargs="+", default=[360, 90, 45, 30])
    p.add_argument("--nprocs", type=int, default=2)
    p.add_argument("--seeds", type=int, nargs="+", default=[15485863],
                   help="filling seeds (primes > 10000); the first for every sector, the others for --repeat")
    p.add_argument("--repeat", type=float, nargs="*", default=[90],
                   help="sectors also run with the other seeds: their spread is the run-to-run scatter")
    p.add_argument("--var", nargs=2, action="append", default=[], metavar=("NAME", "VALUE"),
                   help="extra -var for in.splitbottom (e.g. t_shear 0.6)")
    p.add_argument("--short-cost", type=float, metavar="T_SHEAR",
                   help="only time T_SHEAR s of shear on the main runs' packings, 1 and 2 ranks (sector_cost_short.csv)")
    p.add_argument("--rounds", type=int, default=2)
    p.add_argument("--packing-dir", help="packings for --short-cost (default: those of the main runs' first seed)")
    p.add_argument("--out", default=os.path.join(ROOT, "bench", "results"))
    args = p.parse_args(argv)
    started = time.time()
    os.makedirs(args.out, exist_ok=True)
    work = os.path.join(ROOT, "runs", "bench_sector")
    os.makedirs(work, exist_ok=True)
    if args.short_cost:
        packing_dir = os.path.abspath(args.packing_dir or os.path.join(work, "packings_seed{}".format(args.seeds[0])))
        table = short_cost(args.liggghts, args.scene, args.sectors, packing_dir, work, args.short_cost, args.rounds)
        table.to_csv(os.path.join(args.out, "sector_cost_short.csv"), index=False)
        benchmeta.write_meta(args.out, "sector_cost_short", started)
        print(table.to_string(index=False))
        return
    rows, bands = [], []
    runs = [(sector, args.seeds[0]) for sector in args.sectors]
    runs += [(sector, seed) for sector in args.repeat for seed in args.seeds[1:]]
    for sector, seed in runs:
        # Finished runs are kept (runs/bench_sector/*.row.json): a longer list only adds runs.
        cache = os.path.join(work, "{}_sector{:g}_seed{}.row.json".format(args.scene, sector, seed))
        if os.path.exists(cache):
            row = json.load(open(cache))
            band = pd.read_json(json.dumps(row.pop("band")))
        else:
            out, row = run_scene(args.liggghts, args.scene, sector, args.nprocs, work, dict(args.var), seed)
            band, locus = observables(out, os.path.join(work, "post"))
            row["us_per_grain_step"] = 1e6 * row["shear_s"] * args.nprocs / (row["shear_steps"] * row["grains"])
            row["s_per_simulated_s"] = row["shear_s"] / row["t_shear"]
            row["mu_m_origin"], row["mu_m_origin_err"] = locus.get("mu_m_origin"), locus.get("mu_m_origin_err")
            row["mu_m"], row["mu_m_err"] = locus.get("mu_m"), locus.get("mu_m_err")
            json.dump(dict(row, band=band.to_dict(orient="records")), open(cache, "w"))
        rows.append(row)
        band["sector_deg"] = sector
        band["seed"] = seed
        bands.append(band)
        print(json.dumps(row), flush=True)
    table = pd.DataFrame(rows)
    full = table[(table["sector_deg"] >= 360) & (table["seed"] == args.seeds[0])]
    if len(full):
        table["cost_vs_full"] = table["shear_s"] / float(full["shear_s"].iloc[0])
        table["grain_step_cost_vs_full"] = table["us_per_grain_step"] / float(full["us_per_grain_step"].iloc[0])
    table.to_csv(os.path.join(args.out, "sector_cost.csv"), index=False)
    bands = pd.concat(bands)
    bands.to_csv(os.path.join(args.out, "sector_band.csv"), index=False)
    plot(table, bands, args, os.path.join(args.out, "sector_cost.png"))
    benchmeta.write_meta(args.out, "sector_cost", started)
    print(table.to_string(index=False))


def plot(table, bands, args, path):
    fig, (a, b, c) = plt.subplots(1, 3, figsize=(15, 4.6))
    main_runs = table[table["seed"] == table["seed"].iloc[0]]
    frac = np.where(main_runs["sector_deg"] >= 360, 1.0, main_runs["sector_deg"] / 360.0)
    if "cost_vs_full" in main_runs:
        a.plot(frac, main_runs["cost_vs_full"], "o-", label="measured (shear stage)")
        a.plot([0, 1], [0, 1], "k--", lw=0.8, label="ideal: angle / 360")
        a.plot(frac, main_runs["grain_step_cost_vs_full"], "s:", label="per grain-step")
    a.set_xlabel("simulated fraction of the ring")
    a.set_ylabel("wall time / full ring")
    a.set_title("cost ({} ranks)".format(args.nprocs))
    a.legend()
    first_seed = bands["seed"].iloc[0]
    for (sector, seed), band in bands.groupby(["sector_deg", "seed"]):
        label = "full ring" if sector >= 360 else "{:g} deg".format(sector)
        if seed != first_seed:
            label += ", seed {}".format(seed)
        b.errorbar(band["z"] * 1e3, band["R_c"] * 1e3, yerr=band["R_c_err"] * 1e3, fmt="o-", ms=3, capsize=2, label=label)
        c.errorbar(band["z"] * 1e3, band["W"] * 1e3, yerr=band["W_err"] * 1e3, fmt="o-", ms=3, capsize=2, label=label)
    b.set_xlabel("z [mm]")
    b.set_ylabel("band centre R_c [mm]")
    c.set_xlabel("z [mm]")
    c.set_ylabel("band width W [mm]")
    b.legend()
    b.set_title("shear band centre (eq. 11 fit, +- fit error)")
    c.set_title("shear band width")
    fig.suptitle("{} scene: periodic sectors against the full ring, {}".format(args.scene, time.strftime("%Y-%m-%d")))
    fig.tight_layout()
    fig.savefig(path, dpi=110)


if __name__ == "__main__":
    main()
