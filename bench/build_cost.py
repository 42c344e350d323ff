#!/usr/bin/env python3
"""Study 21: one build of this package against another (e.g. a change to the fused pair loop
against the commit before it; or one deck against another, --inputs-a/--inputs-b), dry and
Willett 42 nl, each resumed from the same restart file of its run in steady shear (or both from
a settled packing), in interleaved rounds (the order rotated every round) on each number of
ranks. Per round and number of ranks: each model's speed-up of build B over build A and Willett
over dry with each, per grain-step and per interacting pair (the touching pairs and bridges on
the gap of each run's last contact dump: Willett's physics has pairs that dry has not); the
medians over the rounds. Both builds must give the same trajectory when
the change keeps the bits: the last particle dumps of A and B are compared byte for byte. A
change of the contact history's layout keeps the bits but not the restart files: --willett-b
gives B its own file of the same state.

Why a separate study: a change worth a few per cent is below the VM's spread between two runs
(10-50%), so A and B run alternately on the same grains and only ratios within a round count.

    /usr/bin/python3 bench/build_cost.py --a OLD/liggghts --b build/liggghts --dry R --willett R \\
        --var sector 45 --steps 2000 --nprocs 2 --rounds 5 --name build_cost_X

(Build A: `git worktree add /var/tmp/wetgran/tree_A <commit>` and `cmake -S tree_A -B tree_A/build`.)
Writes bench/results/NAME.csv (every run), NAME_ratios.csv (per round) and NAME.meta.json.
"""
import argparse
import filecmp
import os
import sys
import time


ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "bench"))
import pandas as pd  # noqa: E402

import benchmeta  # noqa: E402
import neighlist_cost  # noqa: E402
import pair_work  # noqa: E402
import paper  # noqa: E402

MODELS = ("dry", "willett")
BUILDS = ("a", "b")


def ratios(frame):
    """Per round and number of ranks: B's speed-up over A for each model, Willett over dry with
    each build, and whether B's last dumps are A's."""
    seconds = frame.pivot_table(index=["round", "nprocs"], columns=["build", "model"], values="seconds")
    out = seconds.index.to_frame(index=False)
    for model in MODELS:
        out["{}_speed_up_b_over_a".format(model)] = (seconds[("a", model)] / seconds[("b", model)]).values
    pairs = frame.assign(pairs=frame["touching_pairs"] + frame["gap_pairs"]).pivot_table(
        index=["round", "nprocs"], columns=["build", "model"], values="pairs")
    for build in BUILDS:
        over = seconds[(build, "willett")] / seconds[(build, "dry")]
        out["willett_over_dry_{}".format(build)] = over.values
        # per interacting pair (touching or a bridge on the gap): the loop's overhead without the
        # pairs that Willett's physics adds
        out["willett_over_dry_per_pair_{}".format(build)] = (
            over * pairs[(build, "dry")] / pairs[(build, "willett")]).values
    same = frame[frame["build"] == "b"].groupby(["round", "nprocs"])["same_last_dump_as_a"].all()
    out["same_last_dumps"] = [bool(same.loc[k]) for k in seconds.index]
    return out


def run_round(args, k, nprocs, restarts):
    """Every build and model once, in an order rotated with k."""
    variants = [(build, model) for model in MODELS for build in BUILDS]
    done = {}
    if args.core is not None:
        # Children inherit the affinity (the 1-rank runs are not under mpirun).
        os.sched_setaffinity(0, {args.core})
    for build, model in variants[k % len(variants):] + variants[:k % len(variants)]:
        model_vars = dict(paper.BY_NAME["willett_42nl"].variables) if model == "willett" else {}
        inputs = getattr(args, "inputs_" + build)
        if inputs:
            model_vars["here"] = os.path.abspath(inputs)
        restart = restarts[(build, model)]
        row = neighlist_cost.timed_run(args, "{}_{}".format(build, model), model, model_vars, nprocs, restart,
                                       liggghts=getattr(args, build))
        # The work the step had: what the last contact dump holds (willett_over_dry_per_pair).
        row["touching_pairs"], row["gap_pairs"] = pair_work.last_counts(os.path.dirname(row["last_dump"]))
        row.update(build=build, round=k)
        done[(build, model)] = row
        print("round {} build {} {} on {} rank(s): {:.2f} s for {} steps ({:.3g} grain-steps/s)".format(
            k, build, model, nprocs, row["seconds"], row["steps"], row["grain_steps_per_s"]), flush=True)
    for model in MODELS:
        done[("b", model)]["same_last_dump_as_a"] = filecmp.cmp(
            done[("a", model)]["last_dump"], done[("b", model)]["last_dump"], shallow=False)
    return list(done.values())


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--a", required=True, help="LIGGGHTS executable of build A (the reference)")
    p.add_argument("--b", required=True, help="LIGGGHTS executable of build B (the change)")
    neighlist_cost.add_start_options(p)
    p.add_argument("--inputs-a", help="the decks of build A (an inputs/ directory, e.g. of a git worktree; "
                                       "default: this checkout's)")
    p.add_argument("--inputs-b", help="the decks of build B (default: this checkout's)")
    p.add_argument("--willett-b",
                   help="build B's restart file of --willett's state, for a B whose contact history has another "
                        "layout (LIGGGHTS resumes only its own): the same step of a run of the same trajectory")
    p.add_argument("--core", type=int,
                   help="pin every run to this core (1 rank; with many short rounds, compare the "
                        "fastest runs: see bench/notes/build_cost_cohesion_blocks.md)")
    p.add_argument("--work", default=os.path.join(ROOT, "runs", "bench_build_cost"))
    p.add_argument("--name", default="build_cost")
    p.add_argument("--out", default=os.path.join(ROOT, "bench", "results"))
    args = p.parse_args(argv)
    neighlist_cost.check_start_options(p, args)
    if args.core is not None:
        args.nprocs = [1]
    for exe in (args.a, args.b):
        if not os.access(exe, os.X_OK):
            p.error("not an executable: {}".format(exe))
    for inputs in (args.inputs_a, args.inputs_b):
        if inputs and not os.path.isfile(os.path.join(inputs, "in.splitbottom")):
            p.error("no in.splitbottom in {}".format(inputs))
    started = time.time()
    os.makedirs(args.out, exist_ok=True)  # (its tables are written after the rounds: not lost then)
    if args.willett_b and not args.willett:
        p.error("--willett-b goes with --willett")
    paths = {("a", "dry"): args.dry, ("b", "dry"): args.dry, ("a", "willett"): args.willett,
             ("b", "willett"): args.willett_b or args.willett}
    restarts = {key: os.path.abspath(path) if path else None for key, path in paths.items()}
    rows = []
    for k in range(args.rounds):
        with benchmeta.paused(args.pause, args.pause_log):
            for nprocs in args.nprocs:
                rows += run_round(args, k, nprocs, restarts)
    neighlist_cost.write_results(args, rows, ratios, started)
    write_fastest(args, pd.DataFrame(rows))


def fastest_runs(frame):
    """The fastest run of each build and model and their ratio: on a VM whose speed jumps
    between runs (2.4x here, for minutes at a time), the fastest of many short runs is the
    least disturbed estimate of each build's cost."""
    fastest = frame.groupby(["nprocs", "model", "build"])["seconds"].min().unstack("build")
    fastest["speed_up_b_over_a"] = fastest["a"] / fastest["b"]
    fastest["runs"] = frame.groupby(["nprocs", "model"])["round"].nunique()
    return fastest.reset_index()


def write_fastest(args, frame):
    """NAME_fastest.csv in args.out, printed too."""
    fastest = fastest_runs(frame)
    fastest.to_csv(os.path.join(args.out, args.name + "_fastest.csv"), index=False, float_format="%.4g")
    print("fastest runs (s):")
    print(fastest.to_string(index=False, float_format="%.4g"))


if __name__ == "__main__":
    main()
