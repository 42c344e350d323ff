#!/usr/bin/env python3
"""Time step against accuracy and stability of each contact law (issue 5, study 1).

Free normal impacts through LIGGGHTS (inputs/verify/in.impact), grain on grain and grain on a
primitive plane, from dt = t_c/200 up to and past the point where velocity Verlet fails
(omega dt = 2, i.e. dt = 0.64 t_c): for every run the error of

- the restitution coefficient (dry linear contact with the demo's damping, and Hertz), against
  exp(-beta pi / omega_d) resp. the e that LIGGGHTS' Hertz damping is built to give;
- the adhesive work of one rupture (linear/irreversible and Willett at 4.2, 42 and 130 nl,
  undamped), with the styles' event correction on (default) and off, against the closed form
  (postproc/cohesion_laws.py), measured two ways: the kinetic energy lost (which also holds
  the normal spring's own error at its kink at contact, the same as dry), and the bond's work,
  the cohesive force (total minus k_n delta) times the leapfrog displacement of each step,
  summed: the energy the bond takes from the motion in the discrete dynamics;
- the peak overlap, against the closed form (linear: damped oscillator, resp.
  (F + sqrt(F^2 + k m v^2)) / k with the constant attraction F of a touching bond);

with the cost as steps per contact time t_c. LIGGGHTS' own advice (fix check/timestep/gran:
dt as a fraction of the Rayleigh and Hertz times) is recorded for the Hertz runs.

    /usr/bin/python3 bench/timestep_study.py      # ~2 min; bench/results/timestep_study.{csv,png}
"""
import argparse
import math
import os
import sys
import time

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "bench"))
import benchmeta  # noqa: E402
sys.path.insert(0, os.path.join(ROOT, "inputs", "verify"))
sys.path.insert(0, ROOT)
import run_cases  # noqa: E402
from postproc import cohesion_laws  # noqa: E402

R, DENSITY, KN, SPEED = 1.0e-3, 2000.0, 100.0, 0.5
GAMMA_DEMO = 2e-3            # kg/s, the split-bottom decks' normal damping
E_HERTZ, NU, E_REST = 5e6, 0.3, 0.9
F0, KC = 0.0013, 50.0        # linear/irreversible (paper)
GAMMA_ST, THETA = 0.020, 20.0
COHESIVE = [
    ("linear_irreversible", {"cohesion": "linear_irreversible"}),
    ("willett 4.2 nl", {"cohesion": "willett", "Vb": 4.2e-12}),
    ("willett 42 nl", {"cohesion": "willett", "Vb": 42e-12}),
    ("willett 130 nl", {"cohesion": "willett", "Vb": 130e-12}),
]
MODELS = [
    ("dry", {"cohesion": "none", "gamma_n": GAMMA_DEMO}),
    ("hertz", {"cohesion": "none", "normal": "hertz", "E": E_HERTZ, "e": E_REST}),
] + [(name, dict(p, event_correction=1)) for name, p in COHESIVE] + [
    (name + " (no correction)", dict(p, event_correction=0)) for name, p in COHESIVE]
GAP0 = 5e-6  # m, the impact decks' initial gap (inputs/verify/impact_target_*.in)
DIVISIONS = [200, 100, 50, 25, 12, 8, 5, 3, 2, 1.7, 1.5, 1.3]


def mass():
    return DENSITY * 4.0 / 3.0 * math.pi * R ** 3


def effective_mass(target):
    return mass() / 2.0 if target == "pair" else mass()


def contact_time(model, target):
    """t_c of the undamped linear contact, or Hertz's (2.87 (m*^2 / (R* E*^2 v))^(1/5))."""
    m = effective_mass(target)
    if model == "hertz":
        r_star = R / 2.0 if target == "pair" else R
        e_star = E_HERTZ / (2.0 * (1 - NU ** 2)) if target == "pair" else E_HERTZ / (1 - NU ** 2)
        return 2.87 * (m ** 2 / (r_star * e_star ** 2 * SPEED)) ** 0.2
    return math.pi * math.sqrt(m / KN)


def expected(model, params, target):
    """(restitution, adhesive work, peak overlap) of the continuous-time contact; None if none."""
    m = effective_mass(target)
    if model == "dry":
        w0 = math.sqrt(KN / m)
        beta = params["gamma_n"] / (2.0 * m)
        wd = math.sqrt(w0 ** 2 - beta ** 2)
        t_peak = math.atan2(wd, beta) / wd
        return math.exp(-beta * math.pi / wd), None, SPEED / wd * math.exp(-beta * t_peak) * math.sin(wd * t_peak)
    if model == "hertz":
        return E_REST, None, None
    r_eff = cohesion_laws.effective_radius(R, R) if target == "pair" else 2.0 * R
    if params["cohesion"] == "linear_irreversible":
        work, pull = cohesion_laws.linear_irreversible_work(F0, KC), F0
    else:
        work = cohesion_laws.willett_work(r_eff, params["Vb"], GAMMA_ST, THETA)
        pull = cohesion_laws.willett_fmax(r_eff, GAMMA_ST, THETA)
    peak = (pull + math.sqrt(pull ** 2 + KN * m * SPEED ** 2)) / KN
    return None, work, peak


def bond_range(params, target):
    """Gap over which a bond pulls: f0/k_c, or the Willett rupture distance (eq. 8)."""
    if params["cohesion"] == "linear_irreversible":
        return F0 / KC
    r_eff = cohesion_laws.effective_radius(R, R) if target == "pair" else 2.0 * R
    return cohesion_laws.willett_rupture_distance(r_eff, params["Vb"], THETA)


def bond_work(trace):
    """Energy the bond takes from the motion in LIGGGHTS' leapfrog: the cohesive part of the
    force on the moving grain along the gap (total minus the undamped spring k_n delta) times
    the half-difference of the gaps around each step, which is what each kick does to the
    kinetic energy; the initial gap stands before the first printed step."""
    gap = np.r_[GAP0, trace[:, 1]]
    cohesive = np.r_[0.0, trace[:, 3]] - KN * np.maximum(-gap, 0.0)
    step = np.zeros_like(gap)
    step[1:-1] = 0.5 * (gap[2:] - gap[:-2])
    return -float(np.sum(cohesive * step))


def run(liggghts, model, params, target, dt, work):
    out = os.path.join(work, "{}-{}-{:.4g}.txt".format(model.replace(" ", "_").replace("(", "").replace(")", ""),
                                                       target, dt))
    t_c = contact_time(model, target)
    # Approach 5 um, the contact, then past the largest bond range (130 nl Willett: ~0.7 mm).
    t_end = 2e-5 / SPEED + 3.0 * t_c + 2.0 * 1.0e-3 / SPEED
    variables = dict(params, target=target, dt=dt, r=R, density=DENSITY, kn=KN, speed=SPEED,
                     nsteps=int(math.ceil(t_end / dt)), out=out)
    proc = run_cases.run_deck(liggghts, "in.impact", variables, work, check=False)
    if proc.returncode != 0 or not os.path.exists(out):
        return None, proc.stdout
    return np.loadtxt(out), proc.stdout


def analyse(model, params, target, dt, trace, output):
    t_c = contact_time(model, target)
    e_exp, w_exp, peak_exp = expected(model, params, target)
    row = {"model": model, "target": target, "dt": dt, "steps_per_tc": t_c / dt, "omega_dt": math.pi * dt / t_c,
           "event_correction": params.get("event_correction")}
    if trace is None or not np.all(np.isfinite(trace)):
        row["failed"] = "run stopped or not finite"
        return row
    gap, vn = trace[:, 1], trace[:, 2]
    peak = -gap.min()
    v_after = vn[-1]
    e = abs(v_after) / SPEED
    m = effective_mass(target)
    row.update(peak_overlap=peak, restitution=e, final_gap=gap[-1])
    if peak > R:
        row["failed"] = "passed through"
    elif e > 1.0 + 1e-6:
        row["failed"] = "energy grew (e = {:.3g})".format(e)
    if e_exp is not None:
        row["restitution_error"] = abs(e - e_exp) / e_exp
    if w_exp is not None:
        lost = 0.5 * m * (SPEED ** 2 - v_after ** 2)
        row["work_error"] = abs(lost - w_exp) / w_exp
        row["bond_work_error"] = abs(bond_work(trace) - w_exp) / w_exp
        row["steps_per_bond_range"] = bond_range(params, target) / (SPEED * dt)
        row["bond_left"] = bool(gap[-1] < 1.0e-3)
    if peak_exp is not None:
        row["peak_overlap_error"] = abs(peak - peak_exp) / peak_exp
    if model == "hertz":
        # fix check/timestep/gran: dt / Rayleigh time and dt / Hertz time (thermo columns 5, 6).
        rows = [l.split() for l in output.splitlines() if l.strip() and l.split()[0].isdigit() and len(l.split()) == 6]
        if rows:
            row["dt_over_rayleigh"], row["dt_over_hertz"] = float(rows[-1][4]), float(rows[-1][5])
    return row


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--liggghts", default=os.path.join(ROOT, "build", "liggghts"))
    p.add_argument("--out", default=os.path.join(ROOT, "bench", "results"))
    p.add_argument("--plot-only", action="store_true", help="redraw the PNG from the CSV")
    args = p.parse_args(argv)
    started = time.time()
    if args.plot_only:
        plot(pd.read_csv(os.path.join(args.out, "timestep_study.csv")), os.path.join(args.out, "timestep_study.png"))
        return
    work = os.path.join(ROOT, "runs", "bench_timestep")
    os.makedirs(work, exist_ok=True)
    os.makedirs(args.out, exist_ok=True)
    rows = []
    for model, params in MODELS:
        for target in ("pair", "plane"):
            for n in DIVISIONS:
                dt = contact_time(model, target) / n
                trace, output = run(args.liggghts, model, params, target, dt, work)
                rows.append(analyse(model, params, target, dt, trace, output))
            print(model, target, "done", flush=True)
    table = pd.DataFrame(rows)
    table.to_csv(os.path.join(args.out, "timestep_study.csv"), index=False)
    plot(table, os.path.join(args.out, "timestep_study.png"))
    benchmeta.write_meta(args.out, "timestep_study", started)
    cols = [c for c in ("model", "target", "steps_per_tc", "restitution_error", "work_error", "bond_work_error",
                        "peak_overlap_error", "failed", "dt_over_hertz") if c in table]
    print(table[cols].to_string(index=False))


def plot(table, path):
    metrics = [("restitution_error", "restitution coefficient"),
               ("work_error", "adhesive work: kinetic energy lost"),
               ("peak_overlap_error", "peak overlap"),
               ("bond_work_error", "adhesive work: the bond's work along the trajectory")]
    fig, axes = plt.subplots(2, 2, figsize=(14, 10))
    # One colour per law and target, the same with and without the event correction.
    keys = list(dict.fromkeys((m.replace(" (no correction)", ""), t) for m, t in zip(table["model"], table["target"])))
    colour = {k: plt.cm.tab20(i % 20) for i, k in enumerate(keys)}
    for ax, (col, title) in zip(axes.ravel(), metrics):
        for (model, target), g in table.groupby(["model", "target"], sort=False):
            if col not in g or g[col].isna().all():
                continue
            ok = g[g.get("failed").isna()] if "failed" in g else g
            uncorrected = "no correction" in model
            style = ("-" if target == "pair" else "--")
            line, = ax.loglog(ok["steps_per_tc"], ok[col].clip(lower=1e-12), style + ("x" if uncorrected else "o"),
                              ms=3, lw=0.8 if uncorrected else 1.5, alpha=0.6 if uncorrected else 1.0,
                              color=colour[(model.replace(" (no correction)", ""), target)],
                              label="{} ({})".format(model, target))
            bad = g[g["failed"].notna()] if "failed" in g else g.iloc[0:0]
            if len(bad):
                ax.loglog(bad["steps_per_tc"], np.ones(len(bad)), "x", color=line.get_color(), ms=8)
        ax.axvline(math.pi / 2, color="grey", lw=0.8, ls=":")
        ax.text(math.pi / 2 * 1.05, 2e-6, "omega dt = 2", rotation=90, color="grey", fontsize=8)
        if col in ("work_error", "bond_work_error"):
            ax.axvline(50, color="grey", lw=0.8, ls="-.")
            ax.axhline(1e-3, color="grey", lw=0.8, ls="-.")
            ax.text(52, 1.2e-3, "t_c/50, 0.1%", color="grey", fontsize=8)
        ax.set_xlabel("cost: steps per contact time t_c / dt")
        ax.set_ylabel("relative error")
        ax.set_title(title + " (o: event correction on, x: off; large x at 1: failed)", fontsize=9)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=6, ncol=2)
    fig.suptitle("Time step against accuracy, free normal impact at {} m/s, r = {} mm (LIGGGHTS runs)".format(SPEED, R * 1e3))
    fig.tight_layout()
    fig.savefig(path, dpi=110)


if __name__ == "__main__":
    main()
