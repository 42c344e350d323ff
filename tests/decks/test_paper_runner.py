"""bench/paper.py, the series runner, on the tiny scene: two cases, one seed. It writes every
figure and the table from the runs, the table's numbers are those of the runs, and a second
call runs nothing."""
import json
import os
import subprocess
import sys

import pandas as pd

import run_cases  # noqa: F401  (puts the repository on sys.path)
from postproc import report

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
FIGURES = ["fig2_force_overlap_linear_irreversible.png", "fig3_force_overlap_willett.png", "fig4_shear_band.png",
           "fig5a_yield_locus.png", "fig5b_cohesion_vs_volume.png", "fig6_yield_locus_adhesive.png",
           "builtins_force_overlap.png", "builtins_shear_band.png", "builtins_yield_locus.png"]


def runner(liggghts, tmp_path):
    command = [sys.executable, os.path.join(ROOT, "bench", "paper.py"), "--scene", "tiny",
               "--cases", "dry,willett_42nl", "--seeds", "1", "--np", "1", "--liggghts", liggghts,
               "--runs", str(tmp_path / "runs"), "--results", str(tmp_path / "results")]
    run = subprocess.run(command, capture_output=True, text=True)
    assert run.returncode == 0, run.stdout[-2000:] + run.stderr[-2000:]
    return run.stdout


def test_runner_writes_figures_and_table_and_skips_what_is_done(liggghts, tmp_path):
    first = runner(liggghts, tmp_path)
    assert "2 runs, 0 done, 2 to run" in first and "[2/2] willett_42nl" in first
    results = tmp_path / "results" / "tiny"
    for figure in FIGURES:
        assert (results / figure).stat().st_size > 5000, figure
    table = pd.read_csv(results / "series.csv")
    assert list(table["case"]) == ["dry", "willett_42nl"] and (table["seeds"] == 1).all()
    text = (results / "README.md").read_text()
    summary = json.load(open(results / "runs" / "dry_s15485863" / "summary.json"))
    locus = summary["yield_locus"]
    # the table's number is the run's, printed with its error (one seed: the fit's)
    assert "| dry | ours | 1 | {} |".format(report.with_error(locus["mu_m"], locus["mu_m_err"])) in text
    assert summary["wall_s"] > 0 and 0.5 < summary["drive_ratio"] <= 1.05
    for name in ("fields.csv", "contacts_sample.csv"):
        assert (results / "runs" / "willett_42nl_s15485863" / name).stat().st_size > 1000
    bridges = pd.read_csv(results / "runs" / "willett_42nl_s15485863" / "contacts_sample.csv")
    assert (bridges["delta"] < 0).sum() > 0 and (bridges.loc[bridges["delta"] < 0, "f_n"] < 0).all()
    second = runner(liggghts, tmp_path)
    assert "2 runs, 2 done, 0 to run" in second and second.count("done before, skipped") == 2
