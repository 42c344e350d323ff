#!/usr/bin/env python3
"""The pair loop's cache misses and branch mispredictions, simulated: valgrind's cachegrind
around a resumed shear run, since this VM has no hardware counters (perf stat: not supported).

`record` resumes the shear stage from a restart file to the next output time and one window
more (--window, default 0.002 s: 388 steps of the paper quarter from step 60,000; cachegrind runs
~50x slower) under cachegrind with branch simulation, one output file per rank. `table` sums the
events of the fused pair loop (the code of src-plugin/fused/ and the cohesion models' calls it
makes) over the ranks, per step of the run, for each recorded model, and the ratios to the first;
with --lines N also the loop's N source lines with the most events of a kind (--sort, default
DLmr: misses of the "LL" cache).

The caches are simulated: D1 as this machine's, "LL" by --ll (default 1 MiB, 8-way: a Zen core's
L2, since cachegrind takes the VM's reported L3, 512 MiB, otherwise), no hardware prefetcher,
and a simple branch predictor. The counts say what differs between two runs, not what it costs.
valgrind 3.19 decodes no AVX-512: the executable must be built without it, e.g.

    cmake -S . -B build-sim -DCMAKE_BUILD_TYPE=Release -DWETGRAN_HAS_MARCH_NATIVE=OFF \\
          -DCMAKE_CXX_FLAGS=-march=x86-64-v3 && make -C build-sim liggghts
    /usr/bin/python3 bench/cache_sim.py record --liggghts build-sim/liggghts --model willett \\
        --restart R/willett_42nl_s15485863/restart.1 --work W/willett
    /usr/bin/python3 bench/cache_sim.py table --work W/dry --label dry --work W/willett \\
        --label willett --out bench/results/NAME.csv
"""
import argparse
import glob
import os
import re
import shutil
import stat
import sys
import time

import pandas as pd

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "bench"))
import benchmeta  # noqa: E402

EVENTS = ["Ir", "Dr", "D1mr", "DLmr", "Dw", "D1mw", "DLmw", "Bc", "Bcm"]
LOOP_FILES = "/src-plugin/fused/"
# The cohesion models' per-pair calls, for the pairs the fused loop hands them (wherever inlined).
MODEL_CALLS = re.compile(r"CohesionModel<[^>]*>::(surfacesIntersect|surfacesClose|beginPass|endPass)\(")


def in_loop(file, function):
    """Whether code of `file`, inlined in or of `function`, is the fused pair loop's."""
    return LOOP_FILES in file or bool(MODEL_CALLS.search(function))


def read_cachegrind(text):
    """Of a cachegrind.out file: (the whole run's events from its summary line, the loop's summed
    over its rows, {(file, line): events} of the loop's source files' lines). Events as EVENTS."""
    names, file, function = None, "", ""
    whole, loop, lines = None, dict.fromkeys(EVENTS, 0), {}
    for row in text.splitlines():
        if row.startswith("events:"):
            names = row.split()[1:]
        elif row.startswith("fl="):
            file = row[3:]
        elif row.startswith("fn="):
            function = row[3:]
        elif row.startswith("summary:"):
            whole = dict(zip(names, map(int, row.split()[1:])))
        elif row[:1].isdigit() and names:
            fields = row.split()
            counts = dict(zip(names, map(int, fields[1:])))  # (a short row leaves the rest at 0)
            if in_loop(file, function):
                for e in EVENTS:
                    loop[e] += counts.get(e, 0)
                if LOOP_FILES in file:
                    at = lines.setdefault((file, int(fields[0])), dict.fromkeys(EVENTS, 0))
                    for e in EVENTS:
                        at[e] += counts.get(e, 0)
    whole = {e: (whole or {}).get(e, 0) for e in EVENTS}
    return whole, loop, lines


def record(args):
    import perf_phases
    work = os.path.abspath(args.work)
    os.makedirs(work, exist_ok=True)
    for old in glob.glob(os.path.join(work, "cg.out.*")):
        os.remove(old)
    wrapper = os.path.join(work, "cachegrind.sh")
    with open(wrapper, "w") as f:
        f.write("#!/bin/sh\nexec valgrind --tool=cachegrind --cache-sim=yes --branch-sim=yes "
                "--LL={},8,64 --cachegrind-out-file={}/cg.out.%p {} \"$@\"\n".format(
                    args.ll, work, os.path.abspath(args.liggghts)))
    os.chmod(wrapper, os.stat(wrapper).st_mode | stat.S_IXUSR)
    try:
        row = perf_phases.resume_run(wrapper, args.model, os.path.abspath(args.restart), args.scene, 1, args.nprocs,
                                     work, args.var, dt_out=args.window)
    except RuntimeError as failed:
        if "Illegal instruction" in str(failed) or "unhandled instruction" in str(failed):
            sys.exit("valgrind cannot run this executable's instructions (AVX-512?): build it without "
                     "-march=native (see this script's help)")
        raise
    # The loop's source files as they are now (the table prints their lines' text).
    sources = set()
    for path in glob.glob(os.path.join(work, "cg.out.*")):
        sources.update(line[3:].strip() for line in open(path) if line.startswith("fl=") and LOOP_FILES in line)
    os.makedirs(os.path.join(work, "source"), exist_ok=True)
    for source in sources:
        if os.path.exists(source):
            shutil.copy(source, os.path.join(work, "source", os.path.basename(source)))
    print("{model} on {nprocs} rank(s) under cachegrind: {seconds:.1f} s for {steps} steps".format(**row))


def run_steps(work):
    """The steps of all of a recorded run's `run` commands (its log)."""
    import splitbottom_runs
    return sum(steps for _, steps, _ in splitbottom_runs.loops(open(os.path.join(work, "log.liggghts")).read()))


def source_text(work, file, line):
    path = os.path.join(work, "source", os.path.basename(file))
    if not os.path.exists(path):
        return ""
    text = open(path).read().splitlines()
    return text[line - 1].strip() if 0 < line <= len(text) else ""


def table(args):
    started = time.time()
    if len(args.work) != len(args.label):
        sys.exit("give one --label per --work")
    rows, line_rows = [], []
    for work, label in zip(args.work, args.label):
        files = sorted(glob.glob(os.path.join(work, "cg.out.*")))
        if not files:
            sys.exit("no cachegrind files in " + work)
        steps = run_steps(work)
        whole, loop, lines = dict.fromkeys(EVENTS, 0), dict.fromkeys(EVENTS, 0), {}
        for path in files:
            w, l, by_line = read_cachegrind(open(path).read())
            for e in EVENTS:
                whole[e] += w[e]
                loop[e] += l[e]
            for key, counts in by_line.items():
                at = lines.setdefault(key, dict.fromkeys(EVENTS, 0))
                for e in EVENTS:
                    at[e] += counts[e]
        for part, counts in (("pair loop", loop), ("whole run, with its set-up", whole)):
            rows.append(dict(label=label, part=part, ranks=len(files), steps=steps,
                             **{e + "_per_step": counts[e] / steps for e in EVENTS}))
        top = sorted(lines.items(), key=lambda item: -item[1][args.sort])[:args.lines]
        for (file, line), counts in top:
            line_rows.append(dict(label=label, file=os.path.basename(file), line=line,
                                  source=source_text(work, file, line),
                                  **{e + "_per_step": counts[e] / steps for e in EVENTS}))
    frame = pd.DataFrame(rows)
    first = frame[frame["label"] == args.label[0]].set_index("part")
    for e in ("Ir", "D1mr", "DLmr", "D1mw", "DLmw", "Bcm"):
        column = e + "_per_step"
        frame[e + "_over_" + args.label[0]] = [row[column] / first.loc[row["part"], column]
                                               if first.loc[row["part"], column] else float("nan")
                                               for _, row in frame.iterrows()]
    frame.to_csv(args.out, index=False, float_format="%.4g")
    name = os.path.splitext(os.path.basename(args.out))[0]
    benchmeta.write_meta(os.path.dirname(os.path.abspath(args.out)), name, started)
    print(frame.to_string(index=False))
    if args.lines:
        lines_out = os.path.splitext(args.out)[0] + "_lines.csv"
        pd.DataFrame(line_rows).to_csv(lines_out, index=False, float_format="%.4g")
        print(pd.DataFrame(line_rows)[["label", "line", "source", args.sort + "_per_step"]].to_string(index=False))


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    sub = p.add_subparsers(dest="command", required=True)
    q = sub.add_parser("record", help="cachegrind around one resumed shear run")
    q.add_argument("--liggghts", required=True, help="an executable built without AVX-512 (see --help)")
    q.add_argument("--model", choices=["dry", "willett"], required=True)
    q.add_argument("--restart", required=True, help="a restart file of bench/paper.py's run of that model")
    q.add_argument("--scene", default="paper")
    q.add_argument("--window", type=float, default=0.002, help="the output interval, s: the run goes to the "
                   "next one and one more")
    q.add_argument("--nprocs", type=int, default=2)
    q.add_argument("--ll", type=int, default=1 << 20, help="the simulated last-level cache, bytes (8-way)")
    q.add_argument("--work", required=True, help="the run's directory (its cachegrind files go there)")
    q.add_argument("--var", action="append", default=[], metavar="NAME=VALUE", help="a deck variable")
    q = sub.add_parser("table", help="the loop's events per step, summed over the ranks")
    q.add_argument("--work", action="append", required=True, help="a recorded run's directory (repeat)")
    q.add_argument("--label", action="append", required=True)
    q.add_argument("--out", required=True, help="the CSV to write")
    q.add_argument("--lines", type=int, default=0, help="also OUT_lines.csv: each run's N source lines of the "
                   "loop with the most --sort events")
    q.add_argument("--sort", default="DLmr", choices=EVENTS)
    args = p.parse_args(argv)
    {"record": record, "table": table}[args.command](args)


if __name__ == "__main__":
    main()
