"""The benchmarks' parsers, on inputs made here: a perf report grouped per rank
(bench/shear_speed.py), cachegrind's table of a run (bench/cache_sim.py), the time step of a
restart file's header (bench/splitbottom_runs.py), the
facts of a packing (bench/fill_step.py); the core-speed kernels (bench/core_memory.py) on tiny sizes."""
import json
import os
import struct
import sys
import time

import numpy as np
import pandas as pd
import pytest
from scipy import stats

import run_cases  # noqa: F401  (puts the repository on sys.path)

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "bench"))
import cache_sim  # noqa: E402
import fill_step  # noqa: E402
import inner_share_counts  # noqa: E402
import perf_phases  # noqa: E402
import shear_speed  # noqa: E402
import splitbottom_runs  # noqa: E402
import tried_table  # noqa: E402

REPORT = """# Samples: 1K of event 'cpu-clock'
#
    30.00%    101:liggghts_abc    liggghts_abc         [.] LIGGGHTS::PairStyles::Granular<X>::compute_force
    20.00%    102:liggghts_abc    liggghts_abc         [.] LIGGGHTS::PairStyles::Granular<X>::compute_force
    10.00%    101:liggghts_abc    liggghts_abc         [.] LIGGGHTS::ContactModels::TangentialModel<2>::surfacesIntersect
    25.00%    102:liggghts_abc    mca_btl_vader.so     [.] 0x00000000000878b5
     5.00%    101:liggghts_abc    libliggghts.so.3.8.0 [.] LAMMPS_NS::FixMove::initial_integrate
     4.00%    103:liggghts_abc    libc.so.6            [.] __memmove_avx_unaligned
     6.00%    104:mpirun          mpirun               [.] opal_progress
"""


def test_perf_report_grouped_per_rank():
    frame = shear_speed.group_profile(REPORT, nprocs=2).set_index("what")
    loop, models, mpi = ("pair: loop (Granular::compute_force)", "pair: contact models",
                         "MPI library (messages and waiting for the other rank)")
    # mpirun's samples and the third (forked) process are not the ranks'
    assert list(frame.columns) == ["percent", "rank 0", "rank 1"]
    assert frame.loc[loop, "percent"] == 50.0 and frame.loc[mpi, "percent"] == 25.0
    # rank 0 (pid 101): 30 + 10 + 5 samples; rank 1 (pid 102): 20 + 25
    assert frame.loc[loop, "rank 0"] == pytest.approx(100 * 30 / 45, abs=0.05)
    assert frame.loc[models, "rank 0"] == pytest.approx(100 * 10 / 45, abs=0.05)
    assert frame.loc[mpi, "rank 1"] == pytest.approx(100 * 25 / 45, abs=0.05)
    assert frame["rank 0"].sum() == pytest.approx(100, abs=0.2)
    everything = shear_speed.group_profile(REPORT)
    assert "rank 2" in everything.columns and "rank 3" not in everything.columns


def restart_header(step):
    def string(flag, text):
        data = text.encode() + b"\0"
        return struct.pack("<ii", flag, len(data)) + data
    return (string(0, "Version LIGGGHTS-PUBLIC 3.8.0") + struct.pack("<iiiiii", 1, 4, 2, 4, 3, 8)
            + string(4, "si") + struct.pack("<iq", 5, step) + struct.pack("<ii", 6, 3))


def test_restart_file_step(tmp_path):
    path = tmp_path / "restart.0"
    path.write_bytes(restart_header(500000) + b"\0" * 64)
    assert splitbottom_runs.restart_step(str(path)) == 500000
    other = tmp_path / "not_a_restart"
    other.write_bytes(struct.pack("<ii", 0, 3) + b"ab\0" + b"\0" * 64)
    with pytest.raises(SystemExit):
        splitbottom_runs.restart_step(str(other))


def test_packing_facts():
    """Grains of radius 1 mm on a square lattice (spacing 2 mm) in a 90 degree sector, 10 layers:
    the bed's top is the top layer's tops, the bulk solid fraction that of the lattice, pi/6."""
    r, rows = 1e-3, []
    for layer in range(10):
        for x in np.arange(0.0013, 0.05, 2e-3):
            for y in np.arange(0.0013, 0.05, 2e-3):
                if 0.0147 + 4e-3 < np.hypot(x, y) < 0.05 - 4e-3:
                    rows.append((len(rows) + 1, 2 if layer == 0 else 1, 2 * r, 2000, x, y, r + 2 * r * layer))
    grains = pd.DataFrame(rows, columns=["id", "type", "diameter", "density", "x", "y", "z"])
    facts = fill_step.packing_facts(grains, r_max=1e-3, R_i=0.0147, R_o=0.05)
    assert facts["grains"] == len(rows) and facts["glued"] == (grains["type"] == 2).sum()
    assert facts["bed_height_mm"] == pytest.approx(20.0)
    assert facts["bulk_solid_fraction"] == pytest.approx(np.pi / 6, rel=0.08)


def test_read_packing_and_the_box_top_for_an_equal_count_cut(tmp_path):
    """A data file as write_data leaves it: the grains' columns and the box's lower z; the box top
    that puts the grains' median height in the middle of the box."""
    path = tmp_path / "packing.data"
    path.write_text("LAMMPS data file via write_data\n\n3 atoms\n3 atom types\n\n"
                    "-0.05 0.05 xlo xhi\n-0.05 0.05 ylo yhi\n-2.0e-03 6.0e-02 zlo zhi\n\nAtoms\n\n"
                    "7 2 2.0e-03 2000 0.02 0.001 1.0e-03 0 0 0\n"
                    "8 1 1.5e-03 2000 0.03 0.002 4.0e-03 0 0 0\n"
                    "9 1 2.5e-03 2000 0.04 0.003 9.0e-03 0 0 0\n\nVelocities\n\n"
                    "7 0 0 0 0 0 0\n8 0 0 0 0 0 0\n9 0 0 0 0 0 0\n")
    grains, zlo = splitbottom_runs.read_packing(str(path))
    assert zlo == pytest.approx(-2.0e-3)
    assert list(grains["id"]) == [7, 8, 9] and list(grains["type"]) == [2, 1, 1]
    assert list(grains["diameter"]) == pytest.approx([2.0e-3, 1.5e-3, 2.5e-3])
    assert shear_speed.box_top_for_cut(str(path)) == pytest.approx(2 * 4.0e-3 + 2.0e-3)


def test_the_deck_contact_time():
    """t_c = pi / sqrt(k/m_eff - (gamma/2 m_eff)^2) of two of the smallest grains; without
    damping, pi sqrt(m_eff/k)."""
    m_eff = 2000 * 4 / 3 * np.pi * 0.733e-3 ** 3 / 2
    assert splitbottom_runs.contact_time(2000, 0.733e-3, 100, 0.0) == pytest.approx(np.pi * np.sqrt(m_eff / 100))
    damped = splitbottom_runs.contact_time(2000, 0.733e-3, 100, 2e-3)
    assert damped == pytest.approx(np.pi / np.sqrt(100 / m_eff - (2e-3 / (2 * m_eff)) ** 2))
    assert damped > splitbottom_runs.contact_time(2000, 0.733e-3, 100, 0.0)
    assert shear_speed.deck_dt(dt_frac=25) == pytest.approx(damped / 25)


def test_core_memory_kernels_give_a_time_per_load_on_each_core(tmp_path):
    """bench/core_memory.py end to end on tiny sizes: one row per kernel and working set, for
    each core alone and all at once, with positive times and the slower core named."""
    import core_memory
    core_memory.main(["--repeats", "1", "--loads", "20000", "--sizes", "16,64", "--out", str(tmp_path)])
    table = pd.read_csv(tmp_path / "core_memory.csv")
    cores = sorted(os.sched_getaffinity(0))
    assert len(table) == 3 * 2  # flops and two working sets, alone and together
    for c in cores:
        assert (table["core{}_ns".format(c)] > 0).all()
    assert (table["slowest_over_fastest"] >= 1.0).all()
    assert set(table["slowest_core"]) <= set(cores)
    assert (tmp_path / "core_memory.meta.json").exists()


def test_one_seed_difference_judged_by_another_series_scatter():
    """bench/same_physics.py with one seed per series: the difference over sqrt(2) times the
    yardstick's scatter is z; within_scatter compares it with one sigma; wall times give the
    speed-up; an observable the yardstick lacks is left unjudged."""
    import same_physics
    ref = {"mu_m": 0.140, "W_0.50H_mm": 11.0, "c_Pa": 1.0, "shear_loop_s": 200.0}
    cand = {"mu_m": 0.150, "W_0.50H_mm": 14.0, "c_Pa": 2.0, "shear_loop_s": 100.0}
    rows = {r["observable"]: r for r in same_physics.compare_one_seed(
        "dry", 1, ref, cand, {"mu_m": 0.016, "W_0.50H_mm": 1.75}, yardstick_seeds=3)}
    z = 0.010 / (np.sqrt(2) * 0.016)
    assert rows["mu_m"]["z"] == pytest.approx(z)
    # Student's t with 2 degrees of freedom, two-sided, in closed form: p = 1 - |z| / sqrt(z^2 + 2)
    assert rows["mu_m"]["p_chance"] == pytest.approx(1.0 - z / np.sqrt(z * z + 2.0))
    assert rows["mu_m"]["yardstick_seeds"] == 3
    assert rows["mu_m"]["within_scatter"] is True
    assert rows["W_0.50H_mm"]["within_scatter"] is False
    assert rows["shear_loop_s"]["speed_up"] == pytest.approx(2.0)
    assert rows["c_Pa"]["within_scatter"] != rows["c_Pa"]["within_scatter"]  # NaN: no yardstick


def test_paired_series_judged_with_welchs_degrees_of_freedom():
    """bench/same_physics.py, 3 seeds in both series: the mean paired difference over its standard
    error; with equal variances, Welch's degrees of freedom are 2 (n - 1) = 4."""
    import same_physics
    ref = {s: {"mu_m": m, "shear_loop_s": 200.0} for s, m in zip((1, 2, 3), (0.0, 1.0, 2.0))}
    cand = {s: {"mu_m": m, "shear_loop_s": 100.0} for s, m in zip((1, 2, 3), (1.0, 2.0, 3.0))}
    rows = {r["observable"]: r for r in same_physics.compare_paired("dry", ref, cand, [1, 2, 3])}
    z = 1.0 / np.sqrt(2.0 / 3.0)
    assert rows["mu_m"]["z"] == pytest.approx(z)
    assert rows["mu_m"]["p_chance"] == pytest.approx(2 * stats.t.sf(z, 4))
    assert rows["mu_m"]["within_scatter"] is True  # |1.0| <= the reference's sigma of 1.0
    assert rows["shear_loop_s"]["speed_up"] == pytest.approx(2.0)


def test_a_series_scatter_with_the_uncertainty_of_its_sigma():
    """bench/seed_scatter.py: each seed's value, sigma over the seeds, its 95% interval (with 3
    seeds 0.52 to 6.28 times sigma: chi-square with 2 degrees of freedom) and the sigma of the
    first K seeds; a single seed is refused."""
    import seed_scatter
    runs = [(s, {"mu_m": m, "shear_loop_s": 10.0}) for s, m in zip((11, 22, 33, 44), (0.10, 0.12, 0.14, 0.30))]
    row = seed_scatter.scatter_table(runs, "dry", first=3).set_index("observable").loc["mu_m"]
    assert row["seeds"] == 4 and row["s44"] == 0.30
    assert row["sigma"] == pytest.approx(np.std([0.10, 0.12, 0.14, 0.30], ddof=1))
    assert row["sigma_first3"] == pytest.approx(0.02)
    low, high = seed_scatter.sigma_interval(1.0, 3)
    assert low == pytest.approx(0.5207, abs=1e-4) and high == pytest.approx(6.285, abs=1e-3)
    assert row["sigma_95_low"] < row["sigma"] < row["sigma_95_high"]
    with pytest.raises(ValueError, match="2 or more"):
        seed_scatter.scatter_table(runs[:1], "dry")


def test_series_of_other_seeds_pooled_into_one_yardstick(tmp_path):
    """bench/same_physics.py load_runs: comma-separated series are pooled, seeds in order; a seed
    in two of them is refused (it would count one realization twice)."""
    import same_physics

    def run(series, seed):
        here = tmp_path / series / "runs" / "willett_42nl_s{}".format(seed)
        here.mkdir(parents=True)
        (here / "summary.json").write_text(json.dumps({"case": "willett_42nl", "seed": seed}))
        (here / "fields.csv").write_text("r,z\n0,0\n")
        (here / "contacts_sample.csv").write_text("f\n0\n")

    run("old", 30), run("old", 10), run("new", 20)
    pooled = same_physics.load_runs("{},{}".format(tmp_path / "old", tmp_path / "new"))
    assert [summary["seed"] for summary, _, _ in pooled["willett_42nl"]] == [10, 20, 30]
    run("again", 20)
    with pytest.raises(ValueError, match="a seed in two"):
        same_physics.load_runs("{},{}".format(tmp_path / "new", tmp_path / "again"))


def test_the_chance_of_the_largest_difference_among_several():
    """bench/same_physics.py: a |z| of 3.42 by a 3-seed yardstick happens by chance about one time
    in 13 (t, 2 degrees of freedom), and the smallest p of K observables is that small in
    1 - (1 - p)^K of changes; without a known seed count, no chance is claimed."""
    import same_physics
    p = same_physics.chance(-3.42, 2)
    assert p == pytest.approx(1.0 - 3.42 / np.sqrt(3.42 ** 2 + 2.0))
    assert 0.07 < p < 0.08
    assert same_physics.chance(3.42, None) != same_physics.chance(3.42, None)  # NaN
    physics = pd.DataFrame(dict(observable=["mu_m", "R_c_0.75H_mm", "W_0.75H_mm"], p_chance=[0.5, p, 0.9]))
    line = same_physics.family_chance(physics)
    assert "R_c_0.75H_mm" in line and "{:.2f}".format(1.0 - (1.0 - p) ** 3) in line
    assert "not known" in same_physics.family_chance(physics.assign(p_chance=np.nan))


def loop_line(seconds, steps, atoms, finish="Tue Dec 15 10:30:17 2026"):
    return "Loop time of {} on 2 procs for {} steps with {} atoms, finish time {}\n".format(
        seconds, steps, atoms, finish)


def dry_paper_run(tmp_path, t_shear):
    """The output and work directories of a dry paper-scene run of bench/paper.py, with its
    run_info.json."""
    out = tmp_path / "runs" / "paper" / "dry_s15485863"
    work = tmp_path / "runs" / "paper" / "dry_s15485863_work"
    out.mkdir(parents=True)
    work.mkdir()
    (out / "run_info.json").write_text(json.dumps({"model": "dry", "dt": 1e-5, "t_shear": t_shear, "density": 2000,
                                                   "r_min": 0.733e-3, "kn": 100, "gamma_n": 2e-3}))
    return out, work


def test_paper_cost_from_the_logs_of_a_resumed_run(tmp_path):
    """bench/paper_cost.py on a run made here: a first attempt that filled (two loops) and ran one
    shear part, a second that ran another; the fill is the first attempt's loops before the
    shear, the parts' rates are grain-steps over seconds, and the floor is the planned steps at
    the stock loop's rate."""
    import paper_cost
    out, work = dry_paper_run(tmp_path, 2.0)
    (work / "log.attempt0").write_text("in.splitbottom: filling 1000 grains\n" + loop_line(60, 3000, 1000)
                                       + loop_line(120, 3000, 1000) + "in.splitbottom: shearing\n"
                                       + loop_line(100, 100000, 1000))
    (work / "log.liggghts").write_text("in.splitbottom: shearing\n" + loop_line(50, 100000, 1000))
    speed = tmp_path / "shear_speed.csv"
    speed.write_text("round,where,build,model,nprocs,seconds,steps,grains,grain_steps_per_s\n"
                     "0,stock loop,stock binary,dry,2,1,1,1,4e6\n0,stock loop,ours,dry,2,1,1,1,5e6\n"
                     "0,stock loop,stock binary,dry,1,1,1,1,2e6\n")
    paper_cost.main(["--runs", str(tmp_path / "runs"), "--shear-speed", str(speed), "--out", str(tmp_path)])
    row = pd.read_csv(tmp_path / "paper_cost.csv").iloc[0]
    assert row["fill_min"] == pytest.approx(3.0) and row["fill_steps"] == 6000
    assert row["parts"] == 2 and row["steps_done"] == 200000 and row["shear_steps_planned"] == 200000
    assert row["part_rate_min"] == pytest.approx(1e6) and row["part_rate_max"] == pytest.approx(2e6)
    assert row["shear_min_at_fastest"] == pytest.approx(2e8 / 2e6 / 60, rel=1e-3)
    assert row["floor_stock_loop_min"] == pytest.approx(2e8 / 4e6 / 60, rel=1e-3)
    assert row["floor_our_build_loop_min"] == pytest.approx(2e8 / 5e6 / 60, rel=1e-3)
    assert (tmp_path / "paper_cost.png").stat().st_size > 5000
    assert row["end_to_end_min_at_fastest"] == pytest.approx(3.0 + 2e8 / 2e6 / 60, rel=1e-3)


def test_paper_cost_takes_the_filling_of_a_log_made_apart(tmp_path):
    """A run that reused a packing gets the filling of --fill-log when their steps are the same,
    and not when they differ."""
    import paper_cost
    for name, dt in (("dry_s15485863", 1e-5), ("willett_42nl_s15485863", 2e-5)):
        out = tmp_path / "runs" / "paper" / name
        (out.parent / (name + "_work")).mkdir(parents=True)
        out.mkdir()
        (out / "run_info.json").write_text(json.dumps({"model": name.split("_s")[0], "dt": dt, "t_shear": 1.0,
                                                       "density": 2000, "r_min": 0.733e-3, "kn": 100, "gamma_n": 2e-3}))
        (out.parent / (name + "_work") / "log.liggghts").write_text(
            "in.splitbottom: shearing\n" + loop_line(100, 100000, 1000))
    fill = tmp_path / "fill.log"
    fill.write_text("timestep 1e-05\nin.splitbottom: filling 1000 grains\n" + loop_line(120, 5000, 1000)
                    + "in.splitbottom: shearing\n" + loop_line(1, 200, 1000))
    speed = tmp_path / "shear_speed.csv"
    speed.write_text("round,where,build,model,nprocs,seconds,steps,grains,grain_steps_per_s\n"
                     "0,stock loop,stock binary,dry,2,1,1,1,4e6\n0,stock loop,ours,dry,2,1,1,1,5e6\n")
    paper_cost.main(["--runs", str(tmp_path / "runs"), "--fill-log", str(fill), "--shear-speed", str(speed),
                     "--out", str(tmp_path)])
    table = pd.read_csv(tmp_path / "paper_cost.csv").set_index("model")
    assert table.loc["dry", "fill_min"] == pytest.approx(2.0) and table.loc["dry", "fill_from"] == str(fill)
    assert np.isnan(table.loc["willett_42nl", "fill_min"])
    # With --pause-log the filling made apart has its pauses left out too (30 s of its 120 s loop).
    t0 = 1.8e9
    fill.write_text("timestep 1e-05\nin.splitbottom: filling 1000 grains\n"
                    + loop_line(120, 5000, 1000, time.strftime("%a %b %d %H:%M:%S %Y", time.localtime(t0 + 120))))
    pauses = tmp_path / "pauses.log"
    pauses.write_text("{} stop\n{} cont\n".format(t0 + 50, t0 + 80))
    paper_cost.main(["--runs", str(tmp_path / "runs"), "--fill-log", str(fill), "--shear-speed", str(speed),
                     "--out", str(tmp_path), "--pause-log", str(pauses)])
    table = pd.read_csv(tmp_path / "paper_cost.csv").set_index("model")
    assert table.loc["dry", "fill_min"] == pytest.approx(1.5)


def test_paper_cost_leaves_the_pauses_out(tmp_path):
    """--pause-log: a run stopped for 30 s in a fill loop and 40 s in its shear part (the log of
    bench/pause_runs.py) has those seconds left out of the loops, and of its wall time; a pause
    outside every loop changes no loop."""
    import paper_cost

    def finish(epoch):
        return time.strftime("%a %b %d %H:%M:%S %Y", time.localtime(epoch))

    def line(seconds, steps, end):
        return loop_line(seconds, steps, 1000, finish(end))
    t0 = 1.8e9
    out, work = dry_paper_run(tmp_path, 1.0)
    # Fill loops [t0, t0+60], [t0+60, t0+120]; shear part [t0+200, t0+300].
    (work / "log.liggghts").write_text("in.splitbottom: filling 1000 grains\n" + line(60, 3000, t0 + 60)
                                       + line(60, 3000, t0 + 120) + "in.splitbottom: shearing\n"
                                       + line(100, 100000, t0 + 300))
    (work / "attempts.json").write_text(json.dumps([{"start": t0, "wall_s": 310.0}]))
    pauses = tmp_path / "pauses.log"
    pauses.write_text("{} stop\n{} cont\n{} stop\n{} cont\n{} stop\n{} cont\n".format(
        t0 + 80, t0 + 110, t0 + 150, t0 + 160, t0 + 250, t0 + 290))
    speed = tmp_path / "shear_speed.csv"
    speed.write_text("round,where,build,model,nprocs,seconds,steps,grains,grain_steps_per_s\n"
                     "0,stock loop,stock binary,dry,2,1,1,1,4e6\n0,stock loop,ours,dry,2,1,1,1,5e6\n")
    paper_cost.main(["--runs", str(tmp_path / "runs"), "--shear-speed", str(speed), "--out", str(tmp_path),
                     "--pause-log", str(pauses)])
    row = pd.read_csv(tmp_path / "paper_cost.csv").iloc[0]
    assert row["fill_min"] == pytest.approx(90 / 60)
    assert row["part_rate_max"] == pytest.approx(1e8 / 60, rel=1e-3)
    assert row["wall_min"] == pytest.approx((310 - 30 - 10 - 40) / 60, rel=1e-3)
    paper_cost.main(["--runs", str(tmp_path / "runs"), "--shear-speed", str(speed), "--out", str(tmp_path)])
    row = pd.read_csv(tmp_path / "paper_cost.csv").iloc[0]
    assert row["fill_min"] == pytest.approx(2.0) and row["wall_min"] == pytest.approx(310 / 60, rel=1e-3)


def test_pause_runs_stops_a_process_and_logs_when(tmp_path):
    """bench/pause_runs.py stop/cont: the process is stopped, then runs again, and the log reads
    as one pause; benchmeta.paused with a log says the same."""
    import subprocess
    import benchmeta
    import pause_runs
    marker = "sleep 27.1828"
    proc = subprocess.Popen(marker.split())
    log = tmp_path / "pauses.log"
    try:
        pause_runs.main(["stop", marker, "--log", str(log)])
        for _ in range(100):
            if open("/proc/{}/stat".format(proc.pid)).read().split(")")[1].split()[0] == "T":
                break
            time.sleep(0.01)
        assert open("/proc/{}/stat".format(proc.pid)).read().split(")")[1].split()[0] == "T"
        pause_runs.main(["cont", marker, "--log", str(log)])
        with benchmeta.paused(marker, str(log)):
            pass
        pauses = splitbottom_runs.read_pause_log(str(log))
        assert len(pauses) == 2 and all(0 <= b - a < 60 for a, b in pauses)
    finally:
        proc.kill()
        proc.wait()
    with pytest.raises(SystemExit):
        pause_runs.main(["stop", "no such process 3.14159", "--log", str(log)])


def test_rank_scaling_ratios_per_round():
    """bench/rank_scaling.py: the speed-up is the 2-rank rate over the 1-rank rate of the same case
    and round; a model's cost over dry is dry's rate over the model's on the same ranks."""
    import rank_scaling
    frame = pd.DataFrame([(0, "dry", 1, 3e6), (0, "dry", 2, 5.4e6), (0, "willett_42nl", 1, 2.5e6),
                          (0, "willett_42nl", 2, 4e6), (1, "dry", 1, 2.9e6), (1, "dry", 2, 5e6)],
                         columns=["round", "case", "nprocs", "grain_steps_per_s"])
    table = rank_scaling.ratios(frame).set_index(["round", "case"])
    assert table.loc[(0, "dry"), "speed_up_1_to_2"] == pytest.approx(1.8)
    assert table.loc[(0, "willett_42nl"), "speed_up_1_to_2"] == pytest.approx(1.6)
    assert table.loc[(0, "willett_42nl"), "cost_over_dry_1_rank"] == pytest.approx(1.2)
    assert table.loc[(0, "willett_42nl"), "cost_over_dry_2_rank"] == pytest.approx(1.35)
    assert table.loc[(1, "dry"), "cost_over_dry_2_rank"] == pytest.approx(1.0)
    assert len(table) == 3


def test_paused_stops_a_process_for_the_block_only():
    """benchmeta.paused: the matching process is stopped (state T) inside the block and runs again
    after it, also when the block raises."""
    import subprocess
    import benchmeta
    marker = "sleep 31.4159"
    proc = subprocess.Popen(marker.split())
    try:
        def state(wanted):
            """The process's state once it is one of `wanted` (signals take a moment), or the last."""
            for _ in range(100):
                now = open("/proc/{}/stat".format(proc.pid)).read().split(")")[1].split()[0]
                if now in wanted:
                    break
                time.sleep(0.01)
            return now
        with pytest.raises(ValueError):
            with benchmeta.paused(marker) as stopped:
                assert stopped == [proc.pid]
                assert state("T") == "T"
                raise ValueError
        assert state("RS") in "RS"
        with benchmeta.paused(None) as stopped:
            assert stopped == []
    finally:
        proc.kill()
        proc.wait()


def test_listed_pairs_of_a_row_of_grains():
    """bench/listed_pairs.py on grains of 1 mm in a row, gaps -0.01, 0.3 and 0.7 mm (rupture
    distance 0.422 mm at 42 nl and 20 degrees, skin 0.2 mm, factor 1.3: listed out to 0.8 mm), and
    two glued grains that touch (excluded, as the deck's neigh_modify does)."""
    import listed_pairs
    from postproc import cohesion_laws
    assert cohesion_laws.willett_rupture_distance(1e-3, 42e-12, 20) == pytest.approx(0.4224e-3, rel=1e-3)
    xs = [0.0, 1.99e-3, 4.29e-3, 6.99e-3]
    x = np.array([[v, 0.0, 0.0] for v in xs] + [[0.0, 0.05, 0.0], [1.99e-3, 0.05, 0.0]])
    types = np.array([1, 1, 1, 1, 2, 2])
    counts = listed_pairs.pair_counts(x, np.full(6, 1e-3), types, 0.2e-3, 1.3, 42e-12, 20)
    assert counts == {"grains": 6, "touching": 1, "within_rupture_distance": 2, "listed_dry": 1,
                      "listed_willett_factor": 3, "listed_own_cutoff": 2}
    text = ("neighbor 0.00022004999999999998194 bin\ncohesion willett/capillary (pair style): contact distance "
            "factor 1.30117 for rupture distance 0.000426491 m between grains of types 1 and 1\n")
    assert listed_pairs.log_settings(text) == pytest.approx((0.00022005, 1.30117, 0.000426491))


def test_listed_pairs_of_a_run_directory(tmp_path):
    """bench/listed_pairs.py RUN: the last particle dump of the run (by step), V_b and theta from its
    run_info.json, skin and factor from RUN_work/log.liggghts; one row per run."""
    import listed_pairs
    run = tmp_path / "paper" / "willett_42nl_s1"
    (tmp_path / "paper" / "willett_42nl_s1_work").mkdir(parents=True)
    run.mkdir()
    (run / "run_info.json").write_text(json.dumps({"model_params": {"V_b": 42e-12, "gamma": 0.02, "theta_deg": 20}}))
    (tmp_path / "paper" / "willett_42nl_s1_work" / "log.liggghts").write_text(
        "neighbor 0.0002 bin\ncohesion willett/capillary (pair style): contact distance factor 1.3 for rupture "
        "distance 0.0004 m between grains of types 1 and 1\n")
    for step, gap in ((900, 0.3e-3), (10000, 0.7e-3)):  # the later dump is the one counted
        atoms = "".join("{} 1 {} 0 0 0 0 0 0 0 0 0.001 1e-5\n".format(k + 1, x) for k, x in enumerate((-2e-3, 0.0, 2e-3 + gap)))
        (run / "particles.{}.dump".format(step)).write_text(
            "ITEM: TIMESTEP\n{}\nITEM: NUMBER OF ATOMS\n3\nITEM: BOX BOUNDS ff ff ff\n-1 1\n-1 1\n-1 1\n"
            "ITEM: ATOMS id type x y z vx vy vz omegax omegay omegaz radius mass\n{}".format(step, atoms))
    listed_pairs.main([str(run), "--name", "pairs", "--out", str(tmp_path)])
    row = pd.read_csv(tmp_path / "pairs.csv").iloc[0]
    assert row["dump"] == "particles.10000.dump" and row["V_b_nl"] == pytest.approx(42)
    # the first two grains just touch (gap 0), the third is 0.7 mm off: listed by the factor only
    assert (row["listed_willett_factor"], row["listed_own_cutoff"], row["listed_dry"]) == (2, 1, 1)
    assert row["listed_willett_factor_over_dry"] == pytest.approx(2.0)


ANNOTATED = """--------------------------------------------------------------------------------
3,000 (100.0%)  PROGRAM TOTALS
--------------------------------------------------------------------------------
Ir                      file:function
--------------------------------------------------------------------------------
1,000 (33.33%)  ???:LIGGGHTS::PairStyles::Granular<X>::compute_force(LAMMPS_NS::PairGran*, int, int, int) [/b/liggghts]
  700 (23.33%)  ???:LIGGGHTS::ContactModels::TangentialModel<2>::surfacesIntersect(A const&) [/b/liggghts]
  300 (10.00%)  ???:wetgran::ReachGuard::check(LAMMPS_NS::LAMMPS*, char const*) [/b/liggghts]
  500 (16.67%)  ./stdio-common/./stdio-common/printf_fp.c:__printf_fp_l [/usr/lib/x86_64-linux-gnu/libc.so.6]
  400 (13.33%)  ???:LAMMPS_NS::FixNVESphere::initial_integrate(int) [/usr/lib/x86_64-linux-gnu/libliggghts.so.3.8.0]
  100 ( 3.33%)  ???:0x0000000000012345 [/usr/lib/x86_64-linux-gnu/ld-linux-x86-64.so.2]
"""


def test_work_count_groups_callgrind_counts():
    """bench/work_count.py: callgrind_annotate's counts by what they are for; this package's model
    helpers count with the models, the dump's formatting apart, the totals line not at all."""
    import work_count
    totals = work_count.group_counts(ANNOTATED)
    assert totals["pair: loop (Granular::compute_force)"] == 1000
    assert totals["pair: contact models"] == 1000
    assert totals[work_count.OUTPUT] == 500
    assert totals["integration, gravity, glued grains (fix move)"] == 400
    assert totals["kernel, other"] == 100 and sum(totals.values()) == 3000


def test_series_throughput_ratios_per_round():
    """bench/series_throughput.py: a layout's throughput is the sum over its runs going at once."""
    import series_throughput
    frame = pd.DataFrame([(0, "one_run_2_ranks", 0, 4e6), (0, "two_runs_1_rank", 0, 2.2e6),
                          (0, "two_runs_1_rank", 1, 2.2e6), (0, "one_run_1_rank", 0, 2e6)],
                         columns=["round", "layout", "run", "grain_steps_per_s"])
    row = series_throughput.ratios(frame).iloc[0]
    assert row["two_runs_1_rank_over_one_run_2_ranks"] == pytest.approx(1.1)
    assert row["speed_up_1_to_2_ranks"] == pytest.approx(2.0)
    assert row["each_of_two_runs_over_alone"] == pytest.approx(1.1)


def test_a_series_mean_against_one_reference_run():
    """bench/same_physics.py, one reference seed against three: the candidate's mean, its own
    scatter as the yardstick, z over sigma sqrt(1 + 1/3)."""
    import same_physics
    ref = {"W_0.50H_mm": 12.0, "shear_loop_s": 300.0}
    cands = [{"W_0.50H_mm": w, "shear_loop_s": 150.0} for w in (10.0, 11.0, 12.0)]
    rows = {r["observable"]: r for r in same_physics.compare_mean_to_one("dry", ref, cands)}
    assert rows["W_0.50H_mm"]["candidate_mean"] == pytest.approx(11.0)
    assert rows["W_0.50H_mm"]["seed_scatter"] == pytest.approx(1.0)
    z = -1.0 / np.sqrt(4 / 3)
    assert rows["W_0.50H_mm"]["z"] == pytest.approx(z)
    assert rows["W_0.50H_mm"]["p_chance"] == pytest.approx(1.0 - abs(z) / np.sqrt(z * z + 2.0))
    assert rows["W_0.50H_mm"]["within_scatter"] is True
    assert rows["shear_loop_s"]["speed_up"] == pytest.approx(2.0)


def test_a_run_takes_the_deck_of_its_inputs_and_build_cost_checks_them(tmp_path, monkeypatch, capsys):
    """splitbottom_runs.run runs the in.splitbottom of `here` (default this checkout's inputs/),
    so that build_cost --inputs-a/--inputs-b can time one deck against another; a directory
    without a deck is refused before anything runs."""
    import build_cost
    decks = []

    class Done:
        stdout = "Loop time of 1.5 on 2 procs for 100 steps with 10 atoms\n"

    def run_deck(liggghts, deck, variables, work, nprocs=1, on_line=None):
        decks.append((deck, variables["here"]))
        return Done()
    monkeypatch.setattr(splitbottom_runs.run_cases, "run_deck", run_deck)
    splitbottom_runs.run("liggghts", str(tmp_path), {"scene": "tiny"})
    splitbottom_runs.run("liggghts", str(tmp_path), {"here": "/elsewhere/inputs"})
    assert decks == [(splitbottom_runs.DECK, splitbottom_runs.INPUTS),
                     ("/elsewhere/inputs/in.splitbottom", "/elsewhere/inputs")]
    exe = tmp_path / "liggghts"
    exe.write_text("#!/bin/sh\n")
    exe.chmod(0o755)
    packing = tmp_path / "p.data"
    packing.write_text("")
    with pytest.raises(SystemExit):
        build_cost.main(["--a", str(exe), "--b", str(exe), "--packing", str(packing),
                         "--inputs-a", str(tmp_path)])
    assert "no in.splitbottom in {}".format(tmp_path) in capsys.readouterr().err


def test_perf_phases_names_a_function_through_its_template_arguments():
    name = ("Wetgran::FusedLinearPair<(anonymous namespace)::Access<(anonymous namespace)::Variant<42>, "
            "Wetgran::LibraryAccess::WillettModelCohesion> >::gatherContact(Wetgran::PassGrain const&, int)")
    assert perf_phases.short_name(name) == "gatherContact"
    assert perf_phases.short_name("void Wetgran::WillettLanes::contacts<true, false>(Wetgran::ContactBlock&, "
                                  "double) const") == "contacts"


def test_perf_phases_gives_a_sample_to_its_innermost_named_function(tmp_path):
    source = tmp_path / "fused_linear_pair.h"
    source.write_text("a\nb\n    const int nPairs = sweep ? nKept : jnum;\nc\n")
    inlined = [("Wetgran::PairGeometry<128>::putPair(int)", str(source), 70),
               ("Wetgran::FusedLinearPair<X>::gatherGapPair(int)", str(source), 600),
               ("Wetgran::FusedLinearPair<X>::pairsOf(int)", str(source), 9)]
    assert perf_phases.phase_of(inlined) == "gather a pair on the gap"
    assert perf_phases.phase_of([("Wetgran::FusedLinearPair<X>::pairsOf(int)", str(source), 2)]) == "walk: sweep"
    assert perf_phases.phase_of([("Wetgran::FusedLinearPair<X>::pairsOf(int)", str(source), 4)]) == \
        "walk: the pairs loop"
    assert perf_phases.phase_of([("std::sqrt(double)", "/usr/include/cmath", 1)]) == "other code of the loop"


# A cachegrind.out file as valgrind 3.19 writes it: per file (fl=) and function (fn=), per source
# line its counts in the order of `events:` (a row may stop early: the rest are 0), then the summary.
CACHEGRIND_OUT = """desc: LL cache: 1048576 B, 64 B, 8-way associative
cmd: liggghts -in in.splitbottom
events: Ir I1mr ILmr Dr D1mr DLmr Dw D1mw DLmw Bc Bcm Bi Bim
fl=/w/src-plugin/fused/fused_linear_pair.h
fn=Wetgran::FusedLinearPair<A>::fusedPass(LAMMPS_NS::PairGran*, int, int)
586 10 0 0 4 2 1 0 0 0 0 0 0 0
586 5 0 0 1 1 1
600 7 0 0 2 0 0 1 1 0 3 1 0 0
fl=/w/src-plugin/willett_bridge_force.h
fn=LIGGGHTS::ContactModels::CohesionModel<42>::surfacesClose(SurfacesCloseData&, ForceData&, ForceData&)
12 20 0 0 5 1 0 0 0 0 2 1 0 0
fn=LIGGGHTS::ContactModels::CohesionModel<42>::connectToProperties(PropertyRegistry&)
30 100 0 0 50 9 0 0 0 0 0 0 0 0
fl=???
fn=LAMMPS_NS::FixMove::initial_integrate(int)
0 40 0 0 10 1 0 5 0 0 2 0 0 0
summary: 182 1 1 6 72 13 3 6 1 0 7 2 0 0
"""


def test_cache_sim_sums_the_loop_and_its_lines_and_leaves_the_rest():
    whole, loop, lines = cache_sim.read_cachegrind(CACHEGRIND_OUT)
    assert whole["Ir"] == 182 and whole["DLmr"] == 13 and whole["Bcm"] == 7
    # the fused loop's three rows and the model's per-pair call; not its set-up, not FixMove
    assert loop["Ir"] == 10 + 5 + 7 + 20 and loop["D1mr"] == 2 + 1 + 0 + 1 and loop["DLmr"] == 1 + 1
    assert loop["D1mw"] == 1 and loop["Bcm"] == 1 + 1
    key = ("/w/src-plugin/fused/fused_linear_pair.h", 586)
    assert set(lines) == {key, ("/w/src-plugin/fused/fused_linear_pair.h", 600)}  # only the loop's own files
    assert lines[key]["Ir"] == 15 and lines[key]["D1mr"] == 3 and lines[key]["DLmr"] == 2 and lines[key]["Dw"] == 0
    assert cache_sim.in_loop("/w/src-plugin/fused/contact_block.h", "anything")
    assert not cache_sim.in_loop("???", "LIGGGHTS::ContactModels::CohesionModel<42>::registerSettings(Settings&)")


def test_tried_table_takes_medians_fastest_runs_and_all_rounds_dumps(tmp_path):
    pd.DataFrame(dict(round=[0, 1, 2], nprocs=2, dry_speed_up_b_over_a=[0.9, 1.0, 1.3],
                      willett_speed_up_b_over_a=[0.8, 0.95, 0.9], same_last_dumps=[True, False, True])
                 ).to_csv(tmp_path / "t_ratios.csv", index=False)
    pd.DataFrame(dict(nprocs=2, model=["dry", "willett"], a=[10.0, 13.0], b=[9.0, 14.0],
                      speed_up_b_over_a=[10 / 9, 13 / 14], runs=3)).to_csv(tmp_path / "t_fastest.csv", index=False)
    row = tried_table.trial_row(str(tmp_path), "t", "a change")
    assert row["rounds"] == 3 and row["dry_median"] == 1.0 and row["willett_median"] == 0.9
    assert row["dry_fastest"] == pytest.approx(10 / 9) and row["willett_fastest"] == pytest.approx(13 / 14)
    assert row["same_last_dumps"] is False  # one round's dumps differed


def test_paper_cost_gives_a_run_its_seeds_filling_from_the_run_that_made_it():
    import paper_cost
    made = dict(run="e2e/paper/dry_s179424673", dt_us=16.19, fill_from="this run", fill_min=2.8, fill_steps=37000)
    reused = dict(run="e2e/paper/willett_42nl_s179424673", dt_us=16.19, fill_from="", fill_min=float("nan"),
                  fill_steps=float("nan"))
    other_seed = dict(run="e2e/paper/willett_42nl_s15485863", dt_us=16.19, fill_from="", fill_min=float("nan"),
                      fill_steps=float("nan"))
    other_series = dict(run="quarters/paper/willett_42nl_s179424673", dt_us=16.19, fill_from="",
                        fill_min=float("nan"), fill_steps=float("nan"))
    paper_cost.share_fills([made, reused, other_seed, other_series])
    assert reused["fill_min"] == 2.8 and reused["fill_from"] == "e2e/paper/dry_s179424673"
    assert other_seed["fill_from"] == "" and other_series["fill_from"] == ""


def test_recorded_one_seed_differences_judged_anew(tmp_path, monkeypatch):
    """bench/same_physics.py --rejudge: the differences of an earlier one-seed result, judged by
    a new yardstick's scatter as compare_one_seed judges them; wall times keep their speed-up;
    rows of other cases and of several seeds are left out."""
    import same_physics
    recorded = tmp_path / "earlier.csv"
    pd.DataFrame([
        dict(change="x", case="willett_42nl", observable="mu_m", seeds=1, reference_mean=0.145,
             candidate_mean=0.138, mean_difference=-0.007, speed_up=np.nan),
        dict(change="x", case="willett_42nl", observable="shear_loop_s", seeds=1, reference_mean=200.0,
             candidate_mean=100.0, mean_difference=np.nan, speed_up=2.0),
        dict(change="x", case="dry", observable="mu_m", seeds=1, reference_mean=0.14,
             candidate_mean=0.15, mean_difference=0.01, speed_up=np.nan),
        dict(change="x", case="willett_42nl", observable="c_Pa", seeds=3, reference_mean=6.0,
             candidate_mean=7.0, mean_difference=1.0, speed_up=np.nan),
    ]).to_csv(recorded, index=False)
    monkeypatch.setattr(same_physics, "yardstick", lambda series, case: ({"mu_m": 0.004}, 6))
    table = same_physics.rejudge(str(recorded), "yardstick", ["willett_42nl"]).set_index("observable")
    assert list(table.index) == ["mu_m", "shear_loop_s"]
    assert table.loc["mu_m", "z"] == pytest.approx(-0.007 / (np.sqrt(2) * 0.004))
    assert table.loc["mu_m", "yardstick_seeds"] == 6
    assert table.loc["mu_m", "p_chance"] == pytest.approx(2 * stats.t.sf(0.007 / (np.sqrt(2) * 0.004), 5))
    assert not table.loc["mu_m", "within_scatter"]
    assert table.loc["shear_loop_s", "speed_up"] == pytest.approx(2.0)


TIMING_LOG = """in.splitbottom: shearing
Loop time of 14.1 on 2 procs for 4272 steps with 37359 atoms, finish time Wed Dec 23 15:51:10 2026


Pair  time (%) = 9.8 (69.6)
Neigh time (%) = 0.3 (2.1)
Comm  time (%) = 0.65 (4.6)
Outpt time (%) = 0.02 (0.2)
Other time (%) = 3.3 (23.4)

Nlocal:    18679.5 ave 18696 max 18663 min
Nghost:    5367 ave 5388 max 5346 min
Neighs:    96487.5 ave 98202 max 94773 min
Neighbor list builds = 14
Dangerous builds = 0
Loop time of 2.1 on 2 procs for 618 steps with 37359 atoms, finish time Wed Dec 23 15:51:13 2026
Pair  time (%) = 1.3 (62.2)
"""


def test_step_breakdown_reads_the_timed_loop_and_shares_the_difference():
    """bench/step_breakdown.py: the timing table of the shear stage's first loop (not the
    output window's after it), and per category Willett over dry and its share of the
    difference in the loop's seconds."""
    import step_breakdown
    row = step_breakdown.timing_table("filling\nLoop time of 99 on 2 procs\nPair  time (%) = 50 (50)\n" + TIMING_LOG)
    assert row == dict(pair_s=9.8, neigh_s=0.3, comm_s=0.65, outpt_s=0.02, other_s=3.3, ghosts=5367.0,
                       listed_pairs=96487.5, builds=14)
    runs = pd.DataFrame([dict(model="dry", seconds=10.0, pair_s=7.0, neigh_s=0.3, comm_s=0.6, outpt_s=0.0,
                              other_s=2.1, builds=14, ghosts=4900.0, listed_pairs=108000.0),
                         dict(model="willett", seconds=13.0, pair_s=9.4, neigh_s=0.3, comm_s=0.6, outpt_s=0.0,
                              other_s=2.7, builds=14, ghosts=5400.0, listed_pairs=96000.0)])
    table = step_breakdown.summary(runs).set_index("quantity")
    assert table.loc["seconds", "willett_over_dry"] == pytest.approx(1.3)
    assert table.loc["pair_s", "share_of_difference"] == pytest.approx(0.8)
    assert table.loc["other_s", "share_of_difference"] == pytest.approx(0.2)
    assert table.loc["seconds", "share_of_difference"] == pytest.approx(1.0)


def test_inner_share_counts_reads_the_first_run_and_sets_the_thermo_columns(tmp_path):
    """bench/inner_share_counts.py: the fix's values on the timed run's last thermo line (not on
    the output run after it, which starts again at its last step), and a copy of the inputs
    whose shear stage prints them."""
    log = "\n".join([
        "    Step           Time            pct    Atoms         nc_sum        w_probe       bonded_l",
        "   60000              0       92.4    37359         223180      1.01         282635         193043         154621              2 ",
        "   64272    0.069161066       99.0    37359         223698      0.98         282744         192975         154817            117 ",
        "Loop time of 12.5 on 2 procs for 4272 steps with 37359 atoms",
        "   64272    0.069161066       99.0    37359         223334      0.98         282725         192975         154813              2 ",
        "   64890    0.079166108        100    37359         223283      1.00         282755         192947         154800             33 "])
    counts = inner_share_counts.first_loop_counts(log)
    assert counts == dict(listed_pairs=282744, kept_pairs=192975, inner_pairs=154817, inner_lists_made=117)
    copy = inner_share_counts.inputs_with_counts(str(tmp_path))
    shear = open(os.path.join(copy, "splitbottom", "shear.in")).read()
    assert 'variable model_thermo string "{}"'.format(inner_share_counts.COLUMNS) in shear


def _write_contact_dump(path, step, deltas):
    """A pair contact dump as the deck writes it (16 columns, delta the 13th)."""
    rows = ["0 0 0 0 0 0 {} {} 0 0 0 0 {} 0 0 0".format(k + 1, k + 2, d) for k, d in enumerate(deltas)]
    path.write_text("ITEM: TIMESTEP\n{}\nITEM: NUMBER OF ENTRIES\n{}\nITEM: BOX BOUNDS ff ff ff\n0 1\n0 1\n0 1\n"
                    "ITEM: ENTRIES {}\n{}\n".format(step, len(deltas), " ".join("c_pgl[{}]".format(k) for k in
                                                                                    range(1, 17)), "\n".join(rows)))


def _write_pair_work_run(run, loops, counts):
    """A bench/paper.py run directory: run_info.json, a contact dump per (step, deltas) and a
    log of the shear stage whose parts took `loops` [(seconds, pair seconds, steps)]."""
    run.mkdir()
    import pair_work
    (run / "run_info.json").write_text(json.dumps({"contact_columns": pair_work.PAIR_COLUMNS,
                                                   "wall_contact_columns": ["a"]}))
    for step, deltas in counts:
        _write_contact_dump(run / "contacts.{}.dump".format(step), step, deltas)
    work = run.parent / (run.name + "_work")
    work.mkdir()
    log = "filling\nin.splitbottom: shearing 1.0 s\n"
    for seconds, pair, steps in loops:
        log += ("Loop time of {} on 2 procs for {} steps with 10 atoms\n\nPair  time (%) = {} (50)\n"
                .format(seconds, steps, pair))
    (work / "log.liggghts").write_text(log)


def test_pair_work_counts_each_parts_pairs_and_gives_the_cost_per_interacting_pair(tmp_path):
    """Each shear part's dumps (first < step <= last) give its touching pairs (delta > 0) and
    bridges on the gap (delta <= 0); B over A per grain-step and per interacting pair."""
    import pair_work
    _write_pair_work_run(tmp_path / "dry", [(10.0, 8.0, 100), (10.0, 8.0, 100)],
                         [(100, [1e-6, 2e-6]), (200, [1e-6, 1e-6])])
    _write_pair_work_run(tmp_path / "wet", [(15.0, 12.0, 100), (12.0, 9.0, 100)],
                         [(100, [1e-6, 2e-6, -1e-5]), (150, [1e-6, 1e-6, 1e-6, -1e-5]), (200, [1e-6, 1e-6, 0.0])])
    dry = pair_work.part_table(str(tmp_path / "dry"), "a")
    wet = pair_work.part_table(str(tmp_path / "wet"), "b")
    assert list(wet["first_step"]) == [0, 100] and list(wet["dumps"]) == [1, 2]
    assert list(wet["touching"]) == [2.0, 2.5] and list(wet["gap"]) == [1.0, 1.0]
    assert wet["loop_ns_per_pair_step"][1] == pytest.approx(1e9 * 12.0 / (100 * 3.5))
    table = pair_work.ratios(dry, wet)
    assert list(table["loop_b_over_a"]) == pytest.approx([1.5, 1.2])
    assert list(table["interacting_b_over_a"]) == pytest.approx([1.5, 1.75])
    assert list(table["loop_per_pair_b_over_a"]) == pytest.approx([1.0, 1.2 / 1.75])
    assert list(table["pair_per_pair_b_over_a"]) == pytest.approx([1.5 / 1.5, 9.0 / 8.0 / 1.75])
    assert pair_work.last_counts(str(tmp_path / "wet")) == (2, 1)
    assert np.isnan(pair_work.last_counts(str(tmp_path))[0])


def test_build_cost_gives_willett_over_dry_per_interacting_pair():
    import build_cost
    rows = []
    for build, dry_s, wet_s in (("a", 10.0, 13.0), ("b", 10.0, 12.0)):
        rows.append(dict(round=0, nprocs=2, build=build, model="dry", seconds=dry_s, touching_pairs=100,
                         gap_pairs=0, same_last_dump_as_a=True))
        rows.append(dict(round=0, nprocs=2, build=build, model="willett", seconds=wet_s, touching_pairs=104,
                         gap_pairs=26, same_last_dump_as_a=True))
    table = build_cost.ratios(pd.DataFrame(rows))
    assert table["willett_over_dry_a"][0] == pytest.approx(1.3)
    assert table["willett_over_dry_per_pair_a"][0] == pytest.approx(1.0)
    assert table["willett_over_dry_per_pair_b"][0] == pytest.approx(1.2 / 1.3)
    assert table["willett_speed_up_b_over_a"][0] == pytest.approx(13.0 / 12.0)


def test_shear_speed_gives_willett_over_dry_per_interacting_pair(tmp_path):
    """shear_speed's ratios: Willett over dry per interacting pair, from the runs' pairs at
    their ends (a table without the pair columns, written before them, still gives the rest)."""
    rows = []
    for where, build, model in (("stock loop", "stock binary", "dry"), ("stock loop", "ours", "dry"),
                                ("stock loop", "ours", "willett"), ("deck", "ours", "dry"),
                                ("deck", "ours", "willett")):
        for nprocs in (1, 2):
            wet = model == "willett"
            rows.append(dict(round=0, where=where, build=build, model=model, nprocs=nprocs, seconds=1, steps=1,
                             grains=1, grain_steps_per_s=(4e6 if wet else 5e6) * nprocs,
                             touching_pairs=104 if wet else 100, gap_pairs=26 if wet else 0))
    pd.DataFrame(rows).to_csv(tmp_path / "x.csv", index=False)
    shear_speed.main(["--scene", "paper", "--from-csv", "--out", str(tmp_path), "--name", "x"])
    ratios = pd.read_csv(tmp_path / "x_ratios.csv").set_index("ratio")["median"]
    assert ratios["deck Willett 42 nl / deck dry, cost, 2 ranks (aim <= 1.15)"] == pytest.approx(1.25)
    assert ratios["deck Willett 42 nl / dry, interacting pairs, 2 rank(s)"] == pytest.approx(1.3)
    # (the ratios are written to 3 decimals)
    assert ratios["deck Willett 42 nl / dry, cost per interacting pair, 2 rank(s)"] == pytest.approx(1.25 / 1.3,
                                                                                                  abs=5e-4)
    assert ratios["stock loop Willett 42 nl / dry, cost per interacting pair, 1 rank(s)"] == pytest.approx(
        1.25 / 1.3, abs=5e-4)
    pd.DataFrame(rows).drop(columns=["touching_pairs", "gap_pairs"]).to_csv(tmp_path / "x.csv", index=False)
    shear_speed.main(["--scene", "paper", "--from-csv", "--out", str(tmp_path), "--name", "x"])
    ratios = pd.read_csv(tmp_path / "x_ratios.csv")["ratio"]
    assert not ratios.str.contains("per interacting pair").any() and len(ratios) == 9
