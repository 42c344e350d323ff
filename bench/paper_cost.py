#!/usr/bin/env python3
"""Study 14: what the paper scene costs end to end on this machine, from its runs' own logs, and
the floor that LIGGGHTS' pair loop puts under it.

For every run of `bench/paper.py --scene paper` in the given run directories: the filling (when
that run made the packing), and each part of the shear stage between two restart files (100,000
steps), with its rate in grain-steps per second. A long run shares the machine with builds,
tests and benchmarks (and is stopped while some of them measure), so its parts' rates scatter;
the shear stage's cost is given at the median part's rate and at the fastest part's (the
nearest to an undisturbed run: the machine can slow a part down, hardly speed it up). A run that
reused a packing made at another step is given the filling of a log made apart (--fill-log); one
that reused its seed's packing made by another run of the same directory, that run's filling.
The floor: the same grain-steps at the rate of LIGGGHTS' own loop with the run's model on the
same grains (study 8c, `bench/shear_speed.py --scene paper`: no walls, no glued layers, no seam,
nothing but the pair style and the integration).

    /usr/bin/python3 bench/paper_cost.py --runs /var/tmp/wetgran/paper /var/tmp/wetgran/paper25 \
        --fill-log /var/tmp/wetgran/paperfill25/log.liggghts
    /usr/bin/python3 bench/paper_cost.py --runs /var/tmp/wetgran/paper45 --add   # more runs, the rows kept

wall_min is what bench/paper.py timed of a finished run's LIGGGHTS (the sum over its attempts):
filling and shear as they ran, on a quiet machine or not. With --pause-log (the log that
bench/pause_runs.py keeps when it stops a run for a build or a benchmark and lets it go on), the
times the run was stopped are left out of every loop and of wall_min.

Writes bench/results/paper_cost.csv, paper_cost.png and paper_cost.meta.json.
"""
import argparse
import glob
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
import splitbottom_runs  # noqa: E402

GOAL_MIN, LIMIT_MIN = 30, 45  # issue 11: the paper scene, dry, end to end on 2 cores
FLOOR_VB = 42e-12  # the bridge volume of study 8c's Willett loop (models/willett.in's default)


def run_logs(work):
    """The logs of a run's attempts in order (log.attempt0, 1, ..., then the last log.liggghts)."""
    attempts = sorted(glob.glob(os.path.join(work, "log.attempt*")), key=lambda p: int(p.rsplit("attempt", 1)[1]))
    last = os.path.join(work, "log.liggghts")
    return attempts + ([last] if os.path.exists(last) else [])


def fill_and_parts(logs, pauses=None):
    """(fill seconds, fill steps, [(seconds, steps, grains) of each shear part]) over the attempts;
    the fill is the loops before the shear stage of the attempt that filled. With pauses
    (splitbottom_runs.read_pause_log), the seconds the run was not stopped."""
    fill_s, fill_steps, parts = 0.0, 0, []
    for log in logs:
        text = open(log, errors="replace").read()
        shear = text.find("in.splitbottom: shearing")
        if "in.splitbottom: filling" in text:
            filled = splitbottom_runs.loops(text[:shear] if shear >= 0 else text, pauses)
            fill_s += sum(s for s, _, _ in filled)
            fill_steps += sum(n for _, n, _ in filled)
        parts += splitbottom_runs.shear_loops(text, pauses)
    return fill_s, fill_steps, parts


def fill_of_log(path, pauses=None):
    """(fill minutes, fill steps, fill time step) of a deck's log that filled (e.g. a filling run
    made apart, for runs that reused a packing made at another step), the pauses left out."""
    text = open(path, errors="replace").read()
    fill_s, fill_steps, _ = fill_and_parts([path], pauses)
    start = text.find("in.splitbottom: filling")
    steps = splitbottom_runs.TIMESTEP.findall(text[:start])
    return fill_s / 60, fill_steps, float(steps[-1])


def floor_rate(shear_speed_csv, nprocs, model):
    """LIGGGHTS' own loop with `model` on the paper quarter's grains (study 8c), grain-steps per
    second on nprocs ranks: (stock binary, the same loop built by this package); the stock binary
    has no Willett model (nan)."""
    table = pd.read_csv(shear_speed_csv)
    loop = table[(table["where"] == "stock loop") & (table["model"] == model) & (table["nprocs"] == nprocs)]
    rate = loop.groupby("build")["grain_steps_per_s"].median()
    return float(rate.get("stock binary", np.nan)), float(rate.get("ours", np.nan))


def run_row(out, work, shear_speed_csv, nprocs, label, pauses=None):
    """The run's costs, or None when its logs hold no shear part yet; the times the run was
    stopped (pauses) left out."""
    fill_s, fill_steps, parts = fill_and_parts(run_logs(work), pauses)
    if not parts:
        return None
    info = json.load(open(os.path.join(out, "run_info.json")))
    attempts = os.path.join(work, "attempts.json")
    walls = [a["wall_s"] - splitbottom_runs.paused_within(pauses or [], a["start"], a["start"] + a["wall_s"])
             if a.get("wall_s") is not None else None
             for a in json.load(open(attempts))] if os.path.exists(attempts) else [None]
    rates = [n * g / s for s, n, g in parts if s > 0]
    steps_total = round(info["t_shear"] / info["dt"])
    grains = parts[-1][2]
    done = sum(n for _, n, _ in parts)
    rate = float(np.median(rates)) if rates else np.nan
    fastest = max(rates) if rates else np.nan
    stock, ours = floor_rate(shear_speed_csv, nprocs, info["model"])
    if info.get("model_params", {}).get("V_b", FLOOR_VB) != FLOOR_VB:
        stock = ours = np.nan  # study 8c measured the loop with 42 nl bridges only
    # Which pair loop sheared (doc/fused_pair_loop.md; runs made before it had LIGGGHTS' only).
    # Study 8c's floor rates predate it and came from an earlier VM: a fused run is compared with
    # LIGGGHTS' loop side by side in study 20b instead, not against them.
    fused = any("the fused pair loop" in open(log, errors="replace").read() for log in run_logs(work))
    if fused:
        stock = ours = np.nan
    return {"run": label, "model": info["model"], "pair_loop": "fused" if fused else "LIGGGHTS'",
            "dt_us": 1e6 * info["dt"], "t_c_over_dt": round(splitbottom_runs.contact_time(
                info["density"], info["r_min"], info["kn"], info["gamma_n"]) / info["dt"], 2),
            "sector_deg": info.get("periodic_sector_deg", np.nan), "grains": grains, "shear_s": info["t_shear"], "shear_steps_planned": steps_total, "steps_done": done, "parts": len(parts),
            "part_rate_min": min(rates) if rates else np.nan, "part_rate_median": rate, "part_rate_max": fastest,
            "shear_min_at_median": steps_total * grains / rate / 60,
            "shear_min_at_fastest": steps_total * grains / fastest / 60,
            "fill_min": fill_s / 60 if fill_steps else np.nan, "fill_steps": fill_steps or np.nan,
            "fill_from": "this run" if fill_steps else "",
            "floor_stock_loop_min": steps_total * grains / stock / 60,
            "floor_our_build_loop_min": steps_total * grains / ours / 60,
            # what bench/paper.py timed of LIGGGHTS (all attempts), once the shear stage is done
            "wall_min": sum(walls) / 60 if None not in walls and done >= 0.99 * steps_total else np.nan}


def figure(table, path):
    height = 2.2 + 1.1 * len(table)
    fig, ax = plt.subplots(figsize=(9, height))
    # The case, the series it belongs to (the first part of its run: its row in the notes), its seed.
    labels = ["{1} ({0}, seed {2})\nt_c/{3:.0f}, {4:.0f} deg\n{5:,} grains, {6} loop".format(
        r["run"].split("/")[0], *os.path.basename(r["run"]).rsplit("_s", 1), r["t_c_over_dt"], r["sector_deg"],
        int(r["grains"]),
        r.get("pair_loop") if isinstance(r.get("pair_loop"), str) else "LIGGGHTS'") for _, r in table.iterrows()]
    y = np.arange(len(table))
    fill = table["fill_min"].fillna(0)
    ax.barh(y, table["shear_min_at_fastest"], color="tab:blue", label="shear stage at its fastest part's rate")
    ax.barh(y, fill, left=table["shear_min_at_fastest"], color="tab:orange", label="filling at the run's step")
    ax.barh(y, table["shear_min_at_median"] - table["shear_min_at_fastest"], left=table["shear_min_at_fastest"] + fill,
            color="lightsteelblue", label="more, at the median part's rate")
    ax.scatter(table["floor_stock_loop_min"], y, marker="D", s=60, color="black", zorder=3,
               label="LIGGGHTS' own loop with the model, the same steps (stock binary)")
    ax.scatter(table["floor_our_build_loop_min"], y, marker="D", s=60, color="white", edgecolor="black", zorder=3,
               label="the same loop, this package's build")
    if "wall_min" in table:
        ax.scatter(table["wall_min"], y, marker="x", s=80, color="red", zorder=3,
                   label="as measured (LIGGGHTS in bench/paper.py; no filling if it reused a packing)")
    for x, style in ((GOAL_MIN, ":"), (LIMIT_MIN, "--")):
        ax.axvline(x, color="red", linestyle=style)
    ax.text(GOAL_MIN, len(table) - 0.25, "aim 30 min ", color="red", va="bottom", ha="right")
    ax.text(LIMIT_MIN, len(table) - 0.25, " at most 45", color="red", va="bottom", ha="left")
    ax.set_yticks(y)
    ax.set_yticklabels(labels)
    ax.set_xlabel("minutes on 2 ranks (paper scene, {:g} s of shear)".format(table["shear_s"].max()))
    ax.set_title("The paper scene end to end, against LIGGGHTS' own pair loop")
    ax.set_ylim(-0.6, len(table) + 0.1)
    # The legend below the axes, in a band of the figure of its own height (6 entries).
    band = 1.5 / height
    fig.legend(*ax.get_legend_handles_labels(), loc="lower center", ncol=1, fontsize=8, frameon=False)
    fig.tight_layout(rect=(0, band, 1, 1))
    fig.savefig(path, dpi=120)
    plt.close(fig)


def share_fills(rows):
    """A run that reused its seed's packing, made by another run in the same directory (bench/paper.py
    fills a seed's packing once for all its cases), is given that run's filling."""
    def series_and_seed(run):
        head, _, name = run.rpartition("/")
        return head, name.rpartition("_s")[2]

    makers = {series_and_seed(r["run"]) + (round(r["dt_us"], 6),): r for r in rows if r["fill_from"] == "this run"}
    for row in rows:
        maker = makers.get(series_and_seed(row["run"]) + (round(row["dt_us"], 6),))
        if not row["fill_from"] and maker is not None:
            row.update(fill_min=maker["fill_min"], fill_steps=maker["fill_steps"], fill_from=maker["run"])


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--runs", nargs="+", required=True, help="run directories of bench/paper.py (--runs)")
    p.add_argument("--fill-log", action="append", default=[],
                   help="the log of a filling made apart: it gives the fill of the runs at its step that have none")
    p.add_argument("--pause-log", help="when the runs were stopped (bench/pause_runs.py's log): left out of "
                                        "their times")
    p.add_argument("--nprocs", type=int, default=2)
    p.add_argument("--shear-speed", default=os.path.join(ROOT, "bench", "results", "shear_speed_paper.csv"))
    p.add_argument("--out", default=os.path.join(ROOT, "bench", "results"))
    p.add_argument("--add", action="store_true",
                   help="keep the rows of OUT/paper_cost.csv of other runs (whose logs may be gone)")
    args = p.parse_args(argv)
    started = time.time()
    pauses = splitbottom_runs.read_pause_log(args.pause_log) if args.pause_log else None
    rows = []
    for runs in args.runs:
        for info in sorted(glob.glob(os.path.join(runs, "paper", "*", "run_info.json"))):
            out = os.path.dirname(info)
            if os.path.isdir(out + "_work"):
                label = os.path.relpath(out, os.path.dirname(os.path.abspath(runs)))
                row = run_row(out, out + "_work", args.shear_speed, args.nprocs, label, pauses)
                rows += [row] if row else []
    if not rows:
        raise SystemExit("paper_cost: no paper-scene run in {}".format(", ".join(args.runs)))
    share_fills(rows)
    for log in args.fill_log:
        minutes, steps, dt = fill_of_log(log, pauses)
        for row in rows:
            if not row["fill_from"] and abs(row["dt_us"] - 1e6 * dt) < 1e-6 * row["dt_us"]:
                row.update(fill_min=minutes, fill_steps=steps, fill_from=log)
    table = pd.DataFrame(rows)
    table["end_to_end_min_at_fastest"] = table["shear_min_at_fastest"] + table["fill_min"]
    csv = os.path.join(args.out, "paper_cost.csv")
    if args.add and os.path.exists(csv):
        kept = pd.read_csv(csv)
        table = pd.concat([kept[~kept["run"].isin(table["run"])], table], ignore_index=True)
    os.makedirs(args.out, exist_ok=True)
    table.to_csv(csv, index=False, float_format="%.4g")
    figure(table, os.path.join(args.out, "paper_cost.png"))
    benchmeta.write_meta(args.out, "paper_cost", started)
    with pd.option_context("display.width", 250, "display.max_columns", 30):
        print(table.to_string(index=False))


if __name__ == "__main__":
    main()
