#!/usr/bin/env python3
"""The reference paper's series (WCPT7 2014), with LIGGGHTS' own cohesion models beside ours:
runs every case for every seed, coarse-grains each run, and writes the figures and the table.

    /usr/bin/python3 bench/paper.py --scene demo                 # the whole series, 3 seeds
    /usr/bin/python3 bench/paper.py --scene demo --background    # the same, detached; log in the results
    /usr/bin/python3 bench/paper.py --scene demo --cases dry,willett_42nl --seeds 1
    /usr/bin/python3 bench/paper.py --scene demo --report        # figures and table from what is done
    /usr/bin/python3 bench/paper.py --list                       # the cases and their mappings

Resumable: a run whose results are in RESULTS/<scene>/runs/<case>_s<seed>/ is not run again,
so an interrupted series goes on where it stopped when started again; a run cut short goes on
from its newest restart file (the paper scene writes one every 100,000 steps, --restart-every),
or from its start when it has none; each seed's settled packing is kept in RUNS and reused by
every case. A run's wall time is the sum over its attempts. Runs that span working sessions
belong outside the repository (`--runs /var/tmp/wetgran/paper`): a fresh clone has no runs/.
LIGGGHTS reads the deck's files as it goes (an include or a `jump SELF` reads on from where it
is): a long run is started from a checkout whose inputs/ stay as they are until it ends (a
`git worktree` of the commit), not from one that is being edited.
The dumps stay in RUNS (default runs/paper, not committed); what each run leaves in RESULTS
(summary.json, fields.csv, a sample of its contacts) is small and is what the report reads, so
the report can be regenerated without the dumps (RESULTS default: results/paper, committed).
Progress: every 10 minutes a line on the run under way (filling, or the shear's percentage and
ETA), one line per run with its wall time and headline numbers, and the series' ETA.
"""
import argparse
import concurrent.futures
import json
import os
import re
import shutil
import subprocess
import sys
import time

import numpy as np
import pandas as pd

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)
sys.path.insert(0, os.path.join(ROOT, "bench"))
from postproc import cli, liquid, report  # noqa: E402
import paper_report  # noqa: E402
import splitbottom_runs  # noqa: E402

# primes above 10000 (the 1, 10, 11, 12, 13 and 14 millionth) and none of the templates' seeds in
# fill.in (15485867 and the 2-9 millionth); a series takes the first --seeds of them
# (3 by default; more widen the seed-to-seed scatter that bench/same_physics.py judges by)
SEEDS = (15485863, 179424673, 198491317, 217645177, 236887691, 256203161)


class Case:
    def __init__(self, name, model, variables, family, mapping):
        self.name, self.model, self.variables, self.family, self.mapping = name, model, variables, family, mapping


# The paper's runs (ours) and LIGGGHTS' built-ins mapped to its 42 nl case. The mapping of each
# built-in is stated and argued in its model file (inputs/models/<model>.in).
CASES = [
    Case("dry", "dry", {}, "ours", "no cohesion: the reference (paper: mu_m = 0.14)"),
    Case("willett_4.2nl", "willett", {"Vb": 4.2e-12}, "ours", "Willett bridge, V_b = 4.2 nl"),
    Case("willett_20nl", "willett", {"Vb": 20e-12}, "ours", "Willett bridge, V_b = 20 nl"),
    Case("willett_42nl", "willett", {"Vb": 42e-12}, "ours", "Willett bridge, V_b = 42 nl"),
    Case("willett_130nl", "willett", {"Vb": 130e-12}, "ours", "Willett bridge, V_b = 130 nl"),
    Case("migration_42nl", "willett_migration", {"saturation": 0.034, "Vmax": 42e-12}, "ours",
         "liquid migration: films of saturation 0.034 (about one 42 nl bridge per contact), bridges up to "
         "42 nl that take their liquid from the films and give it back (models/willett_migration.in)"),
    Case("linear_irreversible", "linear_irreversible", {"f0": 0.0013, "kc": 50}, "ours",
         "f0 = 1.3 mN, k_c = 50 N/m: the adhesive energy of one unloading of a 42 nl bridge (paper)"),
    Case("sjkr", "sjkr", {}, "builtin", "equal adhesive stiffness: k_coh 2 pi R* = k_c = 50 N/m (models/sjkr.in)"),
    Case("easo", "easo", {}, "builtin", "equal bridge volume, 42 nl for two mean grains (models/easo.in)"),
    Case("luding", "luding", {}, "builtin", "equal pull-off force f0 = 1.3 mN and adhesive stiffness (models/luding.in)"),
]
BY_NAME = {c.name: c for c in CASES}

# step time pct atoms contacts drive-probe [the model's own columns, e.g. liquid migration's]
THERMO_PROBE = re.compile(r"^\s+\d+\s+[-\d.e+]+\s+[-\d.e+]+\s+\d+\s+\d+\s+([-\d.e+]+)(?:[ \t]+[-\d.e+]+)*[ \t]*$", re.M)


def run_dir(args, case, seed):
    return os.path.join(args.runs, args.scene, "{}_s{}".format(case.name, seed))


def result_dir(args, case, seed):
    return os.path.join(args.results, args.scene, "runs", "{}_s{}".format(case.name, seed))


def is_done(args, case, seed):
    return os.path.exists(os.path.join(result_dir(args, case, seed), "summary.json"))


def contact_sample(contacts, seed, n=4000):
    """Overlap and normal force (positive: repulsive) of up to n contacts of the last snapshot,
    and of up to n of its pairs apart (delta < 0: bridges), for the force-overlap figures."""
    if contacts is None or len(contacts) == 0:
        return pd.DataFrame(columns=["delta", "f_n"])
    branch = contacts[["x1", "y1", "z1"]].to_numpy() - contacts[["x2", "y2", "z2"]].to_numpy()
    normal = branch / np.linalg.norm(branch, axis=1)[:, None]
    frame = pd.DataFrame({"delta": contacts["delta"].to_numpy(),
                          "f_n": np.einsum("ij,ij->i", contacts[["fx", "fy", "fz"]].to_numpy(), normal)})
    rng = np.random.default_rng(seed)
    parts = []
    for part in (frame[frame["delta"] >= 0], frame[frame["delta"] < 0]):
        parts.append(part.iloc[rng.permutation(len(part))[:n]])
    return pd.concat(parts).reset_index(drop=True)


def restart_files(out):
    """The run's two restart files (in.splitbottom -var restart_every), newest first."""
    files = [os.path.join(out, "restart.{}".format(k)) for k in (0, 1)]
    return sorted((f for f in files if os.path.exists(f) and os.path.getsize(f) > 0), key=os.path.getmtime,
                  reverse=True)


def step_fraction_of(out):
    """t_c/dt of a run, from the run_info.json its shear stage wrote: a restart file does not hold
    the time step and the deck sets it from dt_frac, so a run resumed after the deck's default
    changed is given its own."""
    info = json.load(open(os.path.join(out, "run_info.json")))
    t_c = splitbottom_runs.contact_time(info["density"], info["r_min"], info["kn"], info["gamma_n"])
    return t_c / info["dt"]


def attempts_so_far(work):
    """The earlier attempts of a run that was cut short (attempts.json in its work directory):
    their wall times (start to the last write of their log) and the shear parts they finished."""
    path = os.path.join(work, "attempts.json")
    attempts = json.load(open(path)) if os.path.exists(path) else []
    log = os.path.join(work, "log.liggghts")
    if attempts and os.path.exists(log):  # the log of the attempt that was cut short
        os.replace(log, os.path.join(work, "log.attempt{}".format(len(attempts) - 1)))
    for k, a in enumerate(attempts):
        log = os.path.join(work, "log.attempt{}".format(k))
        if "wall_s" not in a and os.path.exists(log):
            a["wall_s"] = os.path.getmtime(log) - a["start"]
            a["shear_loops"] = splitbottom_runs.shear_loops(open(log, errors="replace").read())
    return attempts


class Progress:
    """Prints a run's progress from LIGGGHTS' thermo lines: the filling's simulated time, then
    the shear's percentage done, every `every` seconds of wall time, with the shear's ETA."""
    FILL = re.compile(r"^\s+(\d+)\s+([-\d.e+]+)\s+(\d+)\s+([-\d.e+]+)\s*$")
    SHEAR = re.compile(r"^\s+(\d+)\s+([-\d.e+]+)\s+([-\d.e+]+)\s+\d+\s+\d+\s+[-\d.e+]+\s*$")

    def __init__(self, name, every=600.0):
        self.name, self.every, self.start = name, every, time.time()
        self.last, self.first = self.start, None

    def __call__(self, line):
        now = time.time()
        shear = self.SHEAR.match(line)
        if "in.splitbottom:" in line and ("settled" in line or "resuming" in line or "done" in line):
            print("paper: {}: {}".format(self.name, line.strip().split("in.splitbottom: ", 1)[1]), flush=True)
        if now - self.last < self.every:
            return
        fill = None if shear else self.FILL.match(line)
        if shear:
            pct = float(shear.group(3))
            if self.first is None:
                self.first = (now, pct)
            rate = (pct - self.first[1]) / (now - self.first[0]) if now > self.first[0] else 0.0
            eta = "ETA {:.0f} min".format((100.0 - pct) / rate / 60) if rate > 0 else "ETA unknown"
            # the step, not LIGGGHTS' time column: a run resumed from a restart file counts its
            # time from the resumption
            print("paper: {}: shear {:.1f}% done (step {}), {:.0f} min in, {}".format(
                self.name, pct, shear.group(1), (now - self.start) / 60, eta), flush=True)
            self.last = now
        elif fill:
            print("paper: {}: filling, t = {:.3f} s, {:.0f} min in".format(
                self.name, float(fill.group(2)), (now - self.start) / 60), flush=True)
            self.last = now


def run_one(args, case, seed):
    """One run: LIGGGHTS (the seed's packing filled by its first case), postproc, the results.
    A run cut short goes on from its newest restart file (written every --restart-every steps)."""
    out, work = run_dir(args, case, seed), run_dir(args, case, seed) + "_work"
    variables = dict(scene=args.scene, model=case.model, seed=seed, fill=2, out=out,
                     packing_dir=os.path.join(args.runs, args.scene, "packings_s{}".format(seed)),
                     restart_every=args.restart_every, **dict(case.variables, **args.deck_vars))
    os.makedirs(work, exist_ok=True)
    attempts = attempts_so_far(work)
    # Newest restart file first; the other if the newest was cut short while it was written, and
    # the run from its start if neither can be read.
    candidates = (restart_files(out) if attempts else []) + [None]
    for k, restart in enumerate(candidates):
        for key in ("resume", "restart_file", "restart_slot"):
            variables.pop(key, None)
        if restart:
            # the first file it writes is the other one: this one stays whole until that is
            variables.update(resume=1, restart_file=restart, restart_slot=1 - int(restart[-1]))
            own = step_fraction_of(out)
            given = variables.get("dt_frac")
            if given is not None and abs(float(given) - own) > 1e-9 * own:
                raise SystemExit("paper: {} seed {} was started at dt = t_c/{:.6g}; it cannot go on with "
                                 "--var dt_frac={}".format(case.name, seed, own, given))
            variables["dt_frac"] = "{:.17g}".format(own)
            print("paper: {} seed {}: resuming from {} (attempt {})".format(case.name, seed, restart,
                                                                           len(attempts) + 1), flush=True)
        attempts.append({"start": time.time(), "resumed_from": restart,
                         "resumed_step": splitbottom_runs.restart_step(restart) if restart else 0})
        json.dump(attempts, open(os.path.join(work, "attempts.json"), "w"), indent=1)
        try:
            text, _ = splitbottom_runs.run(args.liggghts, work, variables, args.np,
                                           on_line=Progress("{} seed {}".format(case.name, seed), args.progress_every))
            break
        except RuntimeError as failed:
            unreadable = restart and "resuming the shear stage" in str(failed) and "Setting up run" not in str(failed)
            if not unreadable:
                raise
            print("paper: {} could not be read; trying {}".format(
                restart, candidates[k + 1] or "the run from its start"), flush=True)
            attempts.pop()
    return record_run(args, case, seed, attempts, text, time.time())


def counted_loops(attempts):
    """The shear parts a run is made of: each attempt's, but only up to the step the next attempt
    resumed from. A part finished just before the run was cut short, whose restart file was cut
    short as it was written, is run again from the file before (its wall time still counts)."""
    loops = []
    for k, attempt in enumerate(attempts):
        parts = attempt.get("shear_loops", [])
        resumed_next = attempts[k + 1].get("resumed_step") if k + 1 < len(attempts) else None
        if resumed_next is not None:
            step, kept = attempt.get("resumed_step") or 0, []
            for part in parts:
                step += part[1]
                if step > resumed_next:
                    break
                kept.append(part)
            parts = kept
        loops += [tuple(part) for part in parts]
    return loops


def record_run(args, case, seed, attempts, text, end):
    """A finished run's last attempt (LIGGGHTS' output `text`, ended at epoch `end`) into its
    attempts.json; its post-processing and results (summary.json last: it marks the run done)."""
    out, work = run_dir(args, case, seed), run_dir(args, case, seed) + "_work"
    attempts[-1].update(wall_s=end - attempts[-1]["start"], shear_loops=splitbottom_runs.shear_loops(text))
    json.dump(attempts, open(os.path.join(work, "attempts.json"), "w"), indent=1)
    wall = sum(a.get("wall_s", 0.0) for a in attempts)
    loops = counted_loops(attempts)
    probes = THERMO_PROBE.findall(text)
    post_args = cli.parse([out, "--out", os.path.join(out, "post")])
    result = cli.coarse_grain(out, post_args)
    info, band, locus = result["info"], result["band"], result["locus"]
    directory = result_dir(args, case, seed)
    os.makedirs(directory, exist_ok=True)
    result["fields"].drop(columns=["volume"]).to_csv(os.path.join(directory, "fields.csv"), index=False,
                                                     float_format="%.6g")
    contact_sample(result["contacts"], seed).to_csv(os.path.join(directory, "contacts_sample.csv"), index=False,
                                                    float_format="%.6g")
    summary = {
        "case": case.name, "model": case.model, "variables": dict(case.variables, **args.deck_vars), "family": case.family,
        "mapping": case.mapping, "scene": args.scene, "seed": seed, "nprocs": args.np, "parallel": args.parallel,
        "wall_s": wall, "attempts": len(attempts), "shear_loop_s": sum(t for t, _, _ in loops),
        "shear_steps": sum(n for _, n, _ in loops), "grains": loops[-1][2] if loops else None,
        "drive_ratio": float(probes[-1]) if probes else None,
        "geometry": info["geometry"], "f_rot": info["f_rot"], "window": info["window"],
        "mean_radius": info["mean_radius"], "dt": info["dt"],
        "shear_band": band.to_dict(orient="records"),
        "yield_locus": {k: locus.get(k) for k in ("mu_m", "mu_m_err", "c", "c_err", "n_cells", "mu_m_origin",
                                                  "mu_m_origin_err", "wall_margin", "rate_threshold")},
        "postproc": {"dr": post_args.dr, "dz": post_args.dz, "kernel": post_args.kernel},
        "date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
    }
    split = liquid.band_and_outside(result["fields"], band)
    if split is not None:  # liquid migration: where the liquid is, and its log (small)
        summary["liquid"] = split
        shutil.copy(os.path.join(out, "liquid.txt"), os.path.join(directory, "liquid.txt"))
    with open(os.path.join(directory, "summary.json"), "w") as f:  # last: it marks the run done
        json.dump(summary, f, indent=1, default=float)
    return summary


def parse(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--scene", choices=["tiny", "demo", "paper"], default="demo")
    p.add_argument("--cases", default="all", help="comma-separated case names (see --list), or all")
    p.add_argument("--seeds", type=int, default=3,
                   help="number of seeds, the first of SEEDS (1-{}; default 3)".format(len(SEEDS)))
    p.add_argument("--np", type=int, default=2, help="MPI ranks per run")
    p.add_argument("--parallel", type=int, default=1,
                   help="runs at once, each on --np ranks (default 1); the seeds are shared out, a seed's "
                        "cases run one after the other (its first case fills its packing). On this 2-core "
                        "machine two 1-rank runs at once did 1.09x (1.02-1.14) the grain-steps of one 2-rank run "
                        "(doc/performance.md 18), for series; a single run is quickest on 2 ranks")
    p.add_argument("--progress-every", type=float, default=600.0,
                   help="seconds between the progress lines of a run (default 600)")
    p.add_argument("--restart-every", type=int, default=None,
                   help="steps between the restart files of a run's shear stage (default: 100000 for "
                        "the paper scene, about 13 min of it on 2 cores; none for demo and tiny)")
    p.add_argument("--liggghts", default=os.path.join(ROOT, "build", "liggghts"))
    p.add_argument("--runs", default=os.path.join(ROOT, "runs", "paper"), help="dumps and packings")
    p.add_argument("--results", default=os.path.join(ROOT, "results", "paper"), help="what is committed")
    p.add_argument("--report", action="store_true", help="only regenerate figures and table from the results")
    p.add_argument("--background", action="store_true", help="detach; progress in RESULTS/<scene>/series.log")
    p.add_argument("--list", action="store_true", help="print the cases and their mappings")
    p.add_argument("--var", action="append", default=[], metavar="NAME=VALUE",
                   help="a deck variable for every run of the series (e.g. dt_frac=25 for a candidate "
                        "series that bench/same_physics.py compares with the reference)")
    args = p.parse_args(argv)
    if not 1 <= args.seeds <= len(SEEDS):
        p.error("--seeds must be in 1..{}".format(len(SEEDS)))
    if args.parallel < 1:
        p.error("--parallel must be 1 or more")
    names = [c.name for c in CASES] if args.cases == "all" else args.cases.split(",")
    unknown = [n for n in names if n not in BY_NAME]
    if unknown:
        p.error("unknown case(s) {}; cases: {}".format(", ".join(unknown), ", ".join(BY_NAME)))
    args.case_list = [BY_NAME[n] for n in names]
    args.deck_vars = {}
    for item in args.var:
        name, sep, value = item.partition("=")
        if not sep or not name:
            p.error("--var wants NAME=VALUE (got {!r})".format(item))
        args.deck_vars[name] = value
    if args.restart_every is None:
        args.restart_every = 100000 if args.scene == "paper" else 0
    args.liggghts, args.runs, args.results = (os.path.abspath(a) for a in (args.liggghts, args.runs, args.results))
    return args


def run_group(args, runs, total):
    """Runs (case, seed) pairs one after the other, a line each with its wall time, headline
    numbers and the ETA of what is left of them."""
    times = []
    for k, (case, seed) in enumerate(runs):
        summary = run_one(args, case, seed)
        times.append(summary["wall_s"])
        locus = summary["yield_locus"]
        eta = np.mean(times) * (total - k - 1)
        print("paper: [{}/{}] {} seed {}: {:.0f} s, mu_m = {}, c = {}, drive ratio {:.2f}; ETA {:.0f} min".format(
            k + 1, total, case.name, seed, summary["wall_s"], report.with_error(locus["mu_m"], locus["mu_m_err"]),
            report.with_error(locus["c"], locus["c_err"], "Pa"), summary["drive_ratio"] or float("nan"),
            eta / 60), flush=True)


def detach(argv, args):
    """Starts this command again without --background, detached, output to series.log."""
    log = os.path.join(args.results, args.scene, "series.log")
    os.makedirs(os.path.dirname(log), exist_ok=True)
    command = [sys.executable, os.path.abspath(__file__)] + [a for a in argv if a != "--background"]
    with open(log, "a") as f:
        process = subprocess.Popen(command, stdout=f, stderr=subprocess.STDOUT, start_new_session=True)
    print("paper: series running in the background (pid {}); progress: tail -f {}".format(process.pid, log))


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    args = parse(argv)
    if args.list:
        for c in CASES:
            print("{:20s} {:8s} {:20s} {}".format(c.name, c.family, c.model, c.mapping))
        return
    if args.background:
        detach(argv, args)
        return
    if not args.report:
        todo = [(c, s) for s in SEEDS[:args.seeds] for c in args.case_list]
        pending = [(c, s) for c, s in todo if not is_done(args, c, s)]
        print("paper: scene {}, {} runs, {} done, {} to run on {} ranks{}".format(
            args.scene, len(todo), len(todo) - len(pending), len(pending), args.np,
            ", {} at once".format(args.parallel) if args.parallel > 1 else ""), flush=True)
        by_seed = [[(c, s) for c, s in pending if s == seed] for seed in SEEDS]
        groups = [g for g in by_seed if g]
        if args.parallel == 1:
            run_group(args, pending, len(pending))
        elif groups:
            # one worker process a group: a seed's cases in order, their numbering per group
            with concurrent.futures.ProcessPoolExecutor(min(args.parallel, len(groups))) as pool:
                for done in [pool.submit(run_group, args, g, len(g)) for g in groups]:
                    done.result()
        for case, seed in todo:
            if (case, seed) not in pending:
                print("paper: {} seed {}: done before, skipped".format(case.name, seed))
    written = paper_report.write(os.path.join(args.results, args.scene), args.scene, CASES)
    print("paper: wrote {} and {}".format(written, paper_report.write_index(args.results)))


if __name__ == "__main__":
    main()
