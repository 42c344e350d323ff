#!/usr/bin/env python3
"""Slabs cut at equal grain counts (`zbalance yes`, the default) against slabs re-cut at equal
measured work (`zbalance work`), on 2 ranks, from a restart file of a run in its steady shear:
the shear stage resumed for --steps steps in each mode, in interleaved rounds.

Why from a restart file: `zbalance work` measures each rank's work over its first 2,000 steps and
then every 10,000; from a settled packing those intervals see the start of the shear, not the
flow the run spends its time in (doc/periodic_sector.md).

    /usr/bin/python3 bench/balance_cost.py --restart runs/paper/paper/dry_s15485863/restart.1 \
        --scene paper --steps 24700 --rounds 2

Writes bench/results/balance_cost.csv (every run) and balance_cost.meta.json.
"""
import argparse
import os
import sys
import time

import pandas as pd

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "bench"))
import benchmeta  # noqa: E402
import paper  # noqa: E402
import shear_speed  # noqa: E402
import splitbottom_runs  # noqa: E402


def resume(liggghts, restart, scene, steps, zbalance, work, model="dry", model_vars=None, nprocs=2, dt_out=0.01):
    """The shear stage resumed from `restart` for about `steps` steps (to the next whole output
    interval of dt_out, 0.01 s), with a last window of output after the timed part; at the step of
    the run that wrote it (its run_info.json, beside it). `model` and `model_vars` (the deck's
    variables of the case, e.g. Vb) must be those of that run."""
    dt_frac = paper.step_fraction_of(os.path.dirname(restart))
    dt = shear_speed.deck_dt(dt_frac=dt_frac)
    start = splitbottom_runs.restart_step(restart)
    n_out = round(dt_out / dt)
    intervals = -(-(start + steps) // n_out)  # ceil
    variables = dict(scene=scene, model=model, resume=1, restart_file=restart, out=os.path.join(work, "out"),
                     dt_out=dt_out, t_avg=dt_out, t_shear=(intervals + 1) * n_out * dt, zbalance=zbalance,
                     dt_frac="{:.17g}".format(dt_frac), **(model_vars or {}))
    text, _ = splitbottom_runs.run(liggghts, work, variables, nprocs)
    seconds, timed_steps, grains = splitbottom_runs.shear_loops(text)[0]
    return dict(model=model, nprocs=nprocs, zbalance=zbalance, start_step=start, steps=timed_steps, grains=grains,
                seconds=seconds, grain_steps_per_s=grains * timed_steps / seconds)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--restart", required=True,
                   help="a restart file of the shear stage, its run_info.json beside it (bench/paper.py writes them)")
    p.add_argument("--scene", default="paper")
    p.add_argument("--steps", type=int, default=24700)
    p.add_argument("--rounds", type=int, default=2)
    p.add_argument("--liggghts", default=os.path.join(ROOT, "build", "liggghts"))
    p.add_argument("--out", default=os.path.join(ROOT, "bench", "results"))
    args = p.parse_args(argv)
    started = time.time()
    rows = []
    work = os.path.join(ROOT, "runs", "bench_balance")
    for k in range(args.rounds):
        for mode in ("yes", "work") if k % 2 == 0 else ("work", "yes"):
            row = resume(os.path.abspath(args.liggghts), os.path.abspath(args.restart), args.scene, args.steps,
                         mode, os.path.join(work, mode))
            row["round"] = k
            rows.append(row)
            print("round {} zbalance {}: {:.1f} s for {} steps ({:.3g} grain-steps/s)".format(
                k, mode, row["seconds"], row["steps"], row["grain_steps_per_s"]), flush=True)
    frame = pd.DataFrame(rows)
    by_round = frame.pivot(index="round", columns="zbalance", values="seconds")
    frame["speed_up_work_vs_yes_in_round"] = frame["round"].map(by_round["yes"] / by_round["work"])
    frame.to_csv(os.path.join(args.out, "balance_cost.csv"), index=False)
    benchmeta.write_meta(args.out, "balance_cost", started)
    print(frame.to_string(index=False))


if __name__ == "__main__":
    main()
