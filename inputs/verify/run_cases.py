#!/usr/bin/env python3
"""Runs the verification decks of this directory through the plugin-enabled LIGGGHTS and checks
them against the closed forms: force-separation curves (two particles, a primitive plane wall,
an STL mesh wall) and the energy lost in free collisions. Writes, into --out, the curves, the
plots (PNG) and summary.json / summary.md.

    python3 inputs/verify/run_cases.py --liggghts build/liggghts --out runs/verify

The deck tests (tests/decks) use the same functions.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, ROOT)

from postproc import cohesion_laws, force_curve  # noqa: E402

# The paper's parameters (WCPT7 2014, secs. 4.3-5.1) and the decks' defaults.
LINEAR_IRREVERSIBLE = {"cohesion": "linear_irreversible", "f0": 0.0013, "kc": 50.0}
WILLETT = {"cohesion": "willett", "Vb": 42e-12, "gamma": 0.020, "theta": 20.0}
# Liquid migration: bridges of at most Vmax from films of film_fraction times each grain's volume.
WILLETT_MIGRATION = {"cohesion": "willett_migration", "Vmax": 42e-12, "Vmin": 0.0, "gamma": 0.020,
                     "theta": 20.0, "film_fraction": 0.01}
DECK_DEFAULTS = {"kn": 100.0, "r1": 1.0e-3, "r2": 1.0e-3, "dt": 1.0e-6}
# Atom style, units and communication of every granular deck here (shared with the tests).
GRANULAR_SETUP = os.path.join(ROOT, "inputs", "splitbottom", "setup.in")
DECK_VARS = ("cohesion", "target", "r1", "r2", "kn", "dt", "f0", "kc", "Vb", "gamma", "theta",
             "wall_type", "rolling", "Vmax", "Vmin", "film_fraction")


def case(model, target, **overrides):
    c = dict(DECK_DEFAULTS, target=target, **model)
    c.update(overrides)
    c["name"] = "{}-{}-r{:g}-{:g}".format(c["cohesion"], target, c["r1"] * 1e3, c["r2"] * 1e3)
    for key in ("wall_type", "rolling"):
        if key in overrides:
            c["name"] += "-{}{}".format(key, overrides[key])
    return c


def curve_cases():
    """Both styles against two particles (equal and unequal radii), a plane and a mesh wall."""
    cases = []
    for model in (LINEAR_IRREVERSIBLE, WILLETT):
        cases.append(case(model, "pair"))
        cases.append(case(model, "pair", r1=1.4e-3, r2=0.75e-3))
        cases.append(case(model, "plane"))
        cases.append(case(model, "mesh"))
    return cases


def mpi_command(nprocs):
    """mpirun for nprocs ranks, allowed as root and on fewer cores (CI runs as root on 2)."""
    return ["mpirun", "-np", str(nprocs), "--oversubscribe"]


def mpi_env():
    env = dict(os.environ)
    env.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
    env.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
    env.setdefault("OMPI_MCA_rmaps_base_oversubscribe", "1")
    return env


def run_deck(liggghts, deck, variables, workdir, nprocs=1, check=True, on_line=None):
    """Runs one deck; returns the CompletedProcess (stdout and stderr together in .stdout).
    on_line: called with each line of the output as it comes (progress of long runs)."""
    os.makedirs(workdir, exist_ok=True)
    cmd = [liggghts, "-in", os.path.join(HERE, deck), "-log", os.path.join(workdir, "log.liggghts")]
    for key, value in dict({"here": HERE}, **variables).items():
        # A leading blank keeps LIGGGHTS' command line from reading "-5" as a switch.
        text = str(value)
        cmd += ["-var", key, " " + text if text.startswith("-") else text]
    if nprocs > 1:
        cmd = mpi_command(nprocs) + cmd
    # errors="replace": on one error in ten LIGGGHTS-PUBLIC appends a "tip of the day" read from
    # a destroyed std::string (Error::all, error_special.h), i.e. a line of random bytes.
    if on_line is None:
        proc = subprocess.run(cmd, cwd=workdir, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                              text=True, errors="replace", env=mpi_env())
    else:
        lines = []
        with subprocess.Popen(cmd, cwd=workdir, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                              errors="replace", env=mpi_env()) as running:
            for line in running.stdout:
                lines.append(line)
                on_line(line)
        proc = subprocess.CompletedProcess(cmd, running.returncode, "".join(lines))
    if check and proc.returncode != 0:
        raise RuntimeError("{} failed ({}):\n{}".format(" ".join(cmd), proc.returncode,
                                                        proc.stdout[-3000:]))
    return proc


def run_force_curve(liggghts, c, workdir, nprocs=1, **extra):
    """Runs in.force_curve for case c; returns (path of the curve file, LIGGGHTS' output)."""
    out = os.path.join(workdir, c["name"] + ".txt")
    variables = {k: c[k] for k in DECK_VARS if k in c}
    variables.update(extra)
    variables["out"] = out
    return out, run_deck(liggghts, "in.force_curve", variables, workdir, nprocs).stdout


def bond_range(c):
    """Largest gap over which a bond of case c pulls (pair target: r_eff of the two radii)."""
    if c["cohesion"] == "linear_irreversible":
        return c["f0"] / c["kc"]
    r_eff = cohesion_laws.effective_radius(c["r1"], c["r2"])
    return cohesion_laws.willett_rupture_distance(r_eff, c["Vb"], c["theta"])


def collision_work(c):
    """Closed-form adhesive work of one separation for a head-on collision case."""
    if c["cohesion"] == "linear_irreversible":
        return cohesion_laws.linear_irreversible_work(c["f0"], c["kc"])
    r_eff = cohesion_laws.effective_radius(c["r1"], c["r2"])
    return cohesion_laws.willett_work(r_eff, c["Vb"], c["gamma"], c["theta"])


def run_collision(liggghts, c, dt, workdir, **extra):
    """Runs in.collision (extra: deck variables, e.g. gap0, event_correction); returns (kinetic
    energy lost, closed-form work, final gap)."""
    out = os.path.join(workdir, "{}-collision-dt{:g}{}.txt".format(
        c["cohesion"], dt, "".join("-{}{}".format(k, v) for k, v in sorted(extra.items()))))
    variables = {k: c[k] for k in DECK_VARS if k in c and k != "target"}
    variables.update(dt=dt, out=out, **extra)
    run_deck(liggghts, "in.collision", variables, workdir)
    with open(out) as f:
        _, ke0, ke1, gap = (float(x) for x in f.read().split())
    return ke0 - ke1, collision_work(c), gap


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--liggghts", default=os.path.join(ROOT, "build", "liggghts"),
                        help="plugin-enabled LIGGGHTS executable (default: build/liggghts)")
    parser.add_argument("--out", default=os.path.join(ROOT, "runs", "verify"), help="output directory")
    args = parser.parse_args(argv)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    if os.path.isdir(args.out):
        shutil.rmtree(args.out)
    os.makedirs(args.out)
    summary = {"curves": [], "collisions": []}
    start = time.time()

    cases = curve_cases()
    fig, axes = plt.subplots(2, 4, figsize=(18, 8))
    for k, c in enumerate(cases):
        print("[{}/{}] force curve {}".format(k + 1, len(cases), c["name"]), flush=True)
        table = force_curve.compare(force_curve.load_curve(run_force_curve(args.liggghts, c, args.out)[0]), c)
        smooth = table[table["smooth"]]
        worst = float(smooth[~smooth["event"]]["rel_err"].max())
        summary["curves"].append({"case": c["name"], "samples": len(table), "max_rel_err": worst,
                                  "event_steps": int(smooth["event"].sum()),
                                  "max_rel_err_events": float(smooth[smooth["event"]]["rel_err"].max()),
                                  "samples_at_jumps": int((~table["smooth"]).sum()),
                                  "bonded_samples": int(table["bonded"].sum())})
        force_curve.plot_curve(axes.flat[k], table, "{}\nmax rel. error {:.1e}".format(c["name"], worst))
    fig.suptitle("Force-separation curves through LIGGGHTS against the closed forms (WCPT7 eqs. 5-10)")
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "force_curves.png"), dpi=110)

    fig, ax = plt.subplots(figsize=(6, 4.5))
    for model in (LINEAR_IRREVERSIBLE, WILLETT):
        c = case(model, "pair")
        dts, errors = [], []
        for dt in (4e-6, 2e-6, 1e-6, 5e-7, 2.5e-7):
            print("collision {} dt {:g}".format(c["cohesion"], dt), flush=True)
            lost, work, gap = run_collision(args.liggghts, c, dt, args.out)
            dts.append(dt)
            errors.append(abs(lost - work) / work)
            summary["collisions"].append({"cohesion": c["cohesion"], "dt": dt, "energy_lost": lost,
                                          "closed_form_work": work, "rel_err": errors[-1]})
        ax.loglog(dts, errors, "o-", label=c["cohesion"])
    ax.set_xlabel("time step [s]")
    ax.set_ylabel("|energy lost - adhesive work| / work")
    ax.set_title("Free head-on collision, undamped: energy balance (event correction on)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "collision_energy.png"), dpi=110)

    summary["wall_time_s"] = time.time() - start
    with open(os.path.join(args.out, "summary.json"), "w") as f:
        json.dump(summary, f, indent=2)
    lines = ["# Verification of the cohesion styles", "",
             "Force-separation curves: relative error between events, and at the event steps (bond",
             "formed, contact left or regained, rupture: the event correction's force, whose timing",
             "comes from the previous gap, known to the printed 15 digits); samples within 1 pm of",
             "contact or rupture, and the one after each, are counted apart.", "",
             "| case | samples | bonded | at jumps | max rel. error | event steps | max rel. error there |",
             "|---|---|---|---|---|---|---|"]
    lines += ["| {case} | {samples} | {bonded_samples} | {samples_at_jumps} | {max_rel_err:.2e} | {event_steps} | "
              "{max_rel_err_events:.2e} |".format(**r) for r in summary["curves"]]
    lines += ["", "| collision | dt [s] | energy lost [J] | closed form [J] | rel. error |", "|---|---|---|---|---|"]
    lines += ["| {cohesion} | {dt:g} | {energy_lost:.6e} | {closed_form_work:.6e} | {rel_err:.2e} |".format(**r)
              for r in summary["collisions"]]
    with open(os.path.join(args.out, "summary.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))
    print("wrote {} (plots force_curves.png, collision_energy.png) in {:.0f} s".format(args.out, summary["wall_time_s"]))


if __name__ == "__main__":
    main()
