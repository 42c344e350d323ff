#!/usr/bin/env python3
"""Study 21: one build of this package against another (e.g. a change to the fused pair loop
against the commit before it), dry and Willett 42 nl, each resumed from the same restart file of
its run in steady shear, in interleaved rounds (the order rotated every round), on one number of
ranks. Per round: each model's speed-up of build B over build A and Willett over dry with each;
the medians over the rounds. Both builds must give the same trajectory when the change keeps the
bits: the last particle dumps of A and B are compared byte for byte.

Why a separate study: a change worth a few per cent is below the VM's spread between two runs
(10-50%), so A and B run alternately on the same grains and only ratios within a round count.

    /usr/bin/python3 bench/build_cost.py --a OLD/liggghts --b build/liggghts --dry R --willett R \\
        --var sector 45 --nprocs 2 --rounds 5 --name build_cost_X

(Build A: `git worktree add /var/tmp/wetgran/tree_A <commit>` and `cmake -S tree_A -B tree_A/build`.)
Writes bench/results/NAME.csv (every run), NAME_ratios.csv (per round) and NAME.meta.json.
"""
import argparse
import filecmp
import os
import sys
import time

import pandas as pd

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "bench"))
import balance_cost  # noqa: E402
import benchmeta  # noqa: E402
import neighlist_cost  # noqa: E402
import paper  # noqa: E402

MODELS = ("dry", "willett")


def one_run(args, build, model, restart):
    work = os.path.join(args.work, "{}_{}".format(build, model))
    model_vars = dict(paper.BY_NAME["willett_42nl"].variables) if model == "willett" else {}
    row = balance_cost.resume(os.path.abspath(getattr(args, build)), restart, args.scene, args.steps, "yes", work,
                              model, dict(model_vars, **args.deck_vars), args.nprocs)
    row.update(build=build, last_dump=neighlist_cost.last_dump(work))
    return row


def ratios(frame):
    """Per round: B's speed-up over A for each model, Willett over dry with each build."""
    seconds = frame.pivot_table(index="round", columns=["build", "model"], values="seconds")
    out = pd.DataFrame({"round": seconds.index})
    for model in MODELS:
        out["{}_speed_up_b_over_a".format(model)] = (seconds[("a", model)] / seconds[("b", model)]).values
    for build in ("a", "b"):
        out["willett_over_dry_{}".format(build)] = (seconds[(build, "willett")] / seconds[(build, "dry")]).values
    same = frame[frame["build"] == "b"].set_index(["round", "model"])["same_last_dump_as_a"]
    out["same_last_dumps"] = [bool(same.loc[k].all()) for k in seconds.index]
    return out


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--a", required=True, help="LIGGGHTS executable of build A (the reference)")
    p.add_argument("--b", required=True, help="LIGGGHTS executable of build B (the change)")
    p.add_argument("--dry", required=True, help="restart file of a dry run in steady shear (run_info.json beside)")
    p.add_argument("--willett", required=True, help="restart file of a Willett 42 nl run in steady shear")
    p.add_argument("--scene", default="paper")
    p.add_argument("--var", nargs=2, action="append", default=[], metavar=("NAME", "VALUE"),
                   help="a deck variable of every run (e.g. sector 45 for runs of that sector)")
    p.add_argument("--steps", type=int, default=2000)
    p.add_argument("--rounds", type=int, default=5)
    p.add_argument("--nprocs", type=int, default=2)
    p.add_argument("--pause", default="", help="pgrep -f pattern of processes to stop during each round")
    p.add_argument("--work", default=os.path.join(ROOT, "runs", "bench_build_cost"))
    p.add_argument("--name", default="build_cost")
    p.add_argument("--out", default=os.path.join(ROOT, "bench", "results"))
    args = p.parse_args(argv)
    args.deck_vars = dict(args.var)
    for exe in (args.a, args.b):
        if not os.access(exe, os.X_OK):
            p.error("not an executable: {}".format(exe))
    started = time.time()
    restarts = {"dry": os.path.abspath(args.dry), "willett": os.path.abspath(args.willett)}
    variants = [(build, model) for model in MODELS for build in ("a", "b")]
    rows = []
    for k in range(args.rounds):
        order = variants[k % len(variants):] + variants[:k % len(variants)]
        with benchmeta.paused(args.pause):
            done = {}
            for build, model in order:
                row = one_run(args, build, model, restarts[model])
                row["round"] = k
                done[(build, model)] = row
                print("round {} build {} {}: {:.2f} s for {} steps ({:.3g} grain-steps/s)".format(
                    k, build, model, row["seconds"], row["steps"], row["grain_steps_per_s"]), flush=True)
        for model in MODELS:
            done[("b", model)]["same_last_dump_as_a"] = filecmp.cmp(
                done[("a", model)]["last_dump"], done[("b", model)]["last_dump"], shallow=False)
        rows.extend(done.values())
    frame = pd.DataFrame(rows).drop(columns=["last_dump"])
    frame.to_csv(os.path.join(args.out, args.name + ".csv"), index=False)
    per_round = ratios(frame)
    per_round.to_csv(os.path.join(args.out, args.name + "_ratios.csv"), index=False, float_format="%.4g")
    benchmeta.write_meta(args.out, args.name, started)
    print(per_round.to_string(index=False))
    print("medians:\n" + per_round.median(numeric_only=True).drop("round").to_string())


if __name__ == "__main__":
    main()
