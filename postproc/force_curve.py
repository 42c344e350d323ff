"""Force-separation curves printed by inputs/verify/in.force_curve: reading them, comparing them
with the closed forms of postproc.cohesion_laws, and plotting them."""
import numpy as np
import pandas as pd

from . import cohesion_laws

COLUMNS = ["step", "z_target", "z_mover", "fz_target", "fz_mover"]


def load_curve(path):
    """The file written by the deck's `fix print` (one header line starting with '#')."""
    frame = pd.read_csv(path, comment="#", sep=r"\s+", names=COLUMNS)
    if frame.empty:
        raise ValueError(f"{path}: no samples")
    return frame


def overlap(frame, target, r_mover, r_target):
    """Overlap delta of each sample: the mover's bottom below the target's top (plane z = 0 for
    walls, the top of the target particle for a pair)."""
    bottom = frame["z_mover"].to_numpy() - r_mover
    top = frame["z_target"].to_numpy() + r_target if target == "pair" else 0.0
    return top - bottom


def law_for(case):
    """The parameters of postproc.cohesion_laws.expected_force for one case (see run_cases.py)."""
    if case["cohesion"] == "linear_irreversible":
        return {"style": "linear/irreversible", "f0": case["f0"], "kc": case["kc"]}
    r_eff = cohesion_laws.effective_radius(case["r2"], case["r1"] if case["target"] == "pair" else None)
    return {"style": "willett/capillary", "r_eff": r_eff, "vb": case["Vb"], "gamma": case["gamma"],
            "theta": case["theta"]}


# Samples this close to a jump of the law (contact, rupture) are not "smooth": the branch there
# depends on the last bits of the positions, which the printed curve does not carry; nor is the
# sample after one, whose event correction depends on which side its predecessor was.
JUMP_TOLERANCE = 1e-12  # m; the decks move 5e-8 m per step


def compare(frame, case, event_correction=True):
    """Measured and expected force on the mover, sample by sample (with the styles'
    event_correction setting of the run: on by default).

    rel_err is |measured - expected| relative to the size of the forces summed (elastic plus
    cohesive), so that samples where the two nearly cancel are judged by the precision of
    their terms; where both are zero it is 0 when LIGGGHTS prints exactly zero, else 1.
    event marks the samples whose branch of the law changed (their force is the event
    correction's, which depends on the previous gap: judged within the printed digits).
    """
    delta = overlap(frame, case["target"], case["r2"], case["r1"])
    expected, cohesive, bonded, to_jump, event = cohesion_laws.expected_force(
        delta, case["kn"], law_for(case), wall=case["target"] != "pair", event_correction=event_correction)
    measured = frame["fz_mover"].to_numpy()
    scale = case["kn"] * np.maximum(delta, 0.0) + np.abs(cohesive)
    error = np.abs(measured - expected)
    rel = np.where(scale > 0.0, error / np.where(scale > 0.0, scale, 1.0), (error > 0.0).astype(float))
    near = to_jump <= JUMP_TOLERANCE
    near[1:] |= near[:-1].copy()
    return pd.DataFrame({"step": frame["step"], "delta": delta, "measured": measured,
                         "expected": expected, "bonded": bonded, "rel_err": rel, "smooth": ~near,
                         "event": event})


def plot_curve(ax, table, title):
    """Force against separation s = -delta, LIGGGHTS samples over the closed form."""
    s_um = -table["delta"].to_numpy() * 1e6
    ax.plot(s_um, table["expected"] * 1e3, color="0.6", lw=3, label="closed form")
    ax.plot(s_um, table["measured"] * 1e3, color="C3", lw=1, label="LIGGGHTS")
    ax.axhline(0.0, color="k", lw=0.5)
    ax.axvline(0.0, color="k", lw=0.5, ls=":")
    low = float(table["expected"].min())
    if low < 0.0:  # frame the cohesive branch; the elastic branch runs off the top
        ax.set_ylim(1.4e3 * low, -1.4e3 * low)
    ax.set_xlabel("separation s = -delta [um]")
    ax.set_ylabel("normal force [mN] (> 0 repulsive)")
    ax.set_title(title, fontsize=9)
    ax.legend(fontsize=8)
