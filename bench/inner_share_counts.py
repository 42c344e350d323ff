#!/usr/bin/env python3
"""Study 39: what fix neighlist/bonded's inner list holds and how often it is made, for several
inner skins and inner_steps, in Willett 42 nl's steady shear (resumed from a restart file of a
bench/paper.py run): the pairs in the inner list at its last making (both ranks; the places the
fused pair loop walks every step), and the inner lists made in the timed run (both ranks). The
inner list changes no force (doc/fix_neighlist_bonded.md): these counts say what a setting
costs, bench/build_cost.py times it.

    /usr/bin/python3 bench/inner_share_counts.py --willett R/willett_42nl_s15485863/restart.1 \\
        --config 0.10 0 --config 0.03 300 --work W --out bench/results

The runs show the fix's vector as thermo columns (a copy of inputs/ with shear.in's model_thermo
set): one collective sum per thermo line, so their wall times are not this study's.
"""
import argparse
import os
import re
import shutil
import sys
import time

import pandas as pd

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "bench"))
import balance_cost  # noqa: E402
import benchmeta  # noqa: E402
import paper  # noqa: E402

COLUMNS = "f_bonded_list[1] f_bonded_list[2] f_bonded_list[3] f_bonded_list[4]"


def inputs_with_counts(work):
    """A copy of inputs/ whose shear stage prints the fix's four values as thermo columns (and of
    meshes/ beside it, which the deck reads from there)."""
    tree = os.path.join(work, "tree")
    shutil.rmtree(tree, ignore_errors=True)
    for part in ("inputs", "meshes"):
        shutil.copytree(os.path.join(ROOT, part), os.path.join(tree, part))
    copy = os.path.join(tree, "inputs")
    shear = os.path.join(copy, "splitbottom", "shear.in")
    text = open(shear).read()
    line = 'variable model_thermo string ""'
    if line not in text:
        sys.exit("inputs/splitbottom/shear.in has no line '{}' to set".format(line))
    open(shear, "w").write(text.replace(line, 'variable model_thermo string "{}"'.format(COLUMNS)))
    return copy


def first_loop_counts(log):
    """The fix's four values on the last thermo line of the first run (the timed one)."""
    rows, seen = [], set()
    for line in log.splitlines():
        if not re.match(r"^\s+\d+\s+\S+\s+\S+\s+\d+\s", line):
            continue
        fields = line.split()
        if fields[0] in seen:  # the next run starts at the last step again
            break
        seen.add(fields[0])
        rows.append(fields)
    if not rows:
        sys.exit("no thermo lines in the run's log")
    listed, kept, inner, made = (float(v) for v in rows[-1][-4:])
    return dict(listed_pairs=listed, kept_pairs=kept, inner_pairs=inner, inner_lists_made=made)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--liggghts", default=os.path.join(ROOT, "build", "liggghts"))
    p.add_argument("--willett", required=True, help="restart file of a Willett 42 nl run in steady shear")
    p.add_argument("--config", nargs=2, action="append", required=True, metavar=("INNER_SKIN_FRAC", "INNER_STEPS"))
    p.add_argument("--steps", type=int, default=4000)
    p.add_argument("--scene", default="paper")
    p.add_argument("--nprocs", type=int, default=2)
    p.add_argument("--work", default=os.path.join(ROOT, "runs", "bench_inner_share"))
    p.add_argument("--out", default=os.path.join(ROOT, "bench", "results"))
    p.add_argument("--name", default="inner_share_counts")
    args = p.parse_args(argv)
    started = time.time()
    os.makedirs(args.work, exist_ok=True)
    os.makedirs(args.out, exist_ok=True)
    inputs = inputs_with_counts(os.path.abspath(args.work))
    rows = []
    for skin, steps in args.config:
        work = os.path.join(os.path.abspath(args.work), "s{}_n{}".format(skin, steps))
        row = balance_cost.resume(os.path.abspath(args.liggghts), os.path.abspath(args.willett), args.scene,
                                  args.steps, "yes", work, model="willett", nprocs=args.nprocs,
                                  model_vars=dict(paper.BY_NAME["willett_42nl"].variables, here=inputs,
                                                  inner_skin_frac=skin, inner_steps=steps))
        counts = first_loop_counts(open(os.path.join(work, "log.liggghts")).read())
        rows.append(dict(inner_skin_frac=float(skin), inner_steps=int(steps), steps=row["steps"], **counts))
        rows[-1]["steps_between_makings_per_rank"] = args.nprocs * row["steps"] / counts["inner_lists_made"]
        print("inner_skin_frac {} inner_steps {}: {:.0f} pairs in the inner list, made {:.0f} times".format(
            skin, steps, counts["inner_pairs"], counts["inner_lists_made"]), flush=True)
    frame = pd.DataFrame(rows)
    frame.to_csv(os.path.join(args.out, args.name + ".csv"), index=False)
    benchmeta.write_meta(args.out, args.name, started)
    print(frame.to_string(index=False))


if __name__ == "__main__":
    main()
