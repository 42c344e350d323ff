"""The paper's cohesion laws in numpy (WCPT7 2014, eqs. 5-10), written independently of the C++
models, so that a LIGGGHTS force-separation curve can be checked against them.

Sign convention as LIGGGHTS' normal force: positive pushes the surfaces apart; delta is the
overlap (> 0 in contact), s = -delta the gap.
"""
import numpy as np

WILLETT_A, WILLETT_B = 1.05, 2.5  # f = fmax / (1 + A s_hat + B s_hat^2)


def effective_radius(r1, r2=None):
    """Harmonic mean 2 r1 r2 / (r1 + r2); r2 = None is a wall (the limit r2 -> inf: 2 r1)."""
    return 2.0 * r1 if r2 is None else 2.0 * r1 * r2 / (r1 + r2)


def willett_rupture_distance(r_eff, vb, theta_deg):
    """Eq. 8, theta in degrees."""
    x = (vb / r_eff**3) ** (1.0 / 3.0)
    return r_eff * (1.0 + 0.5 * np.radians(theta_deg)) * (x + 0.1 * x * x)


def willett_fmax(r_eff, gamma, theta_deg):
    return 2.0 * np.pi * gamma * r_eff * np.cos(np.radians(theta_deg))


def willett_gap_force(s, r_eff, vb, gamma, theta_deg):
    """Eq. 7 on the gap s >= 0 (bridge intact), as a negative (attractive) force."""
    s_hat = np.asarray(s) * np.sqrt(r_eff / vb)
    return -willett_fmax(r_eff, gamma, theta_deg) / (1.0 + WILLETT_A * s_hat + WILLETT_B * s_hat**2)


def willett_work(r_eff, vb, gamma, theta_deg):
    """Work of one separation, integral of |f| over 0..s_crit, in closed (arctan) form."""
    root = np.sqrt(4.0 * WILLETT_B - WILLETT_A**2)
    u = willett_rupture_distance(r_eff, vb, theta_deg) * np.sqrt(r_eff / vb)
    integral = 2.0 / root * (np.arctan((2 * WILLETT_B * u + WILLETT_A) / root) - np.arctan(WILLETT_A / root))
    return willett_fmax(r_eff, gamma, theta_deg) * np.sqrt(vb / r_eff) * integral


def linear_irreversible_work(f0, kc):
    return 0.5 * f0 * f0 / kc


def crossing_force(gap_before, gap_now, threshold, before, after):
    """The force of a step in which the gap crossed `threshold` where the law changes from the
    branch before(s) to after(s) (src-plugin/laws/event_correction.h): (phi - 1/2) before(s_1)
    + (3/2 - phi) after(s_2), phi the fraction of the step before the crossing, s_1 and s_2 the
    gaps at the midpoints of [t_n - dt/2, t_e] and [t_e, t_n + dt/2]; after(gap_now) if the gaps
    lie on the same side."""
    a, b = gap_before - threshold, gap_now - threshold
    if (a > 0) == (b > 0) or a == b:
        return after(gap_now)
    phi = a / (a - b)
    per_step = gap_now - gap_before
    return ((phi - 0.5) * before(gap_now + 0.5 * (phi - 1.5) * per_step)
            + (1.5 - phi) * after(gap_now + 0.5 * (phi - 0.5) * per_step))


def expected_force(delta, kn, law, wall=False, event_correction=True):
    """Normal force along a path of overlaps delta, one sample per time step (time order
    matters: the bond is history).

    kn: linear contact stiffness (no damping). law: dict with 'style' 'linear/irreversible'
    (f0, kc) or 'willett/capillary' (r_eff, vb, gamma, theta). wall: LIGGGHTS counts a wall as
    touched at delta = 0 (gap <= 0), a pair only at delta > 0. event_correction: the styles'
    setting of that name (on by default): a sample whose branch of the law (none, touching, on
    the gap) differs from the previous sample's takes crossing_force.
    Returns arrays (force, cohesive part of it, bonded, distance of delta to the nearest
    discontinuity of the law: contact at 0, rupture at -f0/k_c or -s_crit, and whether the branch
    changed at the sample: an event step).
    """
    delta = np.asarray(delta, dtype=float)
    force = np.zeros_like(delta)
    cohesive = np.zeros_like(delta)
    bonded = np.zeros(delta.shape, dtype=bool)
    event = np.zeros(delta.shape, dtype=bool)
    willett = law["style"] == "willett/capillary"
    if willett:
        fmax = willett_fmax(law["r_eff"], law["gamma"], law["theta"])
        s_crit = willett_rupture_distance(law["r_eff"], law["vb"], law["theta"])
        wet = law["vb"] > 0
        on_gap = lambda s: willett_gap_force(s, law["r_eff"], law["vb"], law["gamma"], law["theta"])  # noqa: E731
        touching = lambda s: -fmax  # noqa: E731
    else:
        on_gap = lambda s: -law["f0"] + law["kc"] * s  # noqa: E731
        touching = lambda s: -law["f0"]  # noqa: E731
    rupture = s_crit if willett else law["f0"] / law["kc"]
    branches = {"none": lambda s: 0.0, "touching": touching, "gap": on_gap}
    branch = "none"
    for k, d in enumerate(delta):  # a path of a few 10^4 samples: a loop is clear and fast enough
        previous = branch
        if d > 0 or (wall and d == 0):
            branch = "touching" if (branch != "none" or (wet if willett else True)) else "none"
        elif branch != "none":
            branch = "gap" if -d <= rupture and (willett or -law["f0"] - law["kc"] * d < 0) else "none"
        cohesive[k] = branches[branch](-d)
        event[k] = k > 0 and branch != previous
        if event_correction and event[k]:
            threshold = rupture if branch == "none" else 0.0
            cohesive[k] = crossing_force(-delta[k - 1], -d, threshold, branches[previous], branches[branch])
        force[k] = kn * max(d, 0.0) + cohesive[k]
        bonded[k] = branch != "none"
    to_jump = np.minimum(np.abs(delta), np.abs(delta + rupture))
    return force, cohesive, bonded, to_jump, event
