#!/usr/bin/env python3
"""Study 19: the work of each model counted, not timed: instructions per grain-step of the shear
stage under valgrind's callgrind (counts only inside LAMMPS' Verlet::run, i.e. the steps, not the
set-up), dry against Willett 42 nl with its list cut (fix neighlist/bonded) and with LIGGGHTS'
list, each resumed from a restart file of its run in steady shear, on 1 rank.

Why: this VM's wall times of one run move by 10-50% from minute to minute (studies 8, 13, 16c),
more than the model/dry ratio asked of the Willett style is allowed to exceed 1. An instruction
count is the same in every repetition; it leaves out the waits for memory, which is why the
timed studies stay the measure, but it says which part of a ratio is work the model adds.
With --steps S each run does about S steps plus one output interval (0.002 s); a run of the
paper cell's 45 degree sector (18,680 grains) takes ~3 minutes per 1,000 steps under callgrind.

    /usr/bin/python3 bench/work_count.py --dry R --willett R --var sector 45 --steps 2000

valgrind (3.19) cannot run the AVX-512 code of a `-march=native` build (the default on this
machine: SIGILL in the fused pair loop): count with a build configured without it, e.g.
`cmake -S . -B /var/tmp/wetgran/build_cg -DWETGRAN_HAS_MARCH_NATIVE=OFF` and
`--liggghts /var/tmp/wetgran/build_cg/liggghts`.

Writes bench/results/NAME.csv (per variant: instructions per grain-step without the window's
dump, and by what they are for) and NAME.meta.json (NAME default work_count).
"""
import argparse
import os
import re
import shutil
import stat
import subprocess
import sys
import time

import pandas as pd

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "bench"))
import benchmeta  # noqa: E402
import paper  # noqa: E402
import shear_speed  # noqa: E402
import splitbottom_runs  # noqa: E402

VARIANTS = [("dry", "dry", {}), ("willett_cut_list", "willett", {"neighlist_bonded": 1}),
            ("willett_full_list", "willett", {"neighlist_bonded": 0})]
DT_OUT = 0.002  # the output interval of the counted window: one dump, as in every run
# shear_speed's groups, the models' helpers of this package (wetgran::, not inlined) with the
# models, and the output window's dump apart: one dump in every run, but not of the same size (a
# Willett run writes its bridges too).
OUTPUT = "output: the window's dump"
(MODELS, MODEL_PATTERN), *REST = shear_speed.PROFILE_GROUPS
GROUPS = ([(MODELS, MODEL_PATTERN + r"|wetgran::")] + REST[:-1]
          + [(OUTPUT, r"printf|hack_digit|__mpn_|Dump|_IO_|fwrite|write"), REST[-1]])
ANNOTATED = re.compile(r"^\s*([\d,]+)\s+\([\s\d.]+%\)\s+(\S.*?)(?:\s+\[(\S+)\])?\s*$")


def wrapper(work, liggghts, out_file):
    """A launcher that runs LIGGGHTS under callgrind, counting only the time-stepping."""
    path = os.path.join(work, "liggghts_under_callgrind")
    with open(path, "w") as f:
        f.write("#!/bin/sh\nexec valgrind --tool=callgrind --callgrind-out-file={} --collect-atstart=no "
                "'--toggle-collect=LAMMPS_NS::Verlet::run(int)' {} \"$@\"\n".format(out_file, liggghts))
    os.chmod(path, os.stat(path).st_mode | stat.S_IEXEC)
    return path


def group_counts(annotated):
    """callgrind_annotate's per-function instruction counts (its text) summed by GROUPS."""
    totals = {name: 0 for name, _ in GROUPS}
    for line in annotated.splitlines():
        m = ANNOTATED.match(line)
        if not m or "PROGRAM TOTALS" in line:
            continue
        count, symbol, dso = int(m.group(1).replace(",", "")), m.group(2), os.path.basename(m.group(3) or "")
        for name, pattern in GROUPS:
            if re.search(pattern, dso if pattern.startswith("^") else symbol):
                totals[name] += count
                break
    return totals


def by_group(out_file):
    return group_counts(subprocess.run(["callgrind_annotate", "--threshold=100", out_file], stdout=subprocess.PIPE,
                                       text=True, check=True).stdout)


def count(args, name, model, deck_vars, restart):
    work = os.path.join(args.work, name)
    os.makedirs(work, exist_ok=True)
    out_file = os.path.join(work, "callgrind.out")
    dt_frac = paper.step_fraction_of(os.path.dirname(restart))
    dt = shear_speed.deck_dt(dt_frac=dt_frac)
    start = splitbottom_runs.restart_step(restart)
    n_out = round(DT_OUT / dt)
    intervals = -(-(start + args.steps) // n_out)  # ceil: the timed part ends on an output step
    model_vars = dict(paper.BY_NAME["willett_42nl"].variables, **deck_vars) if model == "willett" else {}
    # the deck counts t_shear in output intervals (shear.in: n_before), each of n_out steps
    variables = dict(scene=args.scene, model=model, resume=1, restart_file=restart, out=os.path.join(work, "out"),
                     dt_out=DT_OUT, t_avg=DT_OUT, t_shear=(intervals + 1) * DT_OUT,
                     dt_frac="{:.17g}".format(dt_frac), **dict(model_vars, **args.deck_vars))
    log = os.path.join(work, "log.liggghts")
    if args.reuse and os.path.exists(out_file) and os.path.exists(log):  # counted before: read it again
        text = open(log, errors="replace").read()
    else:
        text, _ = splitbottom_runs.run(wrapper(work, os.path.abspath(args.liggghts), out_file), work, variables, 1)
    shear = splitbottom_runs.shear_loops(text)
    grain_steps = sum(steps * grains for _, steps, grains in shear)
    groups = by_group(out_file)
    total = sum(groups.values())
    stepping = total - groups[OUTPUT]
    row = {"variant": name, "model": model, "start_step": start, "steps": sum(s for _, s, _ in shear),
           "grains": shear[0][2], "instructions": total, "per_grain_step": stepping / grain_steps}
    row.update({"{} per grain-step".format(g): v / grain_steps for g, v in groups.items()})
    return row


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--dry", required=True, help="restart file of a dry run in steady shear (run_info.json beside)")
    p.add_argument("--willett", required=True, help="restart file of a Willett 42 nl run in steady shear")
    p.add_argument("--scene", default="paper")
    p.add_argument("--var", nargs=2, action="append", default=[], metavar=("NAME", "VALUE"),
                   help="a deck variable of every run (e.g. sector 45 for runs of that sector)")
    p.add_argument("--steps", type=int, default=2000)
    p.add_argument("--variants", default=",".join(v for v, _, _ in VARIANTS))
    benchmeta.add_run_options(p, ROOT, "bench_work_count", "work_count")
    p.add_argument("--reuse", action="store_true",
                   help="take a variant's count from its work directory when a run there finished (resumable)")
    args = p.parse_args(argv)
    args.deck_vars = dict(args.var)
    if not shutil.which("valgrind") or not shutil.which("callgrind_annotate"):
        p.error("no valgrind: apt-get install valgrind")
    chosen = args.variants.split(",")
    unknown = [v for v in chosen if v not in [name for name, _, _ in VARIANTS]]
    if unknown:
        p.error("unknown variant(s) {}".format(", ".join(unknown)))
    started = time.time()
    restarts = {"dry": os.path.abspath(args.dry), "willett": os.path.abspath(args.willett)}
    rows = []
    for name, model, deck_vars in VARIANTS:
        if name in chosen:
            rows.append(count(args, name, model, deck_vars, restarts[model]))
            print("{}: {:.0f} instructions per grain-step (the dump apart) over {} steps".format(
                name, rows[-1]["per_grain_step"], rows[-1]["steps"]), flush=True)
    frame = pd.DataFrame(rows)
    if "dry" in chosen:
        frame["over_dry"] = frame["per_grain_step"] / frame.loc[frame["variant"] == "dry", "per_grain_step"].iloc[0]
    frame.to_csv(os.path.join(args.out, args.name + ".csv"), index=False, float_format="%.6g")
    benchmeta.write_meta(args.out, args.name, started)
    print(frame.to_string(index=False))


if __name__ == "__main__":
    main()
