#!/usr/bin/env python3
"""Called by in.splitbottom (LIGGGHTS `shell`) before anything runs: creates the output and
packing directories, removes the dumps of an earlier run in the output directory (so that
post-processing sees this run only), writes the cell's meshes for the filling stage (tall
cylinders) and the shear stage (the four parts, and the deck's two meshes made of them: static
and rotating walls), and ${OUT}/sector.in with the box and insertion planes of the
simulated part of the ring (the full ring, or a periodic sector [0, SECTOR) degrees). The
meshes of a sector reach past its faces (mesh_overhang_deg); the rotating ones also back by the
rotation of the run, F_ROT x T_SHEAR turns.

    prepare.py OUT PACKING_DIR R_i R_s R_o FILL_HEIGHT WALL_HEIGHT R_MIN R_MAX SECTOR PACKING F_ROT T_SHEAR

${OUT}/sector.in also says whether PACKING exists (packing_exists, for -var fill 2).
"""
import glob
import math
import os
import shutil
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "meshes"))
import generate_meshes  # noqa: E402


def mesh_overhang_deg(r_i, r_max):
    """How far the meshes of a sector reach past both faces: two grain diameters at the inner
    radius, so that a grain whose centre is just outside the sector (between re-neighbourings)
    still meets a face, not a mesh edge. Only owned grains meet walls; their images never do."""
    return math.degrees(4.0 * r_max / r_i)


ROTATING_PARTS = ("outer_cylinder", "bottom_outer")
# The deck's two meshes, one per motion: LIGGGHTS sweeps every local grain once per mesh and
# step (its mesh contact store), whatever the mesh's size, so four parts cost twice two.
WALL_MESHES = {"static_walls": ("inner_cylinder", "bottom_inner"), "rotating_walls": ROTATING_PARTS}


def mesh_extents(sector, overhang, rotation):
    """(start, end) in degrees of the static and of the rotating meshes of a sector, or None
    (full ring). The rotating ones (outer cylinder, bottom ring) turn counter-clockwise by
    `rotation` over the run: they start that much earlier, so that they cover the sector to the
    end; when that would close the ring, they are full rings."""
    static = (-overhang, sector + overhang)
    if sector + 2.0 * overhang + rotation >= 360.0:
        return static, None
    return static, (-overhang - rotation, sector + overhang)


def write_wall_meshes(directory):
    """static_walls.stl and rotating_walls.stl in `directory`: the STL parts there, each mesh's
    parts as solids of one file in the order of WALL_MESHES (LIGGGHTS reads several solids)."""
    for mesh, parts in WALL_MESHES.items():
        with open(os.path.join(directory, mesh + ".stl"), "w") as out:
            for part in parts:
                with open(os.path.join(directory, part + ".stl")) as f:
                    out.write(f.read())


def write_sector_include(path, r_o, r_max, sector, packing):
    """Variables for fill.in: sector_on, the box and face 2's inward normal. The box is the full
    ring's also for a sector: it then holds the rotating meshes for any length of run, also when
    a packing is reused for a longer shear (empty bins cost LIGGGHTS next to nothing)."""
    on = 0.0 < sector < 360.0
    margin = 2.0 * r_max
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
    out, packing_dir, r_i, r_s, r_o, fill_h, wall_h, r_min, r_max, sector, packing, f_rot, t_shear = argv
    sector = float(sector)
    rotation = 360.0 * float(f_rot) * float(t_shear)  # degrees the ring turns in the shear stage
    os.makedirs(out, exist_ok=True)
    os.makedirs(packing_dir, exist_ok=True)
    for old in glob.glob(os.path.join(out, "*.dump")) + glob.glob(os.path.join(out, "*.vtk")):
        os.remove(old)
    on = 0.0 < sector < 360.0
    static, rotating = mesh_extents(sector, mesh_overhang_deg(float(r_i), float(r_max)), rotation) if on else (None, None)

    def meshes(directory, height, extent):
        args = ["--Ri", r_i, "--Rs", r_s, "--Ro", r_o, "--height", height, "--r-min", r_min, "--out", directory]
        if extent:
            args += ["--start={!r}".format(extent[0]), "--end={!r}".format(extent[1])]
        generate_meshes.main(args)

    for stage, height in (("fill", fill_h), ("shear", wall_h)):
        directory = os.path.join(out, "meshes", stage)
        meshes(directory, height, static)
        if on and stage == "shear":
            # The rotating parts, with their own extent (full rings when `rotating` is None).
            rot_dir = os.path.join(directory, "rotating")
            meshes(rot_dir, height, rotating)
            for part in ROTATING_PARTS:
                shutil.move(os.path.join(rot_dir, part + ".stl"), os.path.join(directory, part + ".stl"))
        write_wall_meshes(directory)
    write_sector_include(os.path.join(out, "sector.in"), float(r_o), float(r_max), sector, packing)


if __name__ == "__main__":
    main(sys.argv[1:])
