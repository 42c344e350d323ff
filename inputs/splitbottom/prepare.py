#!/usr/bin/env python3
"""Called by in.splitbottom (LIGGGHTS `shell`) before anything runs: creates the output and
packing directories, removes the dumps of an earlier run in the output directory (so that
post-processing sees this run only), and writes the cell's meshes for the filling stage (tall
cylinders) and the shear stage.

    prepare.py OUT PACKING_DIR R_i R_s R_o FILL_HEIGHT WALL_HEIGHT R_MIN
"""
import glob
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "meshes"))
import generate_meshes  # noqa: E402


def main(argv):
    out, packing_dir, r_i, r_s, r_o, fill_h, wall_h, r_min = argv
    os.makedirs(out, exist_ok=True)
    os.makedirs(packing_dir, exist_ok=True)
    for old in glob.glob(os.path.join(out, "*.dump")) + glob.glob(os.path.join(out, "*.vtk")):
        os.remove(old)
    for stage, height in (("fill", fill_h), ("shear", wall_h)):
        generate_meshes.main(["--Ri", r_i, "--Rs", r_s, "--Ro", r_o, "--height", height,
                              "--r-min", r_min, "--out", os.path.join(out, "meshes", stage)])


if __name__ == "__main__":
    main(sys.argv[1:])
