#!/usr/bin/env python3
"""Called by in.splitbottom (LIGGGHTS `shell`) before anything runs: creates the output and
packing directories, removes the dumps of an earlier run in the output directory (so that
post-processing sees this run only), writes the cell's meshes for the filling stage (tall
cylinders) and the shear stage, and ${OUT}/sector.in with the box and insertion planes of the
simulated part of the ring (the full ring, or a periodic sector [0, SECTOR) degrees).

    prepare.py OUT PACKING_DIR R_i R_s R_o FILL_HEIGHT WALL_HEIGHT R_MIN R_MAX SECTOR PACKING

${OUT}/sector.in also says whether PACKING exists (packing_exists, for -var fill 2).
"""
import glob
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "meshes"))
import generate_meshes  # noqa: E402


def mesh_overhang_deg(r_i, r_max):
    """How far the meshes of a sector reach past both faces: two grain diameters at the inner
    radius, so that a grain whose centre is just outside the sector (between re-neighbourings)
    still meets a face, not a mesh edge. Only owned grains meet walls; their images never do."""
    return math.degrees(4.0 * r_max / r_i)


def sector_box(r_o, start_deg, end_deg, margin):
    """Bounding box (x, y) of the disk sector [start, end] of radius r_o (and its apex), plus a margin."""
    xs, ys = [0.0], [0.0]
    for k in range(721):
        phi = math.radians(start_deg + (end_deg - start_deg) * k / 720.0)
        xs.append(r_o * math.cos(phi))
        ys.append(r_o * math.sin(phi))
    return min(xs) - margin, max(xs) + margin, min(ys) - margin, max(ys) + margin


def write_sector_include(path, r_i, r_o, r_max, sector, packing):
    """Variables for fill.in: sector_on, the box (it holds the meshes) and face 2's inward normal."""
    on = 0.0 < sector < 360.0
    margin = 2.0 * r_max
    if on:
        overhang = mesh_overhang_deg(r_i, r_max)
        box = sector_box(r_o, -overhang, sector + overhang, margin)
    else:
        box = (-r_o - margin, r_o + margin, -r_o - margin, r_o + margin)
    angle = math.radians(sector)
    with open(path, "w") as f:
        f.write("# Written by splitbottom/prepare.py: the simulated part of the ring.\n")
        f.write("variable sector_on equal {}\n".format(1 if on else 0))
        f.write("variable box_xlo equal {!r}\nvariable box_xhi equal {!r}\n".format(box[0], box[1]))
        f.write("variable box_ylo equal {!r}\nvariable box_yhi equal {!r}\n".format(box[2], box[3]))
        f.write("variable face2_nx equal {!r}\nvariable face2_ny equal {!r}\n".format(math.sin(angle), -math.cos(angle)))
        f.write("variable part_fraction equal {!r}\n".format(sector / 360.0 if on else 1.0))
        f.write("variable packing_exists equal {}\n".format(1 if os.path.exists(packing) else 0))


def main(argv):
    out, packing_dir, r_i, r_s, r_o, fill_h, wall_h, r_min, r_max, sector, packing = argv
    sector = float(sector)
    os.makedirs(out, exist_ok=True)
    os.makedirs(packing_dir, exist_ok=True)
    for old in glob.glob(os.path.join(out, "*.dump")) + glob.glob(os.path.join(out, "*.vtk")):
        os.remove(old)
    extent = []
    if 0.0 < sector < 360.0:
        overhang = mesh_overhang_deg(float(r_i), float(r_max))
        extent = ["--start={!r}".format(-overhang), "--end={!r}".format(sector + overhang)]
    for stage, height in (("fill", fill_h), ("shear", wall_h)):
        generate_meshes.main(["--Ri", r_i, "--Rs", r_s, "--Ro", r_o, "--height", height,
                              "--r-min", r_min, "--out", os.path.join(out, "meshes", stage)] + extent)
    write_sector_include(os.path.join(out, "sector.in"), float(r_i), float(r_o), float(r_max), sector, packing)


if __name__ == "__main__":
    main(sys.argv[1:])
