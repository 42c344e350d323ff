#!/usr/bin/env python3
"""Throughput of the coarse-graining on one core: the compiled kernel against the numpy
reference path (bins, Gaussian, Lucy), reading text dumps against pandas' parser alone, end to
end on text dumps, and what the paper's scene would take.

    /usr/bin/python3 bench/postproc_throughput.py [--out bench/results] [--rounds 3]

1. Deposition: synthetic contacts and grains of the paper's cell (full ring, 8 points per
   branch, grid 2.5 mm, width 1.25 mm), contacts per snapshot from 1e4 to 1e6 (numpy up to
   3e5); the rounds interleave all cases and each case keeps its best round (this VM's speed
   varies by +-20% from one second to the next); the median of the rounds is kept too.
2. Text dumps of a quarter of the paper's scene (37,000 grains, 111,000 pair contacts, 11,000
   wall contacts, LIGGGHTS' %g format, 3 snapshots): pandas.read_csv alone (the bound), postproc's
   reader, and postproc end to end (read + deposit + fields) with each kernel.
3. The paper's full ring (13 snapshots of ~150,000 grains and ~450,000 contacts), estimated from
   both: rows read per second and contacts deposited per second.

Writes postproc_throughput.csv (deposition), postproc_reading.csv (dumps) and .png.
"""
import argparse
import os
import sys
import tempfile
import time

import numpy as np
import pandas as pd

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from postproc import cli, fields, grid, read  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import benchmeta  # noqa: E402

GEOMETRY = {"R_i": 0.0147, "R_s": 0.085, "R_o": 0.110, "H": 0.040}
PAIR_COLUMNS = ["x1", "y1", "z1", "x2", "y2", "z2", "id1", "id2", "periodic", "fx", "fy", "fz", "delta",
                "cx", "cy", "cz"]
WALL_COLUMNS = ["cx", "cy", "cz", "x", "y", "z", "mesh", "tri", "id", "fx", "fy", "fz", "delta"]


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


def timed(func):
    start = time.perf_counter()
    func()
    return time.perf_counter() - start


def deposition(rounds):
    """Best time of each (backend, kernel, n) over interleaved rounds."""
    sizes = (10000, 30000, 100000, 300000, 1000000)
    data = {n: synthetic(n, n // 3) for n in sizes}
    cases = [(b, k, n) for b in ("compiled", "numpy") for k in ("bins", "gauss", "lucy") for n in sizes
             if b == "compiled" or n <= 300000]
    times = {case: [] for case in cases}
    for round_ in range(rounds):
        for backend, kernel, n in cases:
            g = grid.Grid(GEOMETRY["R_i"], GEOMETRY["R_o"], 1.5 * GEOMETRY["H"], 2.5e-3, 2.5e-3,
                          kernel=kernel, width=1.25e-3, backend=backend)
            contacts, particles = data[n]
            cg = fields.CoarseGrainer(g)
            t_c, t_p = timed(lambda: cg.add_pair_contacts(contacts)), timed(lambda: cg.add_particles(particles))
            times[(backend, kernel, n)].append((t_c, t_p))
        print("deposition: round {}/{} done".format(round_ + 1, rounds), flush=True)
    rows = []
    for (backend, kernel, n), t in times.items():
        t_c, t_p = np.array(t).T
        rows.append({"backend": backend, "kernel": kernel, "contacts": n, "grains": n // 3,
                     "t_contacts_s": t_c.min(), "t_grains_s": t_p.min(), "contacts_per_s": n / t_c.min(),
                     "contacts_per_s_median": n / np.median(t_c), "grains_per_s": (n // 3) / t_p.min()})
    return pd.DataFrame(rows).sort_values(["backend", "kernel", "contacts"]).reset_index(drop=True)


def write_quarter_run(directory, snapshots=3, seed=3):
    """A run directory of the paper's quarter in LIGGGHTS' text format (%g, as dump custom)."""
    rng = np.random.default_rng(seed)
    n_grains, n_pair, n_wall = 37000, 111000, 11000
    dt = 1e-5
    info = {"scene": "synthetic-quarter", "model": "dry", "model_params": {}, "geometry": GEOMETRY, "f_rot": 0.01,
            "density": 2000, "mean_radius": 1.1e-3, "dt": dt, "window": [0.0, 1.0], "dt_out": 0.1,
            "periodic_sector_deg": 90, "types": {"free": 1, "glued": 2, "wall": 3},
            "contact_columns": PAIR_COLUMNS, "wall_contact_columns": WALL_COLUMNS}
    import json
    with open(os.path.join(directory, "run_info.json"), "w") as f:
        json.dump(info, f)
    for k in range(snapshots):
        step = 10000 * (k + 1)
        r = np.sqrt(rng.uniform(GEOMETRY["R_i"] ** 2, GEOMETRY["R_o"] ** 2, n_grains))
        psi = rng.uniform(0, np.pi / 2, n_grains)
        atoms = np.column_stack([np.arange(1, n_grains + 1), np.ones(n_grains), r * np.cos(psi), r * np.sin(psi),
                                 rng.uniform(0, GEOMETRY["H"], n_grains), rng.normal(0, 1e-3, (n_grains, 3)),
                                 rng.normal(0, 1, (n_grains, 3)), np.full(n_grains, 1.1e-3),
                                 np.full(n_grains, 1.1e-5)])
        names = "id type x y z vx vy vz omegax omegay omegaz radius mass"
        with open(os.path.join(directory, "particles.{}.dump".format(step)), "w") as f:
            f.write("ITEM: TIMESTEP\n{}\nITEM: NUMBER OF ATOMS\n{}\nITEM: BOX BOUNDS ff ff ff\n-0.11 0.11\n"
                    "-0.11 0.11\n0 0.06\nITEM: ATOMS {} \n".format(step, n_grains, names))
            np.savetxt(f, atoms, fmt="%g", delimiter=" ")
        def contact_file(name, n, columns, build):
            with open(os.path.join(directory, "{}.{}.dump".format(name, step)), "w") as f:
                f.write("ITEM: TIMESTEP\n{}\nITEM: NUMBER OF ENTRIES\n{}\nITEM: BOX BOUNDS ff ff ff\n-0.11 0.11\n"
                        "-0.11 0.11\n0 0.06\nITEM: ENTRIES {} \n".format(
                            step, n, " ".join("c_x[{}]".format(i + 1) for i in range(len(columns)))))
                np.savetxt(f, build(n), fmt="%g", delimiter=" ")
        def pair(n):
            i = rng.integers(0, n_grains, n)
            x1 = atoms[i, 2:5]
            x2 = x1 + rng.normal(0, 1.2e-3, (n, 3))
            return np.column_stack([x1, x2, i + 1, i + 2, np.zeros(n), rng.normal(0, 1e-3, (n, 3)),
                                    rng.uniform(0, 1e-5, n), 0.5 * (x1 + x2)])
        def wall(n):
            i = rng.integers(0, n_grains, n)
            x = atoms[i, 2:5]
            c = x.copy()
            c[:, 2] = 0.0
            return np.column_stack([c, x, np.zeros(n), rng.integers(0, 5000, n), i + 1,
                                    rng.normal(0, 1e-3, (n, 3)), rng.uniform(0, 1e-5, n)])
        contact_file("contacts", n_pair, PAIR_COLUMNS, pair)
        contact_file("wall_contacts", n_wall, WALL_COLUMNS, wall)
    return snapshots, n_grains + n_pair + n_wall, n_pair + n_wall


def reading(rounds):
    """pandas alone, postproc's reader, and postproc end to end, on the quarter's text dumps."""
    rows = []
    with tempfile.TemporaryDirectory() as directory:
        snapshots, rows_per_snapshot, contacts_per_snapshot = write_quarter_run(directory)
        files = read.snapshot_files(directory)
        def pandas_alone():
            for path in files:
                pd.read_csv(path, skiprows=9, header=None, sep=r"\s+")
        def postproc_reader():
            for path in files:
                for _ in read.iter_snapshots(path):
                    pass
        def end_to_end(kernel):
            args = cli.parse([directory, "--out", directory, "--kernel", kernel])
            return lambda: cli.coarse_grain(directory, args)
        cases = [("pandas.read_csv alone", pandas_alone), ("postproc reader", postproc_reader)]
        cases += [("postproc end to end, " + k, end_to_end(k)) for k in ("bins", "gauss", "lucy")]
        times = {name: [] for name, _ in cases}
        for round_ in range(rounds):
            for name, func in cases:
                times[name].append(timed(func))
            print("reading: round {}/{} done".format(round_ + 1, rounds), flush=True)
    pandas_times = np.array(times["pandas.read_csv alone"])
    for name, _ in cases:
        t = np.array(times[name])
        rows.append({"case": name, "snapshots": snapshots, "rows_per_snapshot": rows_per_snapshot,
                     "contacts_per_snapshot": contacts_per_snapshot, "t_s": t.min(), "t_s_median": np.median(t),
                     "rows_per_s": snapshots * rows_per_snapshot / t.min(),
                     "vs_pandas": t.min() / pandas_times.min(),
                     # the same round's pandas time: the machine's speed drifts between rounds
                     "vs_pandas_median_of_rounds": float(np.median(t / pandas_times))})
    return pd.DataFrame(rows)


def plot(table, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4.8))
    colours = {"bins": "tab:blue", "gauss": "tab:orange", "lucy": "tab:green"}
    for (backend, kernel), part in table.groupby(["backend", "kernel"]):
        ax.loglog(part["contacts"], part["contacts_per_s"], "o-" if backend == "compiled" else "s--",
                  color=colours[kernel], label="{} {}".format(backend, kernel))
    for goal, text in ((1e7, "goal, bins: 1e7/s"), (2e6, "goal, Gaussian: 2e6/s")):
        ax.axhline(goal, color="k", ls=":", lw=1)
        ax.text(1.1e4, goal * 1.08, text, fontsize=8)
    ax.set_xlabel("contacts per snapshot")
    ax.set_ylabel("contacts deposited per second (one core)")
    ax.set_title("postproc: contact stress deposition, 8 points per branch", fontsize=10)
    ax.legend(fontsize=8, ncol=2)
    ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--out", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "results"))
    parser.add_argument("--rounds", type=int, default=3)
    args = parser.parse_args(argv)
    started = time.time()
    os.makedirs(args.out, exist_ok=True)
    table = deposition(args.rounds)
    table.to_csv(os.path.join(args.out, "postproc_throughput.csv"), index=False)
    plot(table, os.path.join(args.out, "postproc_throughput.png"))
    big = table[table["contacts"] == 1000000].set_index("kernel")
    numpy_big = table[(table["backend"] == "numpy") & (table["contacts"] == 300000)].set_index("kernel")
    for kernel in ("bins", "gauss", "lucy"):
        c = big[big["backend"] == "compiled"].loc[kernel]
        print("{:5s}: compiled {:.3g} contacts/s (median {:.3g}), {:.3g} grains/s; numpy (3e5) {:.3g} contacts/s "
              "-> {:.0f}x".format(kernel, c["contacts_per_s"], c["contacts_per_s_median"], c["grains_per_s"],
                                  numpy_big.loc[kernel, "contacts_per_s"],
                                  c["contacts_per_s"] / numpy_big.loc[kernel, "contacts_per_s"]))
    dumps = reading(args.rounds)
    dumps.to_csv(os.path.join(args.out, "postproc_reading.csv"), index=False)
    for _, row in dumps.iterrows():
        print("{:32s} {:.2f} s (median {:.2f}), {:.3g} rows/s, {:.2f} x pandas alone (median of rounds "
              "{:.2f})".format(row["case"], row["t_s"], row["t_s_median"], row["rows_per_s"], row["vs_pandas"],
                               row["vs_pandas_median_of_rounds"]))
    # the paper's full ring: 13 snapshots of 150,000 grains and 450,000 contacts
    read_rate = dumps.set_index("case").loc["postproc reader", "rows_per_s"]
    for kernel in ("bins", "gauss"):
        c = big[big["backend"] == "compiled"].loc[kernel]
        deposit = 450000 / c["contacts_per_s"] + 150000 / c["grains_per_s"]
        reading_s = 600000 / read_rate
        print("paper scene, full ring, {}: {:.1f} s per snapshot ({:.1f} s reading, {:.2f} s deposition), "
              "{:.0f} s for 13 snapshots".format(kernel, reading_s + deposit, reading_s, deposit,
                                                 13 * (reading_s + deposit)))
    benchmeta.write_meta(args.out, "postproc_throughput", started)
    print("wrote", args.out)


if __name__ == "__main__":
    main()
