#!/usr/bin/env python3
"""Speed of the shear stage against LIGGGHTS' own dry loop, measured side by side on the same
grains: the settled demo quarter (3,230 grains, 90 degree sector), timed as grain-steps per second.

- `stock loop`: bench/decks/in.stock_loop, the packing's grains with the paper's contact law,
  glued grains held still, primitive walls, nothing else; by the stock `liggghts` (its library's
  compiled dry variant) and by ours (this build's variants, dry and Willett 42 nl).
- `deck`: the shear stage of inputs/in.splitbottom from the same packing (meshes, rotation, glued
  layers, periodic seam, thermo), dry and Willett 42 nl.
Each on 1 and 2 MPI ranks, in interleaved rounds (this VM's speed drifts by up to 40%, so every
ratio is taken within a round, then its median over the rounds). Each run also counts its pairs
at its end (touching, and bridges on the gap), for Willett over dry per interacting pair. With
--profile, a perf profile of the deck's dry shear stage on one rank, grouped by what the time is
spent on.

    /usr/bin/python3 bench/shear_speed.py [--packing P] [--rounds 3] [--steps 6000] [--profile]

    /usr/bin/python3 bench/shear_speed.py --scene paper --rounds 1 --steps 2000

Writes bench/results/shear_speed.csv (every run), shear_speed_ratios.csv, shear_speed.png and
.meta.json (and shear_speed_profile.csv); for the paper scene shear_speed_paper*; with --name NAME,
NAME*.
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import time

import numpy as np
import pandas as pd

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "bench"))
sys.path.insert(0, os.path.join(ROOT, "inputs", "verify"))
import benchmeta  # noqa: E402
import pair_work  # noqa: E402
import run_cases  # noqa: E402
import splitbottom_runs  # noqa: E402

STOCK_DECK = os.path.join(ROOT, "bench", "decks", "in.stock_loop")
STOCK_BINARY = "/usr/bin/liggghts"
# The cell of each scene (inputs/scenes/*.in) and the grains' largest radius (in.splitbottom).
CELLS = {"demo": {"R_i": 0.0147, "R_o": 0.050, "r_max": 1.467e-3},
         "paper": {"R_i": 0.0147, "R_o": 0.110, "r_max": 1.467e-3}}
WILLETT = {"Vb": 42e-12}


def packing_of(liggghts, path):
    """The settled demo quarter (made by the deck once, as the main job does, if missing); the
    paper quarter's must exist (bench/paper.py --scene paper fills it)."""
    if not os.path.exists(path) and "paper" in path:
        sys.exit("no paper packing at {}: bench/paper.py --scene paper makes it".format(path))
    if not os.path.exists(path):
        print("filling the demo quarter (about a minute) ->", path, flush=True)
        work = os.path.join(ROOT, "runs", "bench_shear_speed")
        splitbottom_runs.run(liggghts, work, {"fill": 2, "packing_dir": os.path.dirname(path),
                                              "out": os.path.join(work, "fill"), "t_shear": 0.002,
                                              "t_avg": 0.001, "dt_out": 0.001}, 2)
    return path


def box_top_for_cut(path):
    """The box top that puts the middle of the box at the packing's median grain height: the
    stock loop's `processors 1 1 2` then cuts at equal grain counts, as the deck's zbalance does."""
    grains, zlo = splitbottom_runs.read_packing(path)
    return 2 * float(np.median(grains["z"])) - zlo


def stock_loop(binary, packing, ztop, dt, steps, nprocs, model, scene):
    """((seconds, steps, grains) of the timed run, (touching pairs, pairs on the gap) after it,
    the output) of bench/decks/in.stock_loop."""
    work = os.path.join(ROOT, "runs", "bench_shear_speed", "stock")
    pairs_dump = os.path.join(work, "pairs.dump")
    variables = dict(CELLS[scene], packing=packing, ztop=ztop, dt=dt, steps=steps, model=model,
                     here=os.path.join(ROOT, "inputs"), count_pairs=1, pairs_dump=pairs_dump)
    if model == "willett":
        variables.update(WILLETT)
    proc = run_cases.run_deck(binary, STOCK_DECK, variables, work, nprocs=nprocs)
    timed = [loop for loop in splitbottom_runs.loops(proc.stdout) if loop[1] > 0][-1]  # not the dump's run 0
    counts = pair_work.counts_of(pairs_dump, {"contact_columns": pair_work.PAIR_COLUMNS})
    return timed, counts[max(counts)], proc.stdout


def deck(liggghts, packing, t_shear, nprocs, model, scene, work=None, **extra):
    """The deck's shear stage from the packing: ((seconds, steps, grains) of its part before the
    first output, at 5/6 of t_shear; the output). `extra`: deck variables, after the model's."""
    work = work or os.path.join(ROOT, "runs", "bench_shear_speed", "deck")
    variables = dict(scene=scene, fill=0, packing=packing, out=os.path.join(work, "out"), model=model, t_shear=t_shear,
                     t_avg=t_shear / 6, dt_out=t_shear / 6)
    if model == "willett":
        variables.update(WILLETT)
    variables.update(extra)
    text, _ = splitbottom_runs.run(liggghts, work, variables, nprocs)
    return splitbottom_runs.shear_loops(text)[0], text  # before any output


def deck_dt(r_min=0.733e-3, density=2000.0, kn=100.0, gamma_n=2e-3, dt_frac=25):
    """The deck's time step (in.splitbottom): t_c / 25 of the smallest pair."""
    return splitbottom_runs.contact_time(density, r_min, kn, gamma_n) / dt_frac


PROFILE_GROUPS = [  # (the first is the contact models: bench/work_count.py)
    ("pair: contact models", r"ContactModels::(Normal|Tangential|Cohesion|Rolling|Surface)Model"),
    # this package's fused pair loop (doc/fused_pair_loop.md): its pass over the neighbour list
    # (the gathering into blocks, the forces added to the grains) and its SIMD lanes
    ("pair: fused loop's pass (list, gather, forces to grains)", r"Wetgran::FusedLinearPair"),
    ("pair: fused loop's contact and bridge lanes",
     r"Wetgran::(linearContacts|normalContacts|tangentialContacts|WillettLanes)"),
    ("pair: loop (Granular::compute_force)", r"PairStyles::Granular"),
    ("mesh walls: contacts, history, neighbour lists",
     r"FixWallGran|FixContactHistoryMesh|TriMesh|FixNeighlistMesh|resolve|memset"),
    ("mesh walls: rotation (move/mesh)", r"rotate|MultiNodeMesh|MeshMover|GeneralContainer|vec_quat"),
    ("integration, gravity, glued grains (fix move)", r"FixNVESphere|FixGravity|FixMove"),
    ("neighbour lists, communication, seam", r"Neighbor|NeighList|Comm|AtomVec|Domain|pack_|unpack_|Sector|Irregular"),
    ("MPI library (messages and waiting for the other rank)", r"^(libmpi|libopen-pal|mca_)"),
    ("kernel, other", r"."),
]


def group_profile(report, nprocs=None):
    """perf report --sort pid,dso,symbol --stdio: self time grouped by what it is for, over all
    ranks (`percent`) and, with several processes, per rank (`rank K`: share of that rank's
    samples; ranks in the order of their pids). nprocs: keep the nprocs processes with the most
    samples (the ranks; not the `shell` commands LIGGGHTS forks, which start under its name)."""
    rows = []
    for line in report.splitlines():
        m = re.match(r"\s+([\d.]+)%\s+(\d+):(\S+)\s+(\S+)\s+\[[.k]\]\s+(.*\S)", line)
        if m and m.group(3).startswith("liggghts"):  # not mpirun, orted, perf or a `shell` command
            rows.append((float(m.group(1)), int(m.group(2)), m.group(4), m.group(5)))
    names = [name for name, _ in PROFILE_GROUPS]
    samples = {}
    for share, pid, _, _ in rows:
        samples[pid] = samples.get(pid, 0.0) + share
    pids = sorted(sorted(samples, key=samples.get, reverse=True)[:nprocs or len(samples)])
    rows = [row for row in rows if row[1] in pids]
    totals = {(name, pid): 0.0 for name in names for pid in pids}
    for share, pid, dso, symbol in rows:
        for name, pattern in PROFILE_GROUPS:
            if re.search(pattern, dso if pattern.startswith("^") else symbol):
                totals[(name, pid)] += share
                break
    frame = pd.DataFrame({"what": names})
    frame["percent"] = [round(sum(totals[(n, p)] for p in pids), 1) for n in names]
    if len(pids) > 1:
        for k, pid in enumerate(pids):
            rank_total = sum(totals[(n, pid)] for n in names) or 1.0
            frame["rank {}".format(k)] = [round(100 * totals[(n, pid)] / rank_total, 1) for n in names]
    return frame


def profile(liggghts, packing, t_shear, scene, nprocs=1):
    """perf record of the deck's dry shear on `nprocs` ranks; self time grouped by what it is for."""
    if not shutil.which("perf"):
        print("no perf (apt-get install linux-perf): no profile")
        return None
    work = os.path.join(ROOT, "runs", "bench_shear_speed", "profile")
    os.makedirs(work, exist_ok=True)
    data = os.path.join(work, "perf.data")
    cmd = [liggghts, "-in", splitbottom_runs.DECK, "-log", "none",
           "-var", "here", splitbottom_runs.INPUTS, "-var", "scene", scene, "-var", "fill", "0", "-var", "packing", packing,
           "-var", "out", os.path.join(work, "out"), "-var", "t_shear", str(t_shear),
           "-var", "t_avg", str(t_shear / 6), "-var", "dt_out", str(t_shear / 6)]
    if nprocs > 1:
        cmd = run_cases.mpi_command(nprocs) + cmd
    # perf follows mpirun's children: every rank is sampled.
    subprocess.run(["perf", "record", "-F", "999", "-o", data, "--"] + cmd, cwd=work, env=run_cases.mpi_env(),
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
    report = subprocess.run(["perf", "report", "-i", data, "--no-children", "--sort", "pid,dso,symbol", "--stdio"],
                            capture_output=True, text=True).stdout
    frame = group_profile(report, nprocs)
    print(frame.to_string(index=False))
    return frame


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--scene", choices=sorted(CELLS), default="demo",
                   help="paper: the paper quarter (37,000 grains), its packing from bench/paper.py")
    p.add_argument("--packing", help="the scene's settled quarter (default: the main job's demo packing, "
                                     "or the paper series' first)")
    p.add_argument("--liggghts", default=os.path.join(ROOT, "build", "liggghts"))
    p.add_argument("--rounds", type=int, default=3)
    p.add_argument("--steps", type=int, default=6000, help="timed steps of each run")
    p.add_argument("--profile", action="store_true")
    p.add_argument("--profile-np", type=int, default=1, help="ranks of the profiled run (default 1)")
    p.add_argument("--before", help="a `liggghts` built from an earlier commit: its deck runs are added "
                                    "(with the neighbour skin of then, 0.5 r_max), as `deck, before`")
    p.add_argument("--out", default=os.path.join(ROOT, "bench", "results"))
    p.add_argument("--group-report", metavar="FILE",
                   help="no runs: group FILE (`perf report --no-children --sort pid,dso,symbol --stdio` of a "
                        "running deck, e.g. perf record -p PIDS) into OUT/<name>_profile.csv")
    p.add_argument("--profile-name", help="with --group-report: write OUT/NAME_profile.csv (default: the scene's)")
    p.add_argument("--from-csv", action="store_true", help="no runs: ratios and figure from OUT/shear_speed.csv")
    p.add_argument("--name", help="the results' name: OUT/NAME.csv, NAME_ratios.csv, NAME.png (default "
                                  "shear_speed, or shear_speed_<scene>)")
    args = p.parse_args(argv)
    started = time.time()
    args.name = args.name or ("shear_speed" if args.scene == "demo" else "shear_speed_" + args.scene)
    if args.packing is None:
        args.packing = os.path.join(ROOT, "runs", "packings", "demo_sector90.data") if args.scene == "demo" else \
            os.path.join(ROOT, "runs", "paper", "paper", "packings_s15485863", "paper_sector90.data")
    if args.group_report:
        name = args.profile_name or args.name
        frame = group_profile(open(args.group_report).read())
        frame.to_csv(os.path.join(args.out, name + "_profile.csv"), index=False)
        benchmeta.write_meta(args.out, name + "_profile", started)
        print(frame.to_string(index=False))
        return
    if args.from_csv:
        table = pd.read_csv(os.path.join(args.out, args.name + ".csv"))
        args.rounds, args.before = int(table["round"].max()) + 1, (table["build"] == "before").any()
        report(table, args)
        return
    args.liggghts = os.path.abspath(args.liggghts)
    args.before = os.path.abspath(args.before) if args.before else None
    packing = os.path.abspath(packing_of(args.liggghts, args.packing))
    ztop = box_top_for_cut(packing)
    dt = deck_dt()
    t_shear = args.steps * dt * 6 / 5  # the first 5/6 of the stage come before any output: timed
    configs = [("stock loop", "stock binary", "dry"), ("stock loop", "ours", "dry"), ("stock loop", "ours", "willett"),
               ("deck", "ours", "dry"), ("deck", "ours", "willett")]
    if args.before:
        configs += [("deck", "before", "dry"), ("deck", "before", "willett")]
    rows = []
    for k in range(args.rounds):
        for where, build, model in configs:
            for nprocs in (1, 2):
                if where == "deck":
                    before = build == "before"
                    work = os.path.join(ROOT, "runs", "bench_shear_speed", "deck")
                    (seconds, steps, grains), _ = deck(args.before if before else args.liggghts, packing, t_shear,
                                                       nprocs, model, args.scene, work=work,
                                                       **(dict(skin_frac=0.5) if before else {}))
                    touching, gap = pair_work.last_counts(os.path.join(work, "out"))
                else:
                    binary = STOCK_BINARY if build == "stock binary" else args.liggghts
                    (seconds, steps, grains), (touching, gap), _ = stock_loop(binary, packing, ztop, dt, args.steps,
                                                                             nprocs, model, args.scene)
                rows.append({"round": k, "where": where, "build": build, "model": model, "nprocs": nprocs,
                             "seconds": seconds, "steps": steps, "grains": grains,
                             "grain_steps_per_s": steps * grains / seconds,
                             "touching_pairs": touching, "gap_pairs": gap})
                print("round {} {:10s} {:12s} {:8s} {} rank(s): {:.2f} s, {:.3g} grain-steps/s".format(
                    k, where, build, model, nprocs, seconds, rows[-1]["grain_steps_per_s"]), flush=True)
    table = pd.DataFrame(rows)
    table.to_csv(os.path.join(args.out, args.name + ".csv"), index=False)
    report(table, args)
    if args.profile:
        frame = profile(args.liggghts, packing, t_shear, args.scene, args.profile_np)
        if frame is not None:
            frame.to_csv(os.path.join(args.out, args.name + "_profile.csv"), index=False)
    benchmeta.write_meta(args.out, args.name, started)
    print("wrote", args.out)


def report(table, args):
    """The ratios (shear_speed_ratios.csv) and the figure (shear_speed.png) from the runs."""

    def run_of(frame, key):
        where, build, model, nprocs = key
        return frame[(frame["where"] == where) & (frame["build"] == build) & (frame["model"] == model) &
                     (frame["nprocs"] == nprocs)].iloc[0]

    def rate(frame, key):
        return float(run_of(frame, key)["grain_steps_per_s"])

    def pairs(frame, key):
        run = run_of(frame, key)
        return float(run["touching_pairs"] + run["gap_pairs"])

    # (question, faster, slower): the ratio is the rate of `faster` over the rate of `slower`,
    # i.e. the cost of `slower` relative to `faster` (or a speed-up).
    stock, ours = ("stock loop", "stock binary"), ("deck", "ours")
    questions = [
        ("deck dry / LIGGGHTS' dry loop (stock binary), cost per grain-step, 2 ranks (aim <= 1.5)",
         stock + ("dry", 2), ours + ("dry", 2)),
        ("the same, 1 rank", stock + ("dry", 1), ours + ("dry", 1)),
        ("deck Willett 42 nl / deck dry, cost, 2 ranks (aim <= 1.15)", ours + ("dry", 2), ours + ("willett", 2)),
        ("deck Willett 42 nl / deck dry, cost, 1 rank", ours + ("dry", 1), ours + ("willett", 1)),
        ("stock loop Willett 42 nl / dry, cost, 1 rank (one build)",
         ("stock loop", "ours", "dry", 1), ("stock loop", "ours", "willett", 1)),
        ("deck dry, speed-up 1 -> 2 ranks", ours + ("dry", 2), ours + ("dry", 1)),
        ("deck Willett 42 nl, speed-up 1 -> 2 ranks (aim >= 1.8)", ours + ("willett", 2), ours + ("willett", 1)),
        ("stock loop dry, speed-up 1 -> 2 ranks (stock binary)", stock + ("dry", 2), stock + ("dry", 1)),
        ("stock loop dry: our build's variant / the library's, speed, 1 rank",
         ("stock loop", "ours", "dry", 1), stock + ("dry", 1)),
    ]
    if args.before:
        questions += [("deck {}: now / before, speed, {} rank(s)".format(model, nprocs),
                       ours + (model, nprocs), ("deck", "before", model, nprocs))
                      for nprocs in (2, 1) for model in ("dry", "willett")]
    rounds = [table[table["round"] == k] for k in range(args.rounds)]
    ratios = []
    for question, faster, slower in questions:
        per_round = [rate(f, faster) / rate(f, slower) for f in rounds]
        ratios.append({"ratio": question, "median": float(np.median(per_round)), "min": float(np.min(per_round)),
                       "max": float(np.max(per_round))})
    # Willett over dry per interacting pair (touching, or a bridge on the gap: the pairs that
    # Willett's physics has and dry's has not), from each run's pairs at its end.
    if "touching_pairs" in table:
        for where, nprocs in (("deck", 2), ("deck", 1), ("stock loop", 1)):
            dry, wet = (where, "ours", "dry", nprocs), (where, "ours", "willett", nprocs)
            for question, per_round in (
                    ("{} Willett 42 nl / dry, interacting pairs, {} rank(s)".format(where, nprocs),
                     [pairs(f, wet) / pairs(f, dry) for f in rounds]),
                    ("{} Willett 42 nl / dry, cost per interacting pair, {} rank(s)".format(where, nprocs),
                     [rate(f, dry) / rate(f, wet) * pairs(f, dry) / pairs(f, wet) for f in rounds])):
                ratios.append({"ratio": question, "median": float(np.median(per_round)),
                               "min": float(np.min(per_round)), "max": float(np.max(per_round))})
    ratios = pd.DataFrame(ratios)
    ratios.to_csv(os.path.join(args.out, args.name + "_ratios.csv"), index=False, float_format="%.3f")
    print(ratios.to_string(index=False))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    best = table.groupby(["where", "build", "model", "nprocs"], sort=False)["grain_steps_per_s"].median().reset_index()
    fig, ax = plt.subplots(figsize=(9, 4.8))
    labels = ["{}\n{}, {}".format(w, b, m) for w, b, m in best[best["nprocs"] == 1][["where", "build", "model"]].values]
    x = np.arange(len(labels))
    for shift, nprocs in ((-0.2, 1), (0.2, 2)):
        values = best[best["nprocs"] == nprocs]["grain_steps_per_s"].to_numpy() / 1e6
        ax.bar(x + shift, values, 0.4, label="{} rank{}".format(nprocs, "s" if nprocs > 1 else ""))
        for xi, v in zip(x + shift, values):
            ax.text(xi, v, "{:.1f}".format(v), ha="center", va="bottom", fontsize=8)
    ax.set_xticks(x)
    ax.set_xticklabels(labels, fontsize=8)
    ax.set_ylabel("million grain-steps per second (median of {} rounds)".format(args.rounds))
    ax.set_title("shear stage against LIGGGHTS' own dry loop, {} quarter ({} grains, {} steps)".format(
        args.scene, int(table["grains"].iloc[0]), int(table["steps"].iloc[0])), fontsize=10)
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, args.name + ".png"), dpi=110)


if __name__ == "__main__":
    main()
