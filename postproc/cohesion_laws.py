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


def expected_force(delta, kn, law, wall=False):
    """Normal force along a path of overlaps delta (time order matters: the bond is history).

    kn: linear contact stiffness (no damping). law: dict with 'style' 'linear/irreversible'
    (f0, kc) or 'willett/capillary' (r_eff, vb, gamma, theta). wall: LIGGGHTS counts a wall as
    touched at delta = 0 (gap <= 0), a pair only at delta > 0.
    Returns arrays (force, cohesive part of it, bonded, distance of delta to the nearest
    discontinuity of the law: contact at 0, rupture at -f0/k_c or -s_crit).
    """
    delta = np.asarray(delta, dtype=float)
    force = np.zeros_like(delta)
    cohesive = np.zeros_like(delta)
    bonded = np.zeros(delta.shape, dtype=bool)
    bond = False
    willett = law["style"] == "willett/capillary"
    if willett:
        fmax = willett_fmax(law["r_eff"], law["gamma"], law["theta"])
        s_crit = willett_rupture_distance(law["r_eff"], law["vb"], law["theta"])
        wet = law["vb"] > 0
    rupture = s_crit if willett else law["f0"] / law["kc"]
    for k, d in enumerate(delta):  # a path of a few 10^4 samples: a loop is clear and fast enough
        if d > 0 or (wall and d == 0):
            bond = bond or (wet if willett else True)
            cohesive[k] = (-fmax if willett else -law["f0"]) if bond else 0.0
            force[k] = kn * d + cohesive[k]
        elif bond:
            if willett:
                bond = -d <= s_crit
                cohesive[k] = willett_gap_force(-d, law["r_eff"], law["vb"], law["gamma"], law["theta"]) if bond else 0.0
            else:
                f = -law["f0"] - law["kc"] * d
                bond = f < 0
                cohesive[k] = f if bond else 0.0
            force[k] = cohesive[k]
        bonded[k] = bond
    to_jump = np.minimum(np.abs(delta), np.abs(delta + rupture))
    return force, cohesive, bonded, to_jump
