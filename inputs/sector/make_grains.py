#!/usr/bin/env python3
"""Grains for the sector checks: one set in a sector, and the full ring built from rotated copies
of the same set (copy k turned by k * angle, tags k * N + t). Written as LIGGGHTS data files
(atom_style granular) with velocities: a rigid rotation about z plus a small random part, so
that grains cross the seam.

    make_grains.py --chains --angle 90 --copies 4 --out DIR   ->  DIR/sector.data, DIR/ring.data

--chains: the scene of the tests (sector_cases.py), chains of touching grains rolling against
the outer wall, not chaotic. Without it: a jittered lattice that falls and settles, and
--settled DUMP: a settled bed put in rigid rotation; both collide, and there the ring's own
copies drift apart within ~1000 steps (the round-off floor that doc/periodic_sector.md cites).
"""
import argparse
import math
import os

import numpy as np

from compare import last_snapshot, rotate_xy


def sector_grains(angle_deg, start_deg, r_in, r_out, height, r_min, r_max, spacing, seed):
    """Jittered lattice in the sector. Every grain is one radius off both faces, the walls and
    the bottom, so no two grains overlap, not even across the seam or between copies."""
    rng = np.random.default_rng(seed)
    angle, start = math.radians(angle_deg), math.radians(start_deg)
    grains = []
    z = r_max * 1.05
    while z < height - r_max:
        r = r_in + r_max * 1.05
        while r < r_out - r_max * 1.05:
            n_arc = int(r * angle / spacing)
            for k in range(n_arc):
                phi = start + (k + 0.5) * angle / n_arc
                rad = rng.uniform(r_min, r_max)
                jitter = (spacing - 2 * r_max) * 0.4
                rr = r + rng.uniform(-jitter, jitter)
                pp = phi + rng.uniform(-jitter, jitter) / r
                zz = z + rng.uniform(-jitter, jitter)
                # Keep clear of both faces by the grain's radius.
                d1 = rr * math.sin(pp - start)
                d2 = rr * math.sin(start + angle - pp)
                if d1 < rad or d2 < rad:
                    continue
                grains.append((rr * math.cos(pp), rr * math.sin(pp), zz, rad))
            r += spacing
        z += spacing
    g = np.array(grains)
    # Rigid rotation (omega_z) plus a random part.
    omega_z = 8.0
    v = np.zeros((len(g), 3))
    v[:, 0] = -omega_z * g[:, 1]
    v[:, 1] = omega_z * g[:, 0]
    v += rng.normal(0.0, 0.02, size=v.shape)
    w = rng.normal(0.0, 5.0, size=v.shape)
    return g, v, w


def chain_grains(angle_deg, start_deg, r_out, omega_z, seed, scale=1.0, length=4, overlap=1e-6):
    """Chains of touching grains on the bottom, against the outer wall, all turning about the
    axis at omega_z and rolling on the bottom: they cross the seam, keep their contacts (springs,
    rolling torques, bridges) and never collide with each other, so the motion is not chaotic and
    the sector and the ring must agree to round-off for many steps. The first chain straddles
    face 1, so pairs across the seam exist from the start."""
    rng = np.random.default_rng(seed)
    radii = [scale * r for r in (0.0010, 0.0009, 0.0011, 0.00095)[:length]]
    gap = scale * 0.0035
    angle, start = math.radians(angle_deg), math.radians(start_deg)
    chain_len = 2 * sum(radii)
    arc_radius = r_out - max(radii)
    n_chains = max(1, int(arc_radius * angle / (chain_len + gap)))
    grains = []
    for c in range(n_chains):
        phi = start + c * angle / n_chains - 0.5 * chain_len / arc_radius
        prev = None
        for r in radii:
            rc = r_out - r - overlap
            if prev is not None:
                # Next grain touching the previous one (overlap `overlap`), both against the wall.
                pr, pphi, prad = prev
                d = prad + r - overlap
                # Law of cosines for the angle between the two centres seen from the axis.
                cosd = (pr * pr + rc * rc - d * d) / (2 * pr * rc)
                phi = pphi + math.acos(cosd)
            x, y = rc * math.cos(phi), rc * math.sin(phi)
            grains.append((x, y, r - overlap, r))
            prev = (rc, phi, r)
    g = np.array(grains)
    # Wrap into the sector (the first chain starts before face 1).
    for i in range(len(g)):
        phi = math.atan2(g[i, 1], g[i, 0])
        if (phi - start) % (2 * math.pi) > angle:
            c, s = math.cos(angle), math.sin(angle)
            x, y = g[i, 0], g[i, 1]
            g[i, 0], g[i, 1] = c * x - s * y, s * x + c * y
    v = np.zeros((len(g), 3))
    v[:, 0] = -omega_z * g[:, 1]
    v[:, 1] = omega_z * g[:, 0]
    v[:, :2] *= 1.0 + rng.normal(0.0, 1e-3, size=(len(g), 1))
    # Rolling on the bottom: omega = e_z x v / r.
    w = np.column_stack([-v[:, 1], v[:, 0], np.zeros(len(g))]) / g[:, 3:4]
    return g, v, w


def settled_grains(dump_path, omega_z, seed):
    """Grains of the last snapshot of a dump (id x y z ... radius), given a rigid rotation."""
    data, names = last_snapshot(dump_path)
    g = np.column_stack([data[:, names.index(c)] for c in ("x", "y", "z", "radius")])
    rng = np.random.default_rng(seed)
    v = np.zeros((len(g), 3))
    v[:, 0] = -omega_z * g[:, 1]
    v[:, 1] = omega_z * g[:, 0]
    w = np.zeros((len(g), 3))
    w[:, 2] = omega_z
    v += rng.normal(0.0, 0.002, size=v.shape)
    return g, v, w


def write_data(path, grains, vel, omega, box, density):
    n = len(grains)
    with open(path, "w") as f:
        f.write("LIGGGHTS data file: grains for the periodic sector checks\n\n")
        f.write("{} atoms\n2 atom types\n\n".format(n))
        f.write("{:.17g} {:.17g} xlo xhi\n{:.17g} {:.17g} ylo yhi\n{:.17g} {:.17g} zlo zhi\n\n".format(*box))
        f.write("Atoms\n\n")
        for i, (x, y, z, r) in enumerate(grains):
            f.write("{} 1 {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}\n".format(i + 1, 2 * r, density, x, y, z))
        f.write("\nVelocities\n\n")
        for i in range(n):
            f.write("{} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}\n".format(i + 1, *vel[i], *omega[i]))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--angle", type=float, default=90.0)
    ap.add_argument("--start", type=float, default=0.0)
    ap.add_argument("--copies", type=int, default=4, help="copies in the full ring (360/angle)")
    ap.add_argument("--r-in", type=float, default=0.010)
    ap.add_argument("--r-out", type=float, default=0.030)
    ap.add_argument("--height", type=float, default=0.010)
    ap.add_argument("--r-min", type=float, default=0.0008)
    ap.add_argument("--r-max", type=float, default=0.0011)
    ap.add_argument("--spacing", type=float, default=0.0026)
    ap.add_argument("--density", type=float, default=2500.0)
    ap.add_argument("--seed", type=int, default=10007)
    ap.add_argument("--settled", help="dump of a settled sector (id x y z radius ...): use its grains")
    ap.add_argument("--omega", type=float, default=3.0, help="rad/s, rigid rotation given to settled grains")
    ap.add_argument("--chains", action="store_true", help="non-colliding chains against the outer wall")
    ap.add_argument("--chain-scale", type=float, default=1.0, help="size of the chain grains, x 1 mm")
    ap.add_argument("--chain-length", type=int, default=4, choices=(2, 3, 4), help="grains per chain")
    ap.add_argument("--overlap", type=float, default=1e-6, help="m, initial overlap in the chains and with the walls")
    ap.add_argument("--box-z", type=float, nargs=2, metavar=("ZLO", "ZHI"),
                    help="m, bottom and top of the box (default 0 and height + 4 mm); they set where "
                    "'processors 1 1 N' splits the box")
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    if abs(a.copies * a.angle - 360.0) > 1e-9:
        ap.error("copies * angle must be 360")
    os.makedirs(a.out, exist_ok=True)
    if a.chains:
        g, v, w = chain_grains(a.angle, a.start, a.r_out, a.omega, a.seed, a.chain_scale, a.chain_length, a.overlap)
    elif a.settled:
        g, v, w = settled_grains(a.settled, a.omega, a.seed)
    else:
        g, v, w = sector_grains(a.angle, a.start, a.r_in, a.r_out, a.height, a.r_min, a.r_max, a.spacing, a.seed)
    margin = 0.002
    zlo, top = a.box_z if a.box_z else (0.0, a.height + 0.004)
    # The sector's box: bounding box of the sector (arc extremes included) plus a margin.
    phis = np.radians(np.linspace(a.start, a.start + a.angle, 721))
    xs = np.concatenate([a.r_out * np.cos(phis), a.r_in * np.cos(phis)])
    ys = np.concatenate([a.r_out * np.sin(phis), a.r_in * np.sin(phis)])
    box = (xs.min() - margin, xs.max() + margin, ys.min() - margin, ys.max() + margin, zlo, top)
    write_data(os.path.join(a.out, "sector.data"), g, v, w, box, a.density)
    ring_g, ring_v, ring_w = [], [], []
    for k in range(a.copies):
        phi = math.radians(k * a.angle)
        pos = rotate_xy(g[:, :3], phi)
        ring_g.append(np.column_stack([pos, g[:, 3]]))
        ring_v.append(rotate_xy(v, phi))
        ring_w.append(rotate_xy(w, phi))
    R = a.r_out + margin
    write_data(os.path.join(a.out, "ring.data"), np.vstack(ring_g), np.vstack(ring_v), np.vstack(ring_w),
               (-R, R, -R, R, zlo, top), a.density)
    print("{} grains in the sector, {} in the ring".format(len(g), a.copies * len(g)))


if __name__ == "__main__":
    main()
