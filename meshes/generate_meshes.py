#!/usr/bin/env python3
"""Writes the split-bottom ring shear cell (WCPT7 2014, Fig. 1) as ASCII STL, one file per part:

    inner_cylinder.stl   r = R_i, 0 <= z <= height        (static)
    outer_cylinder.stl   r = R_o, 0 <= z <= height        (rotates)
    bottom_inner.stl     z = 0, R_i <= r <= R_s           (static part of the split bottom)
    bottom_outer.stl     z = 0, R_s <= r <= R_o           (rotating ring)

Facet normals point into the granular domain (towards the axis gap between the cylinders and
up from the bottom). The number of segments along the circumference is the smallest that keeps
the chord error (sagitta) R (1 - cos(dpsi/2)) below --chord-error of --r-min at the part's
largest radius; the bottom is split into rings no wider than --ring-width, the cylinders into
rows no taller than --wall-segment (default one row: fewer facets cost LIGGGHTS less per step).
An angular sector (--start, --end in degrees) can be written instead of the full ring.

    python3 meshes/generate_meshes.py --out meshes/paper              # the paper's cell
    python3 meshes/generate_meshes.py --Ro 0.06 --Rs 0.045 --Ri 0.0147 --out meshes/demo

Only numpy is needed.
"""
import argparse
import json
import math
import os
import sys

import numpy as np


def segments_for(radius, sweep, max_chord_error):
    """Fewest segments over the sweep (radians) whose sagitta at `radius` is <= max_chord_error."""
    dpsi = 2.0 * math.acos(max(-1.0, 1.0 - max_chord_error / radius))
    return max(1, int(math.ceil(sweep / dpsi)))


def angles(start, end, n):
    return np.linspace(start, end, n + 1)


def cylinder(radius, height, psi, n_z, inward):
    """Triangles of the wall r = radius; normals towards the axis if inward, else outwards."""
    z = np.linspace(0.0, height, n_z + 1)
    c, s = np.cos(psi), np.sin(psi)
    tris = []
    for k in range(len(z) - 1):
        for i in range(len(psi) - 1):
            a = (radius * c[i], radius * s[i], z[k])
            b = (radius * c[i + 1], radius * s[i + 1], z[k])
            cc = (radius * c[i + 1], radius * s[i + 1], z[k + 1])
            d = (radius * c[i], radius * s[i], z[k + 1])
            # (a, b, cc) counter-clockwise seen from outside has an outward normal
            quad = [(a, b, cc), (a, cc, d)]
            tris += [(t[0], t[2], t[1]) for t in quad] if inward else quad
    return np.array(tris)


def annulus(r_in, r_out, psi, ring_width):
    """Triangles of the plane z = 0 between r_in and r_out, normals +z."""
    n_r = max(1, int(math.ceil((r_out - r_in) / ring_width)))
    r = np.linspace(r_in, r_out, n_r + 1)
    c, s = np.cos(psi), np.sin(psi)
    tris = []
    for k in range(n_r):
        for i in range(len(psi) - 1):
            a = (r[k] * c[i], r[k] * s[i], 0.0)
            b = (r[k + 1] * c[i], r[k + 1] * s[i], 0.0)
            cc = (r[k + 1] * c[i + 1], r[k + 1] * s[i + 1], 0.0)
            d = (r[k] * c[i + 1], r[k] * s[i + 1], 0.0)
            tris += [(a, b, cc), (a, cc, d)]
    return np.array(tris)


def normals(tris):
    n = np.cross(tris[:, 1] - tris[:, 0], tris[:, 2] - tris[:, 0])
    return n / np.linalg.norm(n, axis=1)[:, None]


def write_stl(path, name, tris):
    with open(path, "w") as f:
        f.write("solid {}\n".format(name))
        for t, n in zip(tris, normals(tris)):
            f.write("  facet normal {:.9e} {:.9e} {:.9e}\n    outer loop\n".format(*n))
            for v in t:
                f.write("      vertex {:.12e} {:.12e} {:.12e}\n".format(*v))
            f.write("    endloop\n  endfacet\n")
        f.write("endsolid {}\n".format(name))


def build(args):
    """The four parts as {name: triangles} plus the facts that tests and decks check."""
    start, end = math.radians(args.start), math.radians(args.end)
    sweep = end - start
    max_error = args.chord_error * args.r_min
    # Each part as coarse as its largest radius allows (the bottom parts meet at R_s without
    # sharing vertices: they are separate meshes).
    n_psi = {"inner_cylinder": segments_for(args.Ri, sweep, max_error),
             "outer_cylinder": segments_for(args.Ro, sweep, max_error),
             "bottom_inner": segments_for(args.Rs, sweep, max_error),
             "bottom_outer": segments_for(args.Ro, sweep, max_error)}
    radius = {"inner_cylinder": args.Ri, "outer_cylinder": args.Ro, "bottom_inner": args.Rs,
              "bottom_outer": args.Ro}
    psi = {k: angles(start, end, n) for k, n in n_psi.items()}
    n_z = max(1, int(math.ceil(args.height / args.wall_segment)))
    parts = {
        "inner_cylinder": cylinder(args.Ri, args.height, psi["inner_cylinder"], n_z, inward=False),
        "outer_cylinder": cylinder(args.Ro, args.height, psi["outer_cylinder"], n_z, inward=True),
        "bottom_inner": annulus(args.Ri, args.Rs, psi["bottom_inner"], args.ring_width),
        "bottom_outer": annulus(args.Rs, args.Ro, psi["bottom_outer"], args.ring_width),
    }
    info = {"R_i": args.Ri, "R_s": args.Rs, "R_o": args.Ro, "height": args.height,
            "start_deg": args.start, "end_deg": args.end, "segments": n_psi,
            "chord_error": {k: radius[k] * (1.0 - math.cos(0.5 * sweep / n)) for k, n in n_psi.items()},
            "chord_error_limit": max_error,
            "facets": {k: int(len(v)) for k, v in parts.items()}}
    return parts, info


def parse(argv):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--Ri", type=float, default=0.0147, help="inner cylinder radius [m] (0.0147)")
    p.add_argument("--Rs", type=float, default=0.085, help="split radius [m] (0.085)")
    p.add_argument("--Ro", type=float, default=0.110, help="outer cylinder radius [m] (0.110)")
    p.add_argument("--height", type=float, default=0.06, help="wall height [m] (0.06)")
    p.add_argument("--start", type=float, default=0.0, help="sector start angle [deg] (0)")
    p.add_argument("--end", type=float, default=360.0, help="sector end angle [deg] (360)")
    p.add_argument("--r-min", type=float, default=0.733e-3, help="smallest particle radius [m]")
    p.add_argument("--chord-error", type=float, default=0.01,
                   help="largest chord error as a fraction of --r-min (0.01)")
    p.add_argument("--ring-width", type=float, default=0.005,
                   help="largest radial facet size of the bottom [m] (0.005)")
    p.add_argument("--wall-segment", type=float, default=1e9,
                   help="largest vertical facet size of the cylinders [m] (default: one row; "
                        "LIGGGHTS' per-step cost grows with the number of facets)")
    p.add_argument("--out", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "paper"),
                   help="output directory")
    args = p.parse_args(argv)
    if not (0 < args.Ri < args.Rs < args.Ro):
        p.error("need 0 < R_i < R_s < R_o, got {}, {}, {}".format(args.Ri, args.Rs, args.Ro))
    if not (0 < args.end - args.start <= 360):
        p.error("need 0 < end - start <= 360 degrees")
    if min(args.height, args.r_min, args.chord_error, args.ring_width, args.wall_segment) <= 0:
        p.error("height, r-min, chord-error, ring-width and wall-segment must be > 0")
    return args


def main(argv=None):
    args = parse(argv)
    parts, info = build(args)
    os.makedirs(args.out, exist_ok=True)
    for name, tris in parts.items():
        write_stl(os.path.join(args.out, name + ".stl"), name, tris)
    with open(os.path.join(args.out, "mesh_info.json"), "w") as f:
        json.dump(info, f, indent=2)
    print("wrote {}: facets {}, largest chord error {:.2e} m (limit {:.2e} m)".format(
        args.out, info["facets"], max(info["chord_error"].values()), info["chord_error_limit"]))


if __name__ == "__main__":
    sys.exit(main())
