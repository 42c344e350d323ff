#!/usr/bin/env python3
"""Liquid migration against fixed bridge volumes on one scene: the paper series' runs of
`migration_42nl` (cohesion willett/migration: films of saturation 0.034, bridges up to 42 nl)
and `willett_42nl` (every bridge 42 nl, liquid created at contact and destroyed at rupture),
same packings and seeds (bench/paper.py runs them).

    /usr/bin/python3 bench/paper.py --scene demo --cases willett_42nl,migration_42nl --seeds 3
    /usr/bin/python3 bench/migration_study.py --scene demo

From the runs' dumps (RUNS) and the series' results (RESULTS/<scene>/runs/): how the liquid
moves under shear (the whole cell's liquid in films and bridges over the run, from each run's
liquid.txt; the liquid inside the shear band against outside it in windows of --every
snapshots), and how R_c, W, mu_m and c change against the fixed volume, with the seed-to-seed
error. Writes RESULTS/<scene>/migration/: migration.json, migration.csv, liquid_evolution.png,
liquid_maps.png and README.md (the numbers in words; regenerated, do not edit).
"""
import argparse
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)
sys.path.insert(0, os.path.join(ROOT, "bench"))
from postproc import cli, fit, liquid, plot, report  # noqa: E402
import paper_report  # noqa: E402

CASES = ("willett_42nl", "migration_42nl")
PHI_PACK = 0.6  # models/willett_migration.in: the packing fraction of the saturation


def seeds_done(results, case):
    """{seed: summary} of the series' finished runs of a case."""
    directory = os.path.join(results, "runs")
    done = {}
    for name in sorted(os.listdir(directory)) if os.path.isdir(directory) else []:
        path = os.path.join(directory, name, "summary.json")
        if name.startswith(case + "_s") and os.path.exists(path):
            summary = json.load(open(path))
            done[summary["seed"]] = summary
    return done


def liquid_in_windows(run_dir, every):
    """Per window of `every` snapshots: the saturation and content inside and outside the band."""
    args = cli.parse([run_dir, "--out", os.path.join(run_dir, "post_migration"), "--every", str(every)])
    result = cli.coarse_grain(run_dir, args)
    frame = liquid.per_window(result["windows"], min_snapshots=every)  # not the window's remainder
    whole = liquid.band_and_outside(result["fields"], result["band"])
    return frame, whole, result


def observables(summaries):
    """mu_m, c, R_c and W at H/2 over the seeds: (mean, error) each."""
    out = {}
    H = next(iter(summaries.values()))["geometry"]["H"]
    for key in ("mu_m", "c"):
        out[key] = paper_report.mean_error([s["yield_locus"][key] for s in summaries.values()],
                                           [s["yield_locus"].get(key + "_err") for s in summaries.values()])[:2]
    for column in ("R_c", "W"):
        out[column] = paper_report.mean_error(
            [fit.band_at_height(s["shear_band"], column, 0.5 * H) for s in summaries.values()],
            [fit.band_at_height(s["shear_band"], column + "_err", 0.5 * H) for s in summaries.values()])[:2]
    return out


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--scene", default="demo")
    p.add_argument("--runs", default=os.path.join(ROOT, "runs", "paper"))
    p.add_argument("--results", default=os.path.join(ROOT, "results", "paper"))
    p.add_argument("--every", type=int, default=4, help="snapshots per window of the band-against-outside split")
    args = p.parse_args(argv)
    results = os.path.join(args.results, args.scene)
    out = os.path.join(results, "migration")
    os.makedirs(out, exist_ok=True)
    done = {case: seeds_done(results, case) for case in CASES}
    seeds = sorted(set(done["migration_42nl"]) & set(done["willett_42nl"]))
    if not seeds:
        raise SystemExit("migration_study: no seed has both {} done in {}".format(" and ".join(CASES), results))

    logs, windows, wholes, maps = {}, [], [], None
    for seed in seeds:
        run_dir = os.path.join(args.runs, args.scene, "migration_42nl_s{}".format(seed))
        logs[seed] = liquid.read_log(run_dir)
        frame, whole, result = liquid_in_windows(run_dir, args.every)
        frame["seed"] = seed
        windows.append(frame)
        wholes.append(whole)
        if maps is None:
            maps = (result["fields"], result["band"], result["info"], seed)
    windows = pd.concat(windows, ignore_index=True)

    # the whole cell: liquid in bridges, bridges and ruptures over time; conservation
    rows = []
    for seed, log in logs.items():
        dt = done["migration_42nl"][seed]["dt"]
        total0 = log["total"].iloc[0]
        rows.append({"seed": seed, "total_m3": total0,
                     "max_relative_drift": float((log["total"] / total0 - 1).abs().max()),
                     "dropped_m3": float(log["dropped"].abs().max()),
                     "bridged_fraction_start": float(log["in_bridges"].iloc[0] / total0),
                     "bridged_fraction_end": float(log["in_bridges"].iloc[-1] / total0),
                     "bridges_start": int(log["bridges"].iloc[0]), "bridges_end": int(log["bridges"].iloc[-1]),
                     "ruptures": int(log["ruptures"].iloc[-1]),
                     "t_end": float(log["step"].iloc[-1] * dt)})
    cell = pd.DataFrame(rows)
    def mean(values):  # (mean, standard error over the seeds)
        return list(paper_report.mean_error(values)[:2])
    split = {where: {q: mean([w[where][q] for w in wholes]) for q in ("saturation", "content")}
             for where in ("band", "outside")}
    split["content_ratio"] = mean([w["content_ratio"] for w in wholes])
    split["saturation_ratio"] = mean([w["saturation_ratio"] for w in wholes])

    obs = {case: observables({s: done[case][s] for s in seeds}) for case in CASES}
    table = pd.DataFrame([{"case": case, **{"{}{}".format(k, suffix): v[i] for k, v in obs[case].items()
                                             for i, suffix in ((0, ""), (1, "_err"))}} for case in CASES])
    table.to_csv(os.path.join(out, "migration.csv"), index=False)
    windows.to_csv(os.path.join(out, "liquid_windows.csv"), index=False)
    cell.to_csv(os.path.join(out, "liquid_cell.csv"), index=False)
    summary = {"scene": args.scene, "seeds": seeds, "cell": rows, "band_split": split,
               "observables": obs, "every": args.every}
    json.dump(summary, open(os.path.join(out, "migration.json"), "w"), indent=1, default=float)

    figure_evolution(logs, done, windows, os.path.join(out, "liquid_evolution.png"), args.scene)
    fields, band, info, seed = maps
    plot.liquid_maps(fields, band, info, os.path.join(out, "liquid_maps.png"), liquid.band_and_outside(fields, band))
    write_readme(out, summary, table, cell)
    print("migration_study: wrote", out)


def figure_evolution(logs, done, windows, path, scene):
    fig, (ax_l, ax_r) = plt.subplots(1, 2, figsize=(12, 4.4))
    for k, (seed, log) in enumerate(logs.items()):
        t = log["step"] * done["migration_42nl"][seed]["dt"]
        total = log["total"].iloc[0]
        ax_l.plot(t, log["in_bridges"] / total, color="C0", alpha=0.8, label="in bridges" if k == 0 else None)
        ax_l.plot(t, log["films"] / total, color="C1", alpha=0.8, label="in films" if k == 0 else None)
    ax_l.set_xlabel("t [s] from the start of the shear")
    ax_l.set_ylabel("fraction of the cell's liquid")
    ax_l.set_title("where the liquid is (one line per seed)", fontsize=10)
    ax_l.legend(fontsize=8)
    ax_l.set_ylim(0, 1)
    mid = 0.5 * (windows["t_first"] + windows["t_last"])
    params = next(iter(done["migration_42nl"].values()))["variables"]
    initial = params["saturation"] * (1 - PHI_PACK) / PHI_PACK  # every grain's film at t = 0
    for column, label, colour in (("content_band", "in the band", "C3"), ("content_outside", "outside", "C2")):
        mean = windows.assign(t=mid).groupby("window").agg(t=("t", "mean"), v=(column, "mean"), e=(column, "sem"))
        ax_r.errorbar(mean["t"], mean["v"] / initial, yerr=mean["e"].fillna(0.0) / initial, marker="o", capsize=3,
                      color=colour, label=label)
    ax_r.axhline(1.0, color="0.5", lw=0.8)
    ax_r.set_ylim(0.9, 1.1)
    ax_r.set_xlabel("t [s] (windows of the averaging interval)")
    ax_r.set_ylabel("liquid per grain volume / its value at t = 0")
    ax_r.set_title("liquid carried by the grains inside and outside the band (mean of the seeds)", fontsize=10)
    ax_r.legend(fontsize=8)
    fig.suptitle("{} scene, liquid migration (saturation 0.034, V_max 42 nl)".format(scene), fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def write_readme(out, summary, table, cell):
    s = summary
    def v(pair, unit="", scale=1.0):
        return report.with_error(pair[0], pair[1], unit, scale) if pair[0] is not None else "n/a"
    lines = ["# Liquid migration against fixed bridge volumes, scene `{}`".format(s["scene"]), "",
             "Generated by `bench/migration_study.py --scene {}` from the series' runs (seeds {}); do not".format(
                 s["scene"], ", ".join(str(x) for x in s["seeds"])),
             "edit. Errors: standard error of the mean over the seeds.", "",
             "| case | mu_m | c | R_c(H/2) [mm] | W(H/2) [mm] |", "|---|---|---|---|---|"]
    for case in CASES:
        o = s["observables"][case]
        lines.append("| {} | {} | {} | {} | {} |".format(case, v(o["mu_m"]), v(o["c"], "Pa"),
                                                        v(o["R_c"], "", 1e-3), v(o["W"], "", 1e-3)))
    lines += ["", "The whole cell (liquid.txt of each run):", "",
              "| seed | liquid [mm^3] | max drift of the total | in bridges at start / end | bridges start / end | ruptures |",
              "|---|---|---|---|---|---|"]
    for _, r in cell.iterrows():
        lines.append("| {} | {:.2f} | {:.1e} | {:.3f} / {:.3f} | {} / {} | {} |".format(
            int(r["seed"]), r["total_m3"] * 1e9, r["max_relative_drift"], r["bridged_fraction_start"],
            r["bridged_fraction_end"], int(r["bridges_start"]), int(r["bridges_end"]), int(r["ruptures"])))
    b = s["band_split"]
    lines += ["", "Inside the shear band (|r - R_c(z)| <= W(z)) against outside it, over the averaging window:",
              "liquid per grain volume {} against {} (ratio {}); saturation {} against {} (ratio {}).".format(
                  v(b["band"]["content"]), v(b["outside"]["content"]), v(b["content_ratio"]),
                  v(b["band"]["saturation"]), v(b["outside"]["saturation"]), v(b["saturation_ratio"])),
              "", "Figures: liquid_evolution.png, liquid_maps.png (seed {}).".format(s["seeds"][0])]
    with open(os.path.join(out, "README.md"), "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
