#!/usr/bin/env python3
"""Study 16: what fix neighlist/bonded (doc/fix_neighlist_bonded.md) saves in the Willett style's
shear stage: dry, Willett 42 nl with LIGGGHTS' list (neighlist_bonded=0) and Willett 42 nl with
the list cut (neighlist_bonded=1), on the same grains, on each number of ranks, in interleaved
rounds (the order alternates from round to round, so a drift of the machine falls on all sides).

Two starts: a settled packing of the deck (--packing, the shear stage from rest, as study 8c),
or restart files of a scene's runs in steady shear (--dry and --willett, as study 15; bench/paper.py
writes them with --restart-every). Per run: the wall time of the timed part (the shear before
its first output), grain-steps/s and the pairs listed at its end (LIGGGHTS' `Total # of
neighbors`, summed over the ranks); per round and number of ranks: each Willett variant's cost
over dry, the cut's speed-up, and whether the two Willett variants' last particle dumps are the
same to the byte (they must be: the cut removes only pairs without a force).

    /usr/bin/python3 bench/neighlist_cost.py --scene paper --packing P --var sector 45 --steps 3000
    /usr/bin/python3 bench/neighlist_cost.py --scene demo --dry R --willett R --name neighlist_cost_demo

Writes bench/results/NAME.csv (every run; NAME default neighlist_cost), NAME_ratios.csv (per
round) and NAME.meta.json.
"""
import argparse
import filecmp
import glob
import os
import re
import sys
import time

import pandas as pd

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "bench"))
import balance_cost  # noqa: E402
import benchmeta  # noqa: E402
import paper  # noqa: E402
import shear_speed  # noqa: E402

# LIGGGHTS' end-of-run statistics; the first is the timed part's (the output window follows).
NEIGHBOURS = re.compile(r"^Total # of neighbors = (\d+)", re.M)
VARIANTS = [("dry", "dry", {}), ("willett_full_list", "willett", {"neighlist_bonded": 0}),
            ("willett_cut_list", "willett", {"neighlist_bonded": 1})]


def last_dump(work):
    dumps = glob.glob(os.path.join(work, "out", "particles.*.dump"))
    return max(dumps, key=lambda p: int(p.split(".")[-2])) if dumps else None


def ratios(frame):
    """Per round and number of ranks: each Willett variant's cost per grain-step over dry's, the
    cut list's speed-up over the full one, and the pairs listed over dry's."""
    rows = []
    for (k, n), r in frame.groupby(["round", "nprocs"]):
        by = r.set_index("variant")
        row = {"round": k, "nprocs": n}
        for v in ("willett_full_list", "willett_cut_list"):
            row["{}_cost_over_dry".format(v)] = by.loc["dry", "grain_steps_per_s"] / by.loc[v, "grain_steps_per_s"]
            row["{}_pairs_over_dry".format(v)] = by.loc[v, "listed_pairs"] / by.loc["dry", "listed_pairs"]
        row["cut_speed_up"] = by.loc["willett_cut_list", "grain_steps_per_s"] / by.loc["willett_full_list",
                                                                                       "grain_steps_per_s"]
        row["same_last_dump"] = bool(by.loc["willett_cut_list", "same_last_dump"])
        rows.append(row)
    return pd.DataFrame(rows)


def timed_run(args, name, model, deck_vars, nprocs, restart, liggghts=None):
    """One timed run of a variant: from the packing (restart None) or resumed from `restart`;
    with `liggghts` (default args.liggghts)."""
    liggghts = os.path.abspath(liggghts or args.liggghts)
    work = os.path.join(args.work, "{}_{}".format(name, nprocs))
    model_vars = dict(paper.BY_NAME["willett_42nl"].variables if model == "willett" else {}, **deck_vars)
    if restart:
        row = balance_cost.resume(liggghts, restart, args.scene, args.steps, "yes", work, model,
                                  dict(model_vars, **args.deck_vars), nprocs)
    else:
        t_shear = args.steps * 6 / 5 * shear_speed.deck_dt()  # the timed part: up to the first output at 5/6
        (seconds, steps, grains), _ = shear_speed.deck(liggghts, os.path.abspath(args.packing),
                                                       t_shear, nprocs, model, args.scene, work=work,
                                                       **dict(model_vars, **args.deck_vars))
        row = dict(model=model, nprocs=nprocs, steps=steps, grains=grains, seconds=seconds,
                   grain_steps_per_s=grains * steps / seconds)
    log = open(os.path.join(work, "log.liggghts"), errors="replace").read()
    shear = log.find("in.splitbottom: shearing")
    row.update(variant=name, start=restart or os.path.abspath(args.packing),
               listed_pairs=int(NEIGHBOURS.findall(log, shear)[0]), last_dump=last_dump(work))
    return row


def run_rounds(args, variants, restarts, same_pairs):
    """args.rounds interleaved rounds of every (name, model, deck_vars) in `variants` on each of
    args.nprocs (the orders reversed every other round), each from restarts[model] (None: from
    args.packing); args.pause stopped meanwhile. For each (a, b) of `same_pairs`, b's rows say
    whether its last particle dump is a's, byte for byte (same_last_dump)."""
    rows = []
    for k in range(args.rounds):
        ranks = args.nprocs if k % 2 == 0 else args.nprocs[::-1]
        with benchmeta.paused(args.pause, args.pause_log):
            for n in ranks:
                for name, model, deck_vars in (variants if k % 2 == 0 else variants[::-1]):
                    restart = os.path.abspath(restarts[model]) if restarts[model] else None
                    row = timed_run(args, name, model, deck_vars, n, restart)
                    row["round"] = k
                    rows.append(row)
                    print("round {} {} on {} rank(s): {:.1f} s for {} steps ({:.3g} grain-steps/s), {} pairs "
                          "listed".format(k, name, n, row["seconds"], row["steps"], row["grain_steps_per_s"],
                                          row["listed_pairs"]), flush=True)
                dumps = {r["variant"]: r["last_dump"] for r in rows if r["round"] == k and r["nprocs"] == n}
                for a, b in same_pairs:
                    same = filecmp.cmp(dumps[a], dumps[b], shallow=False)
                    for r in rows:
                        if r["round"] == k and r["nprocs"] == n and r["variant"] == b:
                            r["same_last_dump"] = same
    return rows


def write_results(args, rows, ratios_of, started):
    """NAME.csv (every run), NAME_ratios.csv (ratios_of(frame): per round) and NAME.meta.json in
    args.out; prints the ratios and their medians per number of ranks."""
    frame = pd.DataFrame(rows).drop(columns=["last_dump"])
    frame.to_csv(os.path.join(args.out, args.name + ".csv"), index=False)
    per_round = ratios_of(frame)
    per_round.to_csv(os.path.join(args.out, args.name + "_ratios.csv"), index=False, float_format="%.4g")
    benchmeta.write_meta(args.out, args.name, started)
    print(per_round.to_string(index=False))
    print(per_round.groupby("nprocs").median(numeric_only=True).to_string())


def add_start_options(p):
    """Where the timed runs start, as run_rounds takes it."""
    p.add_argument("--packing", help="a settled packing of the scene (the deck's packing_dir/<scene>_sector<DEG>.data)")
    p.add_argument("--dry", help="restart file of a dry run in steady shear (run_info.json beside it)")
    p.add_argument("--willett", help="restart file of a Willett 42 nl run in steady shear")
    p.add_argument("--scene", default="paper")
    p.add_argument("--var", nargs=2, action="append", default=[], metavar=("NAME", "VALUE"),
                   help="a deck variable of every run (e.g. sector 45 for a packing of that sector)")
    p.add_argument("--steps", type=int, default=4000)
    p.add_argument("--rounds", type=int, default=3)
    p.add_argument("--nprocs", type=int, nargs="+", default=[1, 2])
    p.add_argument("--pause", help="pgrep -f pattern of processes to stop during each round")
    p.add_argument("--pause-log", help="say there when they were stopped (for bench/paper_cost.py --pause-log)")


def check_start_options(p, args):
    args.deck_vars = dict(args.var)
    if bool(args.packing) == bool(args.dry or args.willett) or bool(args.dry) != bool(args.willett):
        p.error("give --packing, or --dry and --willett")
    for path in (args.packing, args.dry, args.willett):
        if path and not os.path.exists(path):
            p.error("no such file {}".format(path))


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    add_start_options(p)
    benchmeta.add_run_options(p, ROOT, "bench_neighlist", "neighlist_cost")
    args = p.parse_args(argv)
    check_start_options(p, args)
    started = time.time()
    rows = run_rounds(args, VARIANTS, {"dry": args.dry, "willett": args.willett},
                      [("willett_full_list", "willett_cut_list")])
    write_results(args, rows, ratios, started)


if __name__ == "__main__":
    main()
