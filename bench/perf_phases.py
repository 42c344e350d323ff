#!/usr/bin/env python3
"""The fused pair loop's perf samples by phase: where in the loop a run's time goes.

`record` resumes the shear stage from a restart file (bench/balance_cost.resume, as the A/B
studies do) under `perf record -F 999 -a`; `table` annotates the loop's symbols in such records
(namespace Wetgran, and LIGGGHTS' CohesionModel<...> for the pairs handed to a model) and gives
each sampled instruction to the innermost function of its inline chain that names a phase
(addr2line -i -f on the build's debug information; the package builds with -g). A grain's walk
is split at `const int nPairs` of pairsOf: before it, dry's branch-free sweep; after it, the
pairs loop. Samples are cpu-clock ones (this VM has no hardware counters), so an instruction's
count includes the stall of the ones before it (skid): a phase is reliable, an instruction is not.

    /usr/bin/python3 bench/perf_phases.py record --liggghts BIN --model willett \
        --restart R/willett_42nl_s15485863/restart.1 --scene paper --steps 8000 --nprocs 2 \
        --work W --data willett.data
    /usr/bin/python3 bench/perf_phases.py table --data dry.data --binary BIN --label dry \
        --data willett.data --binary BIN --label willett --out bench/results/NAME.csv

`table` writes NAME.csv: one row per phase, per label its samples and its share of the loop's.
"""
import argparse
import collections
import os
import re
import subprocess
import sys
import time

import pandas as pd

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "bench"))
import benchmeta  # noqa: E402

# The innermost function of a sample's inline chain with a phase; frames of other functions
# (putPair, forcesOf, std::sqrt, ...) pass the sample to the function that inlined them.
PHASES = {
    "fusedPass": "walk: the grain loop",
    "pairsOf": None,  # split into the sweep and the pairs loop by source line
    "gatherContact": "gather a touching pair",
    "gatherGapPair": "gather a pair on the gap",
    "normalLane": "contact lanes (normal, bridge, tangential)",
    "tangentialLane": "contact lanes (normal, bridge, tangential)",
    "linearContacts": "contact lanes (normal, bridge, tangential)",
    "normalContacts": "contact lanes (normal, bridge, tangential)",
    "tangentialContacts": "contact lanes (normal, bridge, tangential)",
    "contacts": "contact lanes (normal, bridge, tangential)",
    "touching": "contact lanes (normal, bridge, tangential)",  # the bridge's own lane before study 35
    "gap": "gap lanes (eq. 7)",
    "cohesionOfPair": "pairs handed to the model",
    "cohesionOfGapPair": "pairs handed to the model",
    "contactWithModel": "pairs handed to the model",
    "describePair": "pairs handed to the model",
    "flushBlock": "forces to the grains, in the list's order",
    "flushFull": "forces to the grains, in the list's order",
    "applyPair": "forces to the grains, in the list's order",
    "addForces": "forces to the grains, in the list's order",
}
MODEL_SYMBOL = "LIGGGHTS::ContactModels::CohesionModel<"


def short_name(function):
    """`A<(anonymous namespace)::B<2> >::c(int) const` -> `c`."""
    text = function.replace("(anonymous namespace)", "anonymous")
    depth, plain = 0, []
    for ch in text:  # without template arguments
        depth += ch == "<"
        if depth == 0:
            plain.append(ch)
        depth -= ch == ">"
    return "".join(plain).split("(")[0].split("::")[-1].strip()


def split_line(path, source=None, cache={}):
    """The line of `const int nPairs` in pairsOf's file (the walk's split), or None. With
    `source`, the file of that name in it (the build's own source, e.g. a git worktree)."""
    if source:
        path = os.path.join(source, os.path.basename(path))
    if path not in cache:
        cache[path] = None
        if os.path.exists(path):
            for number, text in enumerate(open(path), 1):
                if "const int nPairs" in text:
                    cache[path] = number
                    break
    return cache[path]


def phase_of(frames, source=None):
    """frames: (function, file, line) from the innermost out; source: as split_line's."""
    for function, path, line in frames:
        name = short_name(function)
        if name not in PHASES:
            continue
        if name == "pairsOf":
            split = split_line(path, source)
            return "walk: sweep" if split and line < split else "walk: the pairs loop"
        return PHASES[name]
    return "other code of the loop"


def loop_symbols(data, comm):
    text = subprocess.run(["perf", "report", "-i", data, "--no-children", "--comm", comm, "--sort", "symbol",
                           "--stdio", "-F", "sample,symbol"], capture_output=True, text=True, check=True).stdout
    for line in text.splitlines():
        m = re.match(r"\s*(\d+)\s+\[\.\] (.*?)\s+-\s+-\s*$", line)
        if m and (m.group(2).startswith("Wetgran::") or MODEL_SYMBOL in m.group(2)):
            yield int(m.group(1)), m.group(2)


def frames_of(binary, addresses):
    """addr2line -i -f for each address: its inline chain, innermost first."""
    # A zero address after each one ends its chain ("??" and "??:0").
    text = "".join("0x{}\n0x0\n".format(a) for a in addresses)
    out = subprocess.run(["addr2line", "-i", "-f", "-C", "-e", binary], input=text, capture_output=True,
                         text=True, check=True).stdout.split("\n")
    chains, chain, k = [], [], 0
    while k + 1 < len(out):
        function, where = out[k], out[k + 1]
        k += 2
        if function == "??" and where.startswith("??:"):
            chains.append(chain)
            chain = []
            continue
        path, _, line = where.split(" (")[0].rpartition(":")
        chain.append((function, path, int(line) if line.isdigit() else 0))
    return chains


def phases(data, binary, comm, source=None):
    samples = collections.Counter()
    for count, symbol in loop_symbols(data, comm):
        if MODEL_SYMBOL in symbol:
            samples["pairs handed to the model"] += count
            continue
        text = subprocess.run(["perf", "annotate", "-i", data, "--stdio", symbol], capture_output=True,
                              text=True).stdout
        rows = [(float(m.group(1)), m.group(2)) for m in
                (re.match(r"\s*([0-9.]+)\s*:\s*([0-9a-f]+):", line) for line in text.splitlines()) if m]
        for (percent, _), chain in zip(rows, frames_of(binary, [a for _, a in rows])):
            samples[phase_of(chain, source)] += percent * count / 100.0
    return samples


def record(args):
    """perf record around one resumed shear run (this script's `resume`)."""
    resume = [sys.executable, os.path.abspath(__file__), "resume", "--liggghts", os.path.abspath(args.liggghts),
              "--model", args.model, "--restart", os.path.abspath(args.restart), "--scene", args.scene,
              "--steps", str(args.steps), "--nprocs", str(args.nprocs), "--work", os.path.abspath(args.work)]
    for item in args.var:
        resume += ["--var", item]
    subprocess.run(["perf", "record", "-F", "999", "-a", "-o", args.data, "--"] + resume, check=True)


def resume_run(liggghts, model, restart, scene, steps, nprocs, work, deck_vars=(), dt_out=0.01):
    """The shear stage of `model`'s run resumed from `restart` (balance_cost.resume), with the
    case's variables (Willett 42 nl's V_b) and deck_vars ("NAME=VALUE" items)."""
    import balance_cost
    import paper
    variables = dict(paper.BY_NAME["willett_42nl"].variables) if model == "willett" else {}
    variables.update(item.split("=", 1) for item in deck_vars)
    return balance_cost.resume(liggghts, restart, scene, steps, "yes", work, model, variables, nprocs, dt_out=dt_out)


def resume(args):
    row = resume_run(args.liggghts, args.model, args.restart, args.scene, args.steps, args.nprocs, args.work, args.var)
    print("{model} on {nprocs} rank(s): {seconds:.2f} s for {steps} steps".format(**row), flush=True)


def table(args):
    started = time.time()
    sources = args.source or [None] * len(args.data)
    if not len(args.data) == len(args.binary) == len(args.label) == len(sources):
        sys.exit("give one --binary, --label (and --source, if any) per --data")
    columns = {}
    for data, binary, label, source in zip(args.data, args.binary, args.label, sources):
        comm = os.path.basename(binary)[:15]  # the kernel's name of the process
        counts = phases(data, binary, comm, None if source == "-" else source)
        total = sum(counts.values())
        if total == 0:
            sys.exit("no samples of the fused loop in {} for process {}".format(data, comm))
        columns[label + "_samples"] = pd.Series(counts).round()
        columns[label + "_share"] = pd.Series(counts) / total
        print("{}: {:.0f} samples in the loop".format(label, total), flush=True)
    frame = pd.DataFrame(columns).fillna(0.0)
    frame = frame.sort_values(args.label[-1] + "_samples", ascending=False)
    frame.loc["all of the loop"] = frame.sum()
    frame = frame.round(3)
    frame.index.name = "phase"
    frame.to_csv(args.out)
    name = os.path.splitext(os.path.basename(args.out))[0]
    benchmeta.write_meta(os.path.dirname(os.path.abspath(args.out)), name, started)
    print(frame.to_string())


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    sub = p.add_subparsers(dest="command", required=True)
    for name in ("record", "resume"):
        q = sub.add_parser(name, help="perf record of one resumed shear run" if name == "record"
                           else "one resumed shear run (what record samples)")
        q.add_argument("--liggghts", required=True)
        q.add_argument("--model", choices=["dry", "willett"], required=True)
        q.add_argument("--restart", required=True, help="a restart file of bench/paper.py's run of that model")
        q.add_argument("--scene", default="paper")
        q.add_argument("--steps", type=int, default=8000)
        q.add_argument("--nprocs", type=int, default=2)
        q.add_argument("--work", required=True, help="the run's directory")
        q.add_argument("--var", action="append", default=[], metavar="NAME=VALUE", help="a deck variable")
        if name == "record":
            q.add_argument("--data", required=True, help="the perf.data to write")
    q = sub.add_parser("table", help="the records' samples by phase")
    q.add_argument("--data", action="append", required=True, help="a perf.data (repeat, with --binary, --label)")
    q.add_argument("--binary", action="append", required=True, help="the LIGGGHTS executable it ran")
    q.add_argument("--label", action="append", required=True)
    q.add_argument("--source", action="append",
                   help="per --data: the directory of its build's fused_linear_pair.h, or - for the path in its "
                        "debug information (the default for all)")
    q.add_argument("--out", required=True, help="the CSV to write")
    args = p.parse_args(argv)
    {"record": record, "resume": resume, "table": table}[args.command](args)


if __name__ == "__main__":
    main()
