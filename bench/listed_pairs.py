#!/usr/bin/env python3
"""Study 15b: how many pairs a Willett run lists, against what its bridges need. From the last
particle dump of each run (its grains, no seam images): the pairs LIGGGHTS' neighbour list holds dry (centre
distance below the radius sum plus the skin), with the Willett style's contact distance factor
(the radius sum times the factor, plus the skin: one factor for every pair, set by the smallest,
neigh_gran.cpp), and with a cutoff of each pair's own (the radius sum plus that pair's rupture
distance, postproc.cohesion_laws, plus the skin: what LIGGGHTS' list builder does not offer);
beside them the pairs that touch and those within their rupture distance. Pairs of two glued grains are left out, as the deck does
(`neigh_modify exclude type 2 2`).

    /usr/bin/python3 bench/listed_pairs.py RUN [RUN ...] [--name NAME]

RUN is a run directory of bench/paper.py (--runs DIR/<scene>/<case>_s<seed>): its run_info.json
gives V_b and theta, and the log of its last attempt (RUN_work/log.liggghts) the skin (`neighbor`)
and the contact distance factor that the Willett style prints.
Writes bench/results/NAME.csv (default listed_pairs, one row per run) and NAME.meta.json.
"""
import argparse
import glob
import json
import os
import re
import sys
import time

import numpy as np
import pandas as pd
from scipy.spatial import cKDTree

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "bench"))
sys.path.insert(0, ROOT)
import benchmeta  # noqa: E402
from postproc import cohesion_laws  # noqa: E402

SKIN = re.compile(r"^neighbor ([\d.e+-]+) bin", re.M)
FACTOR = re.compile(r"contact distance factor ([\d.e+-]+) for rupture distance ([\d.e+-]+) m")
GLUED = 2


def log_settings(text):
    """(skin, contact distance factor, the rupture distance it was set for) of a Willett run's log."""
    skin = SKIN.findall(text)
    factor = FACTOR.findall(text)
    if not skin or not factor:
        raise SystemExit("listed_pairs: the log has no `neighbor` line or no Willett contact distance factor")
    return float(skin[-1]), float(factor[-1][0]), float(factor[-1][1])


def read_dump(path):
    """Positions, radii and types of a LIGGGHTS particle dump (one snapshot)."""
    with open(path) as f:
        lines = f.readlines()
    start = next(k for k, line in enumerate(lines) if line.startswith("ITEM: ATOMS"))
    columns = lines[start].split()[2:]
    values = np.loadtxt(lines[start + 1:])
    frame = pd.DataFrame(values, columns=columns)
    return frame[["x", "y", "z"]].to_numpy(), frame["radius"].to_numpy(), frame["type"].to_numpy().astype(int)


def pair_counts(x, r, types, skin, factor, vb, theta_deg):
    """Counts of the listed and interacting pairs (see the module's doc)."""
    s_max = cohesion_laws.willett_rupture_distance(r.min(), vb, theta_deg)  # the smallest pair reaches farthest
    pairs = cKDTree(x).query_pairs(2 * r.max() * factor + skin + s_max, output_type="ndarray")
    i, j = pairs[:, 0], pairs[:, 1]
    keep = ~((types[i] == GLUED) & (types[j] == GLUED))
    i, j = i[keep], j[keep]
    distance = np.linalg.norm(x[i] - x[j], axis=1)
    radsum = r[i] + r[j]
    gap = distance - radsum
    s_crit = cohesion_laws.willett_rupture_distance(2 * r[i] * r[j] / radsum, vb, theta_deg)
    return {"grains": len(r), "touching": int((gap < 0).sum()), "within_rupture_distance": int((gap < s_crit).sum()),
            "listed_dry": int((gap < skin).sum()),
            "listed_willett_factor": int((distance < radsum * factor + skin).sum()),
            "listed_own_cutoff": int((gap < s_crit + skin).sum())}


def last_dump(run):
    dumps = glob.glob(os.path.join(run, "particles.*.dump"))
    if not dumps:
        raise SystemExit("listed_pairs: no particles.*.dump in {}".format(run))
    return max(dumps, key=lambda path: int(path.rsplit(".", 2)[1]))


def run_row(run):
    skin, factor, s_crit = log_settings(open(os.path.join(run + "_work", "log.liggghts"), errors="replace").read())
    params = json.load(open(os.path.join(run, "run_info.json")))["model_params"]
    dump = last_dump(run)
    row = {"run": os.path.basename(run), "dump": os.path.basename(dump), "V_b_nl": 1e12 * params["V_b"],
           "skin_mm": 1e3 * skin, "contact_distance_factor": factor, "factor_set_for_rupture_distance_mm": 1e3 * s_crit}
    row.update(pair_counts(*read_dump(dump), skin, factor, params["V_b"], params["theta_deg"]))
    for key in ("listed_willett_factor", "listed_own_cutoff", "within_rupture_distance"):
        row[key + "_over_dry"] = row[key] / row["listed_dry"] if row["listed_dry"] else float("nan")
    return row


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("runs", nargs="+", metavar="RUN")
    p.add_argument("--name", default="listed_pairs")
    p.add_argument("--out", default=os.path.join(ROOT, "bench", "results"))
    args = p.parse_args(argv)
    started = time.time()
    table = pd.DataFrame([run_row(os.path.normpath(run)) for run in args.runs])
    os.makedirs(args.out, exist_ok=True)
    table.to_csv(os.path.join(args.out, args.name + ".csv"), index=False, float_format="%.4g")
    benchmeta.write_meta(args.out, args.name, started)
    print(table.T.to_string())

if __name__ == "__main__":
    main()
