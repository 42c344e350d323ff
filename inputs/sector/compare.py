#!/usr/bin/env python3
"""Compares the final state of a sector run with the full ring of rotated copies
(in.sector_ring, make_grains.py): copy k of the ring, turned back by k * angle and wrapped into the
sector, must be the sector's grain. Prints, and returns, the largest deviations of position
(relative to the outer radius), velocity and angular velocity (relative to reference values), and
the ring's own spread between its copies (the round-off floor of the reference).

    compare.py SECTOR_DUMP RING_DUMP --angle 90 --start 0 --r-out 0.03 --v-ref 0.3 --w-ref 600
"""
import argparse
import math

import numpy as np


def last_snapshot(path):
    """id-sorted array of the last snapshot of a LIGGGHTS custom dump, and its column names."""
    text = open(path).read().split("ITEM: TIMESTEP")[-1].splitlines()
    head = next(k for k, line in enumerate(text) if line.startswith("ITEM: ATOMS"))
    names = text[head].split()[2:]
    data = np.array([[float(v) for v in line.split()] for line in text[head + 1:] if line.strip()])
    return data[np.argsort(data[:, names.index("id")])], names


def rotate_xy(vec, phi):
    """Rotates the x-y components of rows of 3-vectors by phi (radians: one angle, or one per row)."""
    c, s = np.cos(phi), np.sin(phi)
    out = vec.copy()
    out[:, 0] = c * vec[:, 0] - s * vec[:, 1]
    out[:, 1] = s * vec[:, 0] + c * vec[:, 1]
    return out


def ring_copies_in_sector(ring, names, n, angle_deg, start_deg):
    """The ring's copies, each turned back onto the sector: list of (pos, vel, omega) arrays."""
    cols = [names.index(c) for c in ("x", "y", "z", "vx", "vy", "vz", "omegax", "omegay", "omegaz")]
    copies = []
    for k in range(len(ring) // n):
        part = ring[k * n:(k + 1) * n][:, cols]
        # Whole turns of the sector angle that bring each grain into [start, start + angle).
        phi = np.degrees(np.arctan2(part[:, 1], part[:, 0])) - start_deg
        turns = np.floor(phi / angle_deg)
        back = -np.radians(turns * angle_deg)
        copies.append(tuple(rotate_xy(part[:, 3 * m:3 * m + 3], back) for m in range(3)))
    return copies


def compare(sector_dump, ring_dump, angle, start, r_out, v_ref, w_ref):
    sector, names = last_snapshot(sector_dump)
    ring, ring_names = last_snapshot(ring_dump)
    n = len(sector)
    if len(ring) % n:
        raise ValueError("ring has {} grains, not a multiple of the sector's {}".format(len(ring), n))
    cols = [names.index(c) for c in ("x", "y", "z", "vx", "vy", "vz", "omegax", "omegay", "omegaz")]
    mine = (sector[:, cols[0:3]], sector[:, cols[3:6]], sector[:, cols[6:9]])
    copies = ring_copies_in_sector(ring, ring_names, n, angle, start)
    scale = (r_out, v_ref, w_ref)

    def deviation(a, b):
        return [float(np.abs(a[m] - b[m]).max() / scale[m]) for m in range(3)]

    result = {"grains": n, "copies": len(copies)}
    dev = np.array([deviation(mine, c) for c in copies]).max(axis=0)
    floor = np.array([deviation(copies[0], c) for c in copies[1:]]).max(axis=0) if len(copies) > 1 else np.zeros(3)
    result.update(position=dev[0], velocity=dev[1], omega=dev[2],
                  ring_floor_position=floor[0], ring_floor_velocity=floor[1], ring_floor_omega=floor[2])
    return result


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("sector")
    ap.add_argument("ring")
    ap.add_argument("--angle", type=float, default=90.0)
    ap.add_argument("--start", type=float, default=0.0)
    ap.add_argument("--r-out", type=float, default=0.03)
    ap.add_argument("--v-ref", type=float, default=0.3)
    ap.add_argument("--w-ref", type=float, default=600.0)
    a = ap.parse_args()
    r = compare(a.sector, a.ring, a.angle, a.start, a.r_out, a.v_ref, a.w_ref)
    for key, value in r.items():
        print("{:22s} {}".format(key, value if isinstance(value, int) else "{:.3e}".format(value)))


if __name__ == "__main__":
    main()
