#!/usr/bin/env python3
"""Throughput of the coarse-graining (postproc.fields) against the number of contacts, on one
core, with synthetic contacts and grains of the paper's cell; and the time the paper's scene
would take (13 snapshots of ~150,000 grains and ~450,000 contacts with a force, full ring).

    /usr/bin/python3 bench/postproc_throughput.py [--out bench/results]

Writes postproc_throughput.csv and .png (time per snapshot against contacts: linear scaling)
and prints contacts per second for the bins and the Gaussian kernel.
"""
import argparse
import os
import sys
import time

import numpy as np
import pandas as pd

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from postproc import fields, grid  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import benchmeta  # noqa: E402

GEOMETRY = {"R_i": 0.0147, "R_s": 0.085, "R_o": 0.110, "H": 0.040}


def synthetic(n_contacts, n_grains, seed=1):
    rng = np.random.default_rng(seed)
    def points(n):
        r = np.sqrt(rng.uniform(GEOMETRY["R_i"] ** 2, GEOMETRY["R_o"] ** 2, n))
        psi = rng.uniform(0, 2 * np.pi, n)
        return np.column_stack([r * np.cos(psi), r * np.sin(psi), rng.uniform(0, GEOMETRY["H"], n)])
    x2 = points(n_contacts)
    x1 = x2 + rng.normal(0, 1.2e-3, (n_contacts, 3))
    contacts = pd.DataFrame(np.column_stack([x1, x2, rng.normal(0, 1e-3, (n_contacts, 3))]),
                            columns=["x1", "y1", "z1", "x2", "y2", "z2", "fx", "fy", "fz"])
    g = points(n_grains)
    particles = pd.DataFrame({"x": g[:, 0], "y": g[:, 1], "z": g[:, 2],
                              "vx": rng.normal(0, 1e-3, n_grains), "vy": rng.normal(0, 1e-3, n_grains),
                              "vz": rng.normal(0, 1e-3, n_grains), "radius": np.full(n_grains, 1.1e-3),
                              "mass": np.full(n_grains, 1.1e-5)})
    return contacts, particles


def best_of(repeats, func):
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        func()
        times.append(time.perf_counter() - start)
    return min(times)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--out", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "results"))
    args = parser.parse_args(argv)
    started = time.time()
    os.makedirs(args.out, exist_ok=True)
    rows = []
    for kernel in ("bins", "gauss"):
        g = grid.Grid(GEOMETRY["R_i"], GEOMETRY["R_o"], 1.5 * GEOMETRY["H"], 2.5e-3, 2.5e-3,
                      kernel=kernel, width=1.25e-3)
        for n in (10000, 30000, 100000, 300000, 1000000):
            contacts, particles = synthetic(n, n // 3)
            cg = fields.CoarseGrainer(g)
            t_c = best_of(3, lambda: cg.add_pair_contacts(contacts))
            t_p = best_of(3, lambda: cg.add_particles(particles))
            rows.append({"kernel": kernel, "contacts": n, "grains": n // 3, "t_contacts_s": t_c,
                         "t_grains_s": t_p, "contacts_per_s": n / t_c, "grains_per_s": (n // 3) / t_p})
            print("{:5s} {:8d} contacts: {:.3f} s ({:.2e}/s); {:7d} grains: {:.3f} s ({:.2e}/s)".format(
                kernel, n, t_c, n / t_c, n // 3, t_p, (n // 3) / t_p), flush=True)
    table = pd.DataFrame(rows)
    table.to_csv(os.path.join(args.out, "postproc_throughput.csv"), index=False)
    big = table[table["contacts"] == table["contacts"].max()].set_index("kernel")
    for kernel in ("bins", "gauss"):
        per_snapshot = 450000 / big.loc[kernel, "contacts_per_s"] + 150000 / big.loc[kernel, "grains_per_s"]
        print("paper scene ({} kernel): {:.1f} s per snapshot, {:.0f} s for 13 snapshots (reading excluded)".format(
            kernel, per_snapshot, 13 * per_snapshot))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4.5))
    for kernel, part in table.groupby("kernel"):
        ax.loglog(part["contacts"], part["t_contacts_s"], "o-", label="{}: contacts".format(kernel))
    n = np.array([1e4, 1e6])
    ax.loglog(n, n / 5e6, "k:", label="5e6 contacts/s")
    ax.set_xlabel("contacts per snapshot")
    ax.set_ylabel("time [s] (one core)")
    ax.set_title("postproc: contact stress deposition, linear in the contacts", fontsize=10)
    ax.legend(fontsize=8)
    ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "postproc_throughput.png"), dpi=110)
    benchmeta.write_meta(args.out, "postproc_throughput", started)
    print("wrote", args.out)


if __name__ == "__main__":
    main()
