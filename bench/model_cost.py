#!/usr/bin/env python3
"""Cost of each contact model in the same settled split-bottom packing, measured as ratios in
one run: interleaved rounds of short shear runs (default 0.02 s of the demo scene, about 2,500
steps) for every model on one core, the best loop time of each (and the spread between rounds);
the time per pair; and 1 against 2 MPI ranks (with the contacts and drag at the end of the
first stage, which must agree to within the divergence of round-off).

    /usr/bin/python3 bench/model_cost.py --packing runs/packings/demo_sector360.data [--sector 360] [--rounds 3]

The packing must belong to the scene and sector (written by `in.splitbottom -var scene demo
-var sector S`). Writes bench/results/model_cost.csv (best), model_cost_all.csv and .png.
"""
import argparse
import os
import re
import sys
import time

import pandas as pd

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "bench"))
import benchmeta  # noqa: E402
import splitbottom_runs  # noqa: E402

CONFIGS = [("dry", {}), ("linear_irreversible", {}), ("willett", {"Vb": 4.2e-12}),
           ("willett", {"Vb": 42e-12}), ("willett", {"Vb": 130e-12}), ("sjkr", {}), ("easo", {}),
           ("luding", {}), ("willett_migration", {})]
TWO_RANKS = ("dry", "willett_Vb42", "willett_migration")


def config_name(model, extra):
    return model + "".join("_{}{:g}".format(k, v * 1e12) for k, v in extra.items())


THERMO = re.compile(r"^\s+(\d+)\s+([-\d.e+]+)\s+([-\d.e+]+)\s+(\d+)\s+(\d+)\s+([-\d.e+]+)(?:[ \t]+[-\d.e+]+)*[ \t]*$", re.M)


def run(liggghts, packing, work, model, extra, nprocs, t_shear, sector):
    name = config_name(model, extra)
    out = os.path.join(work, "{}_np{}".format(name, nprocs))
    variables = dict(model=model, fill=0, packing=os.path.abspath(packing), out=out, t_shear=t_shear,
                     t_avg=t_shear / 2, dt_out=t_shear / 2, sector=sector, **extra)
    text, loops = splitbottom_runs.run(liggghts, work, variables, nprocs)
    neighs = re.findall(r"Ave neighs/atom = ([\d.e+-]+)", text)
    seconds, steps, atoms = loops[0]  # before the dumps
    # The physics at the end of the first stage (contacts of free grains, drag of the ring): the
    # same on 1 and 2 ranks to within the divergence of round-off.
    thermo = [m for m in THERMO.findall(text) if int(m[0]) == steps]
    contacts, drag = (int(thermo[0][4]), float(thermo[0][5])) if thermo else (None, None)
    return {"config": name, "model": model, "nprocs": nprocs, "seconds": seconds, "steps": steps,
            "contacts_at_end": contacts, "drag_at_end": drag,
            "grains": atoms, "neighbours_per_grain": float(neighs[0]) if neighs else None,
            "us_per_grain_step": 1e6 * seconds * nprocs / (steps * atoms)}


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--packing", required=True)
    p.add_argument("--sector", type=float, default=360, help="the packing's sector (360: full ring)")
    p.add_argument("--liggghts", default=os.path.join(ROOT, "build", "liggghts"))
    p.add_argument("--rounds", type=int, default=2)
    p.add_argument("--t-shear", type=float, default=0.02)
    p.add_argument("--out", default=os.path.join(ROOT, "bench", "results"))
    p.add_argument("--configs", default="all",
                   help="comma-separated configurations (dry, willett_Vb42, willett_migration, ...; "
                        "dry is always run: the ratios are to it)")
    p.add_argument("--name", default="model_cost", help="stem of the files written")
    args = p.parse_args(argv)
    configs = CONFIGS
    if args.configs != "all":
        wanted = set(args.configs.split(",")) | {"dry"}
        configs = [c for c in CONFIGS if config_name(*c) in wanted]
        unknown = wanted - {config_name(*c) for c in CONFIGS}
        if unknown:
            p.error("unknown configurations {} (known: {})".format(
                ", ".join(sorted(unknown)), ", ".join(config_name(*c) for c in CONFIGS)))
    started = time.time()
    os.makedirs(args.out, exist_ok=True)
    work = os.path.join(ROOT, "runs", "bench_model_cost")  # dumps and meshes: not kept in git
    os.makedirs(work, exist_ok=True)
    rows = []
    for k in range(args.rounds):  # interleaved: every model once per round
        for model, extra in configs:
            rows.append(dict(run(args.liggghts, args.packing, work, model, extra, 1, args.t_shear, args.sector), round=k))
            print("round {} {:24s} {:.2f} s".format(k, rows[-1]["config"], rows[-1]["seconds"]), flush=True)
        for model, extra in (c for c in configs if config_name(*c) in TWO_RANKS):
            rows.append(dict(run(args.liggghts, args.packing, work, model, extra, 2, args.t_shear, args.sector), round=k))
            print("round {} {:24s} {:.2f} s on 2 ranks".format(k, rows[-1]["config"], rows[-1]["seconds"]), flush=True)
    table = pd.DataFrame(rows)
    # The VM's speed drifts between rounds by up to 40%: the ratio to dry measured within each
    # round (interleaved), then its median over the rounds, is the robust number.
    dry_by_round = table[(table["config"] == "dry") & (table["nprocs"] == 1)].set_index("round")["seconds"]
    table["ratio_in_round"] = table["seconds"] / table["round"].map(dry_by_round)
    best = table.groupby(["config", "nprocs"], sort=False).agg(
        seconds=("seconds", "min"), neighbours_per_grain=("neighbours_per_grain", "first"),
        us_per_grain_step=("us_per_grain_step", "min"), steps=("steps", "first"), grains=("grains", "first"),
        spread=("seconds", lambda x: x.max() / x.min() - 1.0), contacts_at_end=("contacts_at_end", "first"),
        drag_at_end=("drag_at_end", "first"), ratio_median=("ratio_in_round", "median"),
        ratio_min=("ratio_in_round", "min"), ratio_max=("ratio_in_round", "max")).reset_index()
    dry1 = best[(best["config"] == "dry") & (best["nprocs"] == 1)]["seconds"].iloc[0]
    best["ratio_to_dry_1rank"] = best["seconds"] / dry1
    # Per pair: time per step per neighbour-list pair (LIGGGHTS' half list: neighbours per grain
    # counts each pair once).
    best["ns_per_pair_step"] = 1e9 * best["seconds"] * best["nprocs"] / (
        best["steps"] * best["grains"] * best["neighbours_per_grain"])
    table.to_csv(os.path.join(args.out, args.name + "_all.csv"), index=False)
    best.to_csv(os.path.join(args.out, args.name + ".csv"), index=False)
    print(best.to_string(index=False))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    one = best[best["nprocs"] == 1]
    fig, ax = plt.subplots(figsize=(8, 4.5))
    ax.bar(one["config"], one["ratio_to_dry_1rank"], color="C0")
    for x, (r, n) in enumerate(zip(one["ratio_to_dry_1rank"], one["neighbours_per_grain"])):
        ax.text(x, r + 0.02, "{:.2f}\n{:.1f} nb".format(r, n), ha="center", fontsize=8)
    ax.axhline(1.0, color="k", lw=0.5)
    ax.set_ylabel("time per step / dry (one core)")
    ax.set_title("model cost, demo packing ({} grains, {} steps, best of {})".format(
        int(one["grains"].iloc[0]), int(one["steps"].iloc[0]), args.rounds), fontsize=10)
    plt.setp(ax.get_xticklabels(), rotation=30, ha="right", fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, args.name + ".png"), dpi=110)
    benchmeta.write_meta(args.out, args.name, started)
    print("wrote", args.out)


if __name__ == "__main__":
    main()
