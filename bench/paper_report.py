"""The report of bench/paper.py: from the per-run results (RESULTS/<scene>/runs/<case>_s<seed>/:
summary.json, fields.csv, contacts_sample.csv) the paper's figures 2-6 for our models, the same
with LIGGGHTS' built-ins, series.csv / series.json (every number with its seed-to-seed error)
and README.md (the table beside the paper's values). Nothing here is typed in: every number
comes from the runs; the interpretation, written by hand, is NOTES.md beside it."""
import glob
import json
import os
import warnings

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from postproc import fit, report  # noqa: E402

HEIGHTS = (0.25, 0.5, 0.75)  # of the filling height H
RATE_THRESHOLD = 0.08  # 1/s, the paper's
COLOURS = {"dry": "black", "willett_4.2nl": "tab:blue", "willett_20nl": "tab:cyan", "willett_42nl": "tab:green",
           "willett_130nl": "tab:red", "migration_42nl": "tab:olive", "linear_irreversible": "tab:purple", "sjkr": "tab:orange", "easo": "tab:brown",
           "luding": "tab:pink"}


def load(directory):
    """{case: [(summary, fields, contacts), ...]} of the runs done, seeds in order."""
    runs = {}
    for path in sorted(glob.glob(os.path.join(directory, "runs", "*", "summary.json"))):
        summary = json.load(open(path))
        here = os.path.dirname(path)
        fields = pd.read_csv(os.path.join(here, "fields.csv"))
        contacts = pd.read_csv(os.path.join(here, "contacts_sample.csv"))
        runs.setdefault(summary["case"], []).append((summary, fields, contacts))
    for case in runs:
        runs[case].sort(key=lambda r: r[0]["seed"])
    return runs


def mean_error(values, fit_errors=None):
    """(mean, error, kind): the standard error of the seeds' mean; with one seed, the fit's error."""
    values = np.array([v for v in values if v is not None and np.isfinite(v)], dtype=float)
    if len(values) == 0:
        return np.nan, np.nan, "none"
    if len(values) == 1:
        err = fit_errors[0] if fit_errors else np.nan
        return float(values[0]), float(err) if err is not None else np.nan, "fit (1 seed)"
    return float(values.mean()), float(values.std(ddof=1) / np.sqrt(len(values))), "seeds ({})".format(len(values))


def aggregate(runs, cases):
    rows = []
    for case in cases:
        if case.name not in runs:
            continue
        summaries = [s for s, _, _ in runs[case.name]]
        H = summaries[0]["geometry"]["H"]
        row = {"case": case.name, "family": case.family, "model": case.model, "mapping": case.mapping,
               "seeds": len(summaries), "scene": summaries[0]["scene"]}
        for key in ("mu_m", "c", "mu_m_origin"):
            row[key], row[key + "_err"], row[key + "_err_kind"] = mean_error(
                [s["yield_locus"][key] for s in summaries], [s["yield_locus"].get(key + "_err") for s in summaries])
        for f in HEIGHTS:
            for column in ("R_c", "W"):
                values = [fit.band_at_height(s["shear_band"], column, f * H) for s in summaries]
                errors = [fit.band_at_height(s["shear_band"], column + "_err", f * H) for s in summaries]
                key = "{}_{:.2f}H".format(column, f)
                row[key], row[key + "_err"], _ = mean_error(values, errors)
        row["drive_ratio"] = float(np.mean([s["drive_ratio"] for s in summaries if s["drive_ratio"] is not None]))
        row["wall_s_per_run"] = float(np.mean([s["wall_s"] for s in summaries]))
        row["shear_s_per_run"] = float(np.mean([s["shear_loop_s"] for s in summaries]))
        row["grains"] = summaries[0]["grains"]
        steps = sorted({float(s["dt"]) for s in summaries})
        row["dt_us"] = 1e6 * steps[0] if len(steps) == 1 else np.nan  # nan: the seeds' steps differ
        # the seeds may have run on different ranks, or two at once (bench/paper.py --parallel)
        row["nprocs"] = "/".join(str(n) for n in sorted({s["nprocs"] for s in summaries}))
        row["at_once"] = max(s.get("parallel", 1) for s in summaries)
        rows.append(row)
    return pd.DataFrame(rows)


def _cells(fields, summary):
    """The cells of the yield locus: strain rate above the threshold, away from the walls."""
    cells = fit.away_from_walls(fields, summary["geometry"], summary["yield_locus"]["wall_margin"])
    return cells[(cells["strain_rate"] > RATE_THRESHOLD) & cells["p"].notna() & cells["tau"].notna()]


def _label(name, table):
    row = table.set_index("case").loc[name] if name in set(table["case"]) else None
    return name if row is None else "{} (mu_m {}, c {})".format(
        name, report.with_error(row["mu_m"], row["mu_m_err"]), report.with_error(row["c"], row["c_err"], "Pa"))


def _legend(ax, **kw):
    if ax.get_legend_handles_labels()[0]:
        ax.legend(**kw)


def _save(fig, path, title):
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def fig_force_overlap(runs, names, path, title, apart_panel):
    panels = 2 if apart_panel else 1
    fig, axes = plt.subplots(1, panels, figsize=(6.5 * panels, 4.8), squeeze=False)
    for name in names:
        if name not in runs:
            continue
        contacts = runs[name][0][2]
        for k, ax in enumerate(axes[0]):
            part = contacts if k == 0 else contacts[contacts["delta"] <= 0]
            ax.scatter(part["delta"] * 1e6, part["f_n"] * 1e3, s=2, alpha=0.4, color=COLOURS.get(name), label=name)
    for k, ax in enumerate(axes[0]):
        ax.axhline(0, color="0.5", lw=0.5)
        ax.axvline(0, color="0.5", lw=0.5)
        ax.set_xlabel("overlap delta [um] (negative: apart)")
        ax.set_ylabel("normal force f_n [mN] (positive: repulsive)")
        ax.set_title("all contacts of the last snapshot" if k == 0 else "pairs apart (delta <= 0): the bridges",
                     fontsize=9)
        _legend(ax, fontsize=7, markerscale=4)
    _save(fig, path, title)


def fig_shear_band(runs, names, table, path, title):
    fig, ax = plt.subplots(figsize=(7, 5))
    for name in names:
        if name not in runs:
            continue
        H = runs[name][0][0]["geometry"]["H"]
        z = np.linspace(0.05, 0.95, 19) * H
        rc = np.array([[fit.band_at_height(s["shear_band"], "R_c", zz) for zz in z] for s, _, _ in runs[name]])
        w = np.array([[fit.band_at_height(s["shear_band"], "W", zz) for zz in z] for s, _, _ in runs[name]])
        if not np.isfinite(rc).any():
            continue  # no height with a fitted band
        with warnings.catch_warnings():  # heights fitted in no seed stay NaN
            warnings.simplefilter("ignore", RuntimeWarning)
            rc_mean, w_mean = np.nanmean(rc, axis=0), np.nanmean(w, axis=0)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)
            err = np.nanstd(rc, axis=0, ddof=1) / np.sqrt(len(rc)) if len(rc) > 1 else None
        colour = COLOURS.get(name)
        ax.errorbar(rc_mean * 1e3, z * 1e3, xerr=None if err is None else err * 1e3, color=colour, lw=2,
                    capsize=2, label=name)
        ax.plot((rc_mean - w_mean) * 1e3, z * 1e3, "--", color=colour, lw=1)
        ax.plot((rc_mean + w_mean) * 1e3, z * 1e3, "--", color=colour, lw=1)
    g = next(iter(runs.values()))[0][0]["geometry"]
    ax.axvline(g["R_s"] * 1e3, color="0.5", ls=":", lw=1)
    ax.set_xlabel("r [mm]: R_c (solid, seed-to-seed errors) and R_c -+ W (dashed)")
    ax.set_ylabel("z [mm]")
    _legend(ax, fontsize=8)
    _save(fig, path, title)


def fig_yield_locus(runs, names, table, path, title):
    fig, ax = plt.subplots(figsize=(7, 5))
    indexed = table.set_index("case")
    for name in names:
        if name not in runs:
            continue
        cells = pd.concat([_cells(f, s) for s, f, _ in runs[name]])
        colour = COLOURS.get(name)
        ax.scatter(cells["p"], cells["tau"], s=6, alpha=0.35, color=colour)
        row = indexed.loc[name]
        if not (np.isfinite(row["mu_m"]) and np.isfinite(row["c"])):
            continue
        p = np.linspace(0, cells["p"].max() if len(cells) else 1, 20)
        ax.plot(p, row["mu_m"] * p + row["c"], color=colour, lw=2, label=_label(name, table))
    ax.set_xlabel("pressure p [Pa]")
    ax.set_ylabel("|tau| [Pa]")
    ax.set_xlim(left=0)
    ax.set_ylim(bottom=0)
    _legend(ax, fontsize=7)
    _save(fig, path, title + "\n(cells with strain rate > {:g} 1/s, all seeds; lines: mean fits over the seeds)".format(
        RATE_THRESHOLD))


def fig_cohesion_vs_volume(table, path, title):
    fig, ax = plt.subplots(figsize=(6, 4.5))
    rows = table[table["case"].str.startswith("willett") | (table["case"] == "dry")]
    volumes = [0.0 if c == "dry" else float(c.split("_")[1][:-2]) for c in rows["case"]]
    ax.errorbar(volumes, rows["c"], yerr=rows["c_err"], fmt="o-", capsize=4, color="tab:green")
    ax.axhline(0, color="0.5", lw=0.5)
    ax.set_xlabel("liquid bridge volume V_b [nl] (0: dry)")
    ax.set_ylabel("macroscopic cohesion c [Pa]")
    _save(fig, path, title)


PAPER_SAYS = {"dry": "mu_m = 0.14, c = 0", "willett_4.2nl": "band wider than dry, R_c unchanged",
              "willett_130nl": "widest band; c largest (Fig. 5b)", "willett_42nl": "c > 0 (Fig. 5b)",
              "willett_20nl": "c between 4.2 and 42 nl",
              "linear_irreversible": "much larger yield stress than 42 nl (Fig. 6)"}
COLUMNS = ("| {} | seeds | mu_m | c | mu_m (c = 0) | R_c(H/2) [mm] | W(H/2) [mm] | drive ratio | dt [us] | "
           "wall time per run | paper |")


def table_row(row, first):
    """One line of a series table: `first` is the case (a scene's table) or case and scene (the index)."""
    def value(key, unit="", scale=1.0):
        return report.with_error(row[key], row[key + "_err"], unit, scale)
    at_once = ", up to {} runs at once".format(row["at_once"]) if row.get("at_once", 1) > 1 else ""
    return "| {} | {} | {} | {} | {} | {} | {} | {:.2f} | {:.2f} | {:.0f} s ({} MPI ranks{}, {} grains) | {} |".format(
        first, row["seeds"], value("mu_m"), value("c", "Pa"), value("mu_m_origin"), value("R_c_0.50H", scale=1e-3),
        value("W_0.50H", scale=1e-3), row["drive_ratio"], row["dt_us"], row["wall_s_per_run"], row["nprocs"], at_once,
        row["grains"], PAPER_SAYS.get(row["case"], ""))


def markdown(table, scene, notes):
    lines = ["# The reference paper's series, scene `{}`".format(scene), "",
             "Generated by `bench/paper.py --scene {} --report` from `runs/*/summary.json` (do not edit: the".format(scene),
             "interpretation is NOTES.md). Errors: standard error of the mean over the seeds (kind in",
             "series.csv; with one seed the fit's own error, which underestimates it). R_c and W at half the",
             "filling height H; wall time: one run on the stated ranks, fill included when the seed's",
             "packing was made by it.", "",
             COLUMNS.format("case | family"), "|" + "---|" * 12]
    lines += [table_row(row, "{} | {}".format(row["case"], row["family"])) for _, row in table.iterrows()]
    lines += ["", "Mappings (how each case is set up; the built-ins' reasons are in inputs/models/):", ""]
    lines += ["- `{}`: {}".format(row["case"], row["mapping"]) for _, row in table.iterrows()]
    lines += ["", "Figures: fig2_force_overlap_linear_irreversible.png, fig3_force_overlap_willett.png,",
              "fig4_shear_band.png, fig5a_yield_locus.png, fig5b_cohesion_vs_volume.png, fig6_yield_locus_adhesive.png;",
              "with LIGGGHTS' built-ins: builtins_force_overlap.png, builtins_shear_band.png, builtins_yield_locus.png.", ""]
    if notes:
        lines += ["## Notes", "", notes.strip(), ""]
    return "\n".join(lines) + "\n"


def write_index(results):
    """RESULTS/README.md: every scene's series side by side, case by case, so each number says
    which scale it comes from; read from the scenes' series.csv (written by `write`)."""
    scenes = [s for s in ("paper", "demo", "tiny") if os.path.exists(os.path.join(results, s, "series.csv"))]
    if not scenes:
        return None
    tables = {s: pd.read_csv(os.path.join(results, s, "series.csv")) for s in scenes}
    order = list(dict.fromkeys(c for s in scenes for c in tables[s]["case"]))
    lines = ["# The reference paper's series: every scale", "",
             "Generated by `bench/paper.py --report` from each scene's series.csv (do not edit). One row per",
             "case and scene: `paper` is the paper's own cell (a quarter with periodic boundaries, ~37,000",
             "grains, 9 s of shear), `demo` a smaller quarter (3,230 grains, 1.2 s) that runs every model with",
             "3 seeds; scene tables, figures and notes: {}.".format(
                 ", ".join("[{0}/README.md]({0}/README.md)".format(s) for s in scenes)),
             "Errors: over the seeds (standard error of the mean); with one seed the fit's own error, which",
             "underestimates it.", "",
             COLUMNS.format("case | scene"), "|" + "---|" * 12]
    for case in order:
        for s in scenes:
            rows = tables[s][tables[s]["case"] == case]
            if len(rows):
                lines.append(table_row(rows.iloc[0], "{} | {}".format(case, s)))
    with open(os.path.join(results, "README.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    return os.path.join(results, "README.md")


def write(directory, scene, cases):
    runs = load(directory)
    if not runs:
        raise SystemExit("paper: no run done in {}".format(directory))
    table = aggregate(runs, cases)
    table.to_csv(os.path.join(directory, "series.csv"), index=False)
    with open(os.path.join(directory, "series.json"), "w") as f:
        json.dump(table.to_dict(orient="records"), f, indent=1, default=float)
    wet = ["dry", "willett_4.2nl", "willett_20nl", "willett_42nl", "willett_130nl"]
    ours_and_builtins = ["dry", "willett_42nl", "linear_irreversible", "sjkr", "easo", "luding"]
    figures = {
        "fig2_force_overlap_linear_irreversible.png": lambda path: fig_force_overlap(
            runs, ["linear_irreversible"], path, "Fig. 2: linear irreversible adhesion, force against overlap", False),
        "fig3_force_overlap_willett.png": lambda path: fig_force_overlap(
            runs, wet[1:], path, "Fig. 3: Willett bridges of 4 volumes, force against overlap", True),
        "fig4_shear_band.png": lambda path: fig_shear_band(
            runs, ["dry", "willett_4.2nl", "willett_130nl", "willett_20nl", "willett_42nl"], table, path,
            "Fig. 4: shear band, dry and wet"),
        "fig5a_yield_locus.png": lambda path: fig_yield_locus(
            runs, ["dry", "willett_42nl", "willett_130nl"], table, path, "Fig. 5a: yield locus, dry and wet"),
        "fig5b_cohesion_vs_volume.png": lambda path: fig_cohesion_vs_volume(
            table, path, "Fig. 5b: cohesion against bridge volume"),
        "fig6_yield_locus_adhesive.png": lambda path: fig_yield_locus(
            runs, ["dry", "willett_42nl", "linear_irreversible"], table, path,
            "Fig. 6: yield locus, dry, 42 nl and linear irreversible"),
        "builtins_force_overlap.png": lambda path: fig_force_overlap(
            runs, ours_and_builtins[1:], path, "ours and LIGGGHTS' built-ins, force against overlap", True),
        "builtins_shear_band.png": lambda path: fig_shear_band(
            runs, ours_and_builtins, table, path, "shear band: ours and LIGGGHTS' built-ins"),
        "builtins_yield_locus.png": lambda path: fig_yield_locus(
            runs, ours_and_builtins, table, path, "yield locus: ours and LIGGGHTS' built-ins"),
    }
    for name, draw in figures.items():
        draw(os.path.join(directory, name))
    notes_path = os.path.join(directory, "NOTES.md")
    notes = open(notes_path).read() if os.path.exists(notes_path) else ""
    with open(os.path.join(directory, "README.md"), "w") as f:
        f.write(markdown(table, scene, notes))
    return directory
