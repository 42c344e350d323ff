#!/usr/bin/env python3
"""Study 13: are the machine's cores equal? Memory latency and arithmetic speed of each core,
alone and with the other core busy, to tell a rank that does more work from a rank on a slower
core (study 8d: one rank's pair loop took 1.6x the other's samples for the same contacts).

A small C kernel (compiled here with the system's cc) walks a random cyclic permutation
(Sattolo's algorithm: one cycle through every element, so each load depends on the last and
prefetchers cannot guess it) of working sets from L1 to DRAM size, pinned to one core with
os.sched_setaffinity; a second kernel times a chain of dependent floating-point additions.
Each case is repeated and the median kept.

    /usr/bin/python3 bench/core_memory.py [--pause PATTERN]

--pause stops the processes whose command line matches PATTERN (pgrep -f) for the measurement
(SIGSTOP, then SIGCONT, also on error), e.g. a long run sharing the cores.
Writes bench/results/core_memory.csv and core_memory.meta.json.
"""
import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time

import pandas as pd

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import benchmeta  # noqa: E402

KERNEL_C = r"""
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
static double now(void) { struct timespec t; clock_gettime(CLOCK_MONOTONIC, &t); return t.tv_sec + 1e-9 * t.tv_nsec; }
int main(int argc, char **argv) {
    long n = atol(argv[2]), loads = atol(argv[3]);
    if (argv[1][0] == 'f') {                       /* dependent additions: the core's arithmetic */
        volatile double s = 0.0; double t0 = now();
        for (long i = 0; i < loads; i++) s += 1e-9 * i;
        printf("%.6e\n", (now() - t0) / loads); return 0;
    }
    long *next = malloc(n * sizeof(long));
    for (long i = 0; i < n; i++) next[i] = i;
    srand(15485863);
    for (long i = n - 1; i > 0; i--) {             /* Sattolo: a single cycle */
        long j = ((long)rand() * RAND_MAX + rand()) % i;
        long t = next[i]; next[i] = next[j]; next[j] = t;
    }
    long k = 0;
    for (long i = 0; i < n; i++) k = next[k];      /* warm the caches */
    double t0 = now();
    for (long i = 0; i < loads; i++) k = next[k];
    double dt = now() - t0;
    printf("%.6e %ld\n", dt / loads, k & 1);
    return 0;
}
"""

SIZES_KIB = [16, 256, 1024, 4096, 32768, 131072]


def build(workdir):
    src, exe = os.path.join(workdir, "kernel.c"), os.path.join(workdir, "kernel")
    with open(src, "w") as f:
        f.write(KERNEL_C)
    subprocess.run(["cc", "-O2", "-o", exe, src], check=True)
    return exe


def start(exe, core, kind, kib, loads):
    n = max(16, kib * 1024 // 8)
    return subprocess.Popen([exe, kind, str(n), str(loads)], stdout=subprocess.PIPE, text=True,
                            preexec_fn=lambda: os.sched_setaffinity(0, {core}))


def seconds_per_op(proc):
    out, _ = proc.communicate()
    if proc.returncode != 0:
        raise RuntimeError("kernel failed")
    return float(out.split()[0])


def measure(exe, kind, kib, loads, cores, repeats):
    """Median time per operation on each core of `cores`, which run at the same time."""
    times = {c: [] for c in cores}
    for _ in range(repeats):
        procs = {c: start(exe, c, kind, kib, loads) for c in cores}
        for c, p in procs.items():
            times[c].append(seconds_per_op(p))
    return {c: statistics.median(t) for c, t in times.items()}


def one_round(exe, args, cores, round_no, minute):
    """Every kernel on each core alone, then on all cores at once; the paused processes (if any)
    are stopped for this round only."""
    rows = []
    with benchmeta.paused(args.pause):
        cases = [("flops", 0)] + [("latency", int(kib)) for kib in args.sizes.split(",")]
        for kind, kib in cases:
            for together in (False, True):
                if together:
                    per_core = measure(exe, kind[0], kib, args.loads, cores, args.repeats)
                else:
                    per_core = {c: measure(exe, kind[0], kib, args.loads, [c], args.repeats)[c] for c in cores}
                row = {"round": round_no, "minute": round(minute, 1), "kernel": kind,
                       "working_set_KiB": kib if kind == "latency" else "",
                       "cores_busy": len(cores) if together else 1}
                for c in cores:
                    row["core{}_ns".format(c)] = round(per_core[c] * 1e9, 3)
                row["slowest_over_fastest"] = round(max(per_core.values()) / min(per_core.values()), 3)
                row["slowest_core"] = max(per_core, key=per_core.get)
                rows.append(row)
                print(", ".join("{}={}".format(k, v) for k, v in row.items()), flush=True)
    return rows


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--rounds", type=int, default=1, help="the whole measurement again, --gap seconds apart")
    ap.add_argument("--gap", type=float, default=60.0)
    ap.add_argument("--loads", type=int, default=20_000_000)
    ap.add_argument("--sizes", default=",".join(map(str, SIZES_KIB)), help="working sets in KiB, comma-separated")
    ap.add_argument("--pause", help="pgrep -f pattern of processes to stop during the measurement")
    ap.add_argument("--out", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "results"))
    args = ap.parse_args(argv)
    started = time.time()
    cores = sorted(os.sched_getaffinity(0))
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        exe = build(tmp)
        for r in range(args.rounds):
            if r:
                time.sleep(args.gap)
            rows += one_round(exe, args, cores, r, (time.time() - started) / 60.0)
    os.makedirs(args.out, exist_ok=True)
    pd.DataFrame(rows).to_csv(os.path.join(args.out, "core_memory.csv"), index=False)
    benchmeta.write_meta(args.out, "core_memory", started)
    print("wrote", os.path.join(args.out, "core_memory.csv"))


if __name__ == "__main__":
    main()
