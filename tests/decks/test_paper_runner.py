"""bench/paper.py, the series runner, on the tiny scene: two cases, one seed. It writes every
figure and the table from the runs, the table's numbers are those of the runs, and a second
call runs nothing."""
import json
import os
import signal
import subprocess
import sys
import time

import pandas as pd
import pytest

import run_cases  # noqa: F401  (puts the repository on sys.path)
from postproc import report

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
FIGURES = ["fig2_force_overlap_linear_irreversible.png", "fig3_force_overlap_willett.png", "fig4_shear_band.png",
           "fig5a_yield_locus.png", "fig5b_cohesion_vs_volume.png", "fig6_yield_locus_adhesive.png",
           "builtins_force_overlap.png", "builtins_shear_band.png", "builtins_yield_locus.png"]


def command(liggghts, tmp_path, cases="dry,willett_42nl", *extra):
    return [sys.executable, os.path.join(ROOT, "bench", "paper.py"), "--scene", "tiny",
            "--cases", cases, "--seeds", "1", "--np", "1", "--liggghts", liggghts,
            "--runs", str(tmp_path / "runs"), "--results", str(tmp_path / "results")] + list(extra)


def runner(liggghts, tmp_path, cases="dry,willett_42nl", *extra):
    run = subprocess.run(command(liggghts, tmp_path, cases, *extra), capture_output=True, text=True)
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
    # the index of every scale done: the same number, on the row of its scene
    index = (tmp_path / "results" / "README.md").read_text()
    assert "| dry | tiny | 1 | {} |".format(report.with_error(locus["mu_m"], locus["mu_m_err"])) in index
    assert summary["wall_s"] > 0 and 0.5 < summary["drive_ratio"] <= 1.05
    for name in ("fields.csv", "contacts_sample.csv"):
        assert (results / "runs" / "willett_42nl_s15485863" / name).stat().st_size > 1000
    bridges = pd.read_csv(results / "runs" / "willett_42nl_s15485863" / "contacts_sample.csv")
    assert (bridges["delta"] < 0).sum() > 0 and (bridges.loc[bridges["delta"] < 0, "f_n"] < 0).all()
    second = runner(liggghts, tmp_path)
    assert "2 runs, 2 done, 0 to run" in second and second.count("done before, skipped") == 2


def test_a_run_cut_short_goes_on_from_its_restart_file(liggghts, tmp_path):
    """The runner killed in the middle of a run's shear stage (as at the end of a session), then
    started again: the run goes on from its newest restart file, its wall time adds the attempts."""
    first = subprocess.Popen(command(liggghts, tmp_path, "dry", "--restart-every", "300"),
                             stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT, start_new_session=True)
    out = tmp_path / "runs" / "tiny" / "dry_s15485863"
    deadline = time.time() + 300
    while not (out / "restart.1").exists() and first.poll() is None and time.time() < deadline:
        time.sleep(0.2)
    assert first.poll() is None, "the run ended before it could be cut short"
    os.killpg(first.pid, signal.SIGKILL)  # perhaps while restart.1 is written: then restart.0 serves
    first.wait()
    assert not (tmp_path / "results" / "tiny" / "runs" / "dry_s15485863" / "summary.json").exists()
    # a restart file does not hold the time step: the run goes on with its own, not another
    other = subprocess.run(command(liggghts, tmp_path, "dry", "--restart-every", "300", "--var", "dt_frac=30"),
                           capture_output=True, text=True)
    assert other.returncode != 0 and "was started at dt = t_c/25; it cannot go on with --var dt_frac=30" in other.stderr
    second = runner(liggghts, tmp_path, "dry", "--restart-every", "300")
    assert "dry seed 15485863: resuming from" in second and "(attempt 2)" in second
    summary = json.load(open(tmp_path / "results" / "tiny" / "runs" / "dry_s15485863" / "summary.json"))
    # the parts of both attempts cover the shear stage (1,236 steps; a part cut short is not counted)
    assert summary["attempts"] == 2 and 1236 <= summary["shear_steps"] < 1236 + 300
    attempts = json.load(open(str(out) + "_work/attempts.json"))
    assert summary["wall_s"] == sum(a["wall_s"] for a in attempts) and attempts[0]["wall_s"] > 0


def test_parts_run_again_after_a_cut_short_restart_file_count_once():
    """bench/paper.py's counted_loops: an attempt cut short after its part to step 600 ended but
    while restart.1 was written goes on from step 300 (restart.0); the part to 600 is counted once,
    from the attempt that ran it last. An attempt recorded before resumed_step existed counts all."""
    sys.path.insert(0, os.path.join(ROOT, "bench"))
    import paper
    first = {"resumed_step": 0, "shear_loops": [[2.0, 300, 9], [2.1, 300, 9]]}
    second = {"resumed_step": 300, "shear_loops": [[2.2, 300, 9], [2.3, 336, 9]]}
    assert paper.counted_loops([first, second]) == [(2.0, 300, 9), (2.2, 300, 9), (2.3, 336, 9)]
    assert sum(n for _, n, _ in paper.counted_loops([first, dict(second, resumed_step=600)])) == 600 + 636
    assert len(paper.counted_loops([{"shear_loops": [[1.0, 300, 9]] * 2}, {"shear_loops": [[1.0, 300, 9]]}])) == 3


def test_a_resumed_run_keeps_its_time_step(tmp_path):
    """The step a run was started with, t_c/dt, from its run_info.json (what a resumed run is given)."""
    sys.path.insert(0, os.path.join(ROOT, "bench"))
    import paper
    import numpy as np
    m_eff = 2000 * 4 / 3 * np.pi * 0.733e-3 ** 3 / 2
    t_c = np.pi / np.sqrt(100 / m_eff - (2e-3 / (2 * m_eff)) ** 2)
    info = {"density": 2000, "r_min": 0.733e-3, "kn": 100, "gamma_n": 2e-3, "dt": t_c / 50}
    (tmp_path / "run_info.json").write_text(json.dumps(info))
    assert paper.step_fraction_of(str(tmp_path)) == pytest.approx(50, rel=1e-12)


def test_deck_variables_for_a_candidate_series():
    """--var NAME=VALUE reaches every run's deck variables (a candidate series for
    bench/same_physics.py); a malformed one is refused."""
    sys.path.insert(0, os.path.join(ROOT, "bench"))
    import paper
    args = paper.parse(["--scene", "tiny", "--var", "dt_frac=25", "--var", "skin_frac=0.2"])
    assert args.deck_vars == {"dt_frac": "25", "skin_frac": "0.2"}
    assert paper.parse(["--scene", "tiny"]).deck_vars == {}
    with pytest.raises(SystemExit):
        paper.parse(["--var", "dt_frac"])


def test_parallel_runs_share_out_the_seeds(liggghts, tmp_path):
    out = runner(liggghts, tmp_path, "dry", "--seeds", "2", "--parallel", "2")
    assert "2 runs, 0 done, 2 to run on 1 ranks, 2 at once" in out and out.count("[1/1] dry seed") == 2
    table = pd.read_csv(tmp_path / "results" / "tiny" / "series.csv")
    assert list(table["case"]) == ["dry"] and (table["seeds"] == 2).all()
    assert "1 MPI ranks, up to 2 runs at once" in (tmp_path / "results" / "tiny" / "README.md").read_text()
    spans = []
    for seed in (15485863, 179424673):
        summary = json.load(open(tmp_path / "results" / "tiny" / "runs" / "dry_s{}".format(seed) / "summary.json"))
        assert summary["parallel"] == 2
        start = json.load(open(tmp_path / "runs" / "tiny" / "dry_s{}_work".format(seed) / "attempts.json"))[0]["start"]
        spans.append((start, start + summary["wall_s"]))
    (a0, a1), (b0, b1) = spans
    assert a0 < b1 and b0 < a1, "the two runs did not overlap in time: {}".format(spans)
