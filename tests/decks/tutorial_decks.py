"""LIGGGHTS' own tutorial decks (package liggghts-doc) with one of our cohesion styles swapped in
for the model they use, on the pair style and on every wall, as a user would edit them:

- `cohesion <style>` replaces or joins the model keywords of `pair_style gran` and of each
  `fix wall/gran`, and the style's properties follow the deck's last `fix property/global`
  (one atom type, shared by grains and walls, as in the tutorials);
- `thermo_modify lost ignore` becomes `lost error`, so that a lost grain stops the run;
- VTK and STL dumps are dropped; the run lengths are scaled by `scale`;
- the bonds are recorded: the contact history of the pairs (compute pair/gran/local) and of the
  mesh walls (compute wall/gran/local) with `dump local`, and that of each primitive wall (its
  per-atom history fix) with `dump custom`, every `every` steps.

The first value of a contact history is the style's bond flag: LIGGGHTS builds the cohesion
model before the tangential one, and the tutorials' normal models (hooke, hertz) keep no
history.
"""
import glob
import math
import os
import re
import shutil

import numpy as np

TUTORIALS = "/usr/share/doc/liggghts/examples/LIGGGHTS/Tutorials_public"
STYLES = {"linear_irreversible": "linear/irreversible", "willett": "willett/capillary",
          "willett_migration": "willett/migration"}
MIGRATION_FILM_FRACTION = 0.01


def properties(style, r_min, density):
    """Property fixes for one atom type, scaled to the smallest grain (radius r_min [m]):
    linear/irreversible pulls with twice that grain's weight over a tenth of its radius; the
    Willett bridge holds 1% of its volume, with water's surface tension."""
    if style == "linear_irreversible":
        weight = density * 4.0 / 3.0 * math.pi * r_min ** 3 * 9.81
        f0 = 2.0 * weight
        return ("fix wg1 all property/global maxAdhesiveForce peratomtypepair 1 {:g}\n"
                "fix wg2 all property/global adhesionStiffness peratomtypepair 1 {:g}\n").format(f0, f0 / (0.1 * r_min))
    vb = 0.01 * 4.0 / 3.0 * math.pi * r_min ** 3
    if style == "willett_migration":
        # films of 1% of each grain's volume (walls share the grains' type: they take none),
        # bridges up to the film of the smallest grain; thermo's last line after the runs
        # gives the grains' volume and the liquid (liquid_check, below)
        return ("fix wg1 all property/global liquidBridgeVolumeMax peratomtypepair 1 {:g}\n"
                "fix wg2 all property/global liquidBridgeVolumeMin peratomtypepair 1 0\n"
                "fix wg3 all property/global surfaceTension scalar 0.072\n"
                "fix wg4 all property/global contactAngle peratomtype 20\n"
                "fix wg_liquid all liquid/migration film_fraction {:g}\n"
                "compute wg_liquid all liquid/migration\n").format(vb, MIGRATION_FILM_FRACTION)
    return ("fix wg1 all property/global liquidBridgeVolume peratomtypepair 1 {:g}\n"
            "fix wg2 all property/global surfaceTension scalar 0.072\n"
            "fix wg3 all property/global contactAngle peratomtype 20\n").format(vb)


def _with_cohesion(line, style):
    """The model keywords of a pair_style gran or fix wall/gran line with `cohesion style`, in
    the place LIGGGHTS reads it: after `model M [tangential T]`, before rolling_friction and
    surface (Factory::select_model takes the keywords in that order only)."""
    code = line.split("#", 1)[0].rstrip()
    code = re.sub(r"\s+cohesion\s+\S+", "", code)
    words = code.split()
    at = words.index("model") + 2
    if words[at:at + 1] == ["tangential"]:
        at += 2
    return " ".join(words[:at] + ["cohesion", style] + words[at:])


def _scaled_run(line, scale):
    words = line.split()
    if words[1].isdigit() and int(words[1]) > 1:
        steps = int(words[1])
        words[1] = str(max(1, int(round(steps * scale))))
    return " ".join(words)


def prepare(name, deck, style, workdir, r_min, density=2500.0, scale=1.0, every=500):
    """Copies tutorial `name` into workdir and writes the edited deck there; returns its path,
    the ids of the primitive walls and of the mesh wall observed. style None: the tutorial's
    own models (for the stock binary), only shortened, without dumps, with `lost error`. The
    deck ends by printing "final atoms N"."""
    src = os.path.join(TUTORIALS, name)
    dst = os.path.join(workdir, name + "-" + (style or "stock"))
    shutil.copytree(src, dst, ignore=shutil.ignore_patterns("post", "*.vtk"))
    os.makedirs(os.path.join(dst, "post"), exist_ok=True)
    with open(os.path.join(src, deck)) as f:
        lines = f.read().splitlines()
    last_property = max(k for k, l in enumerate(lines) if "property/global" in l.split("#")[0])
    out, primitive, mesh, observed_mesh, observed = [], [], [], [], False
    for k, line in enumerate(lines):
        words = line.split("#", 1)[0].split()
        head = words[:1]
        if head == ["pair_style"] and "gran" in words and style:
            line = _with_cohesion(line, STYLES[style])
        elif head == ["fix"] and len(words) > 3 and words[3] == "wall/gran" and style:
            line = _with_cohesion(line, STYLES[style])
            (primitive if "primitive" in words else mesh).append(words[1])
        elif head == ["dump"] or head == ["undump"]:
            continue
        elif head == ["thermo_modify"]:
            line = line.replace("lost ignore", "lost error")
        elif head == ["run"] and not observed and style:
            # LIGGGHTS accepts the local computes only before the first run, and a wall compute
            # only after its wall/gran fix: a mesh wall defined later is not observed.
            out.append("compute wg_pairs all pair/gran/local id history")
            out.append("dump wg_pairs all local {} post/bonds_pair.* c_wg_pairs[1] c_wg_pairs[2] c_wg_pairs[4]".format(every))
            for wall in primitive:
                out.append("dump wg_{0} all custom {1} post/bonds_{0}.* id f_history_{0}[1]".format(wall, every))
            if mesh:
                # compute wall/gran/local follows the last mesh wall/gran fix.
                out.append("compute wg_mesh all wall/gran/local id history")
                out.append("dump wg_mesh all local {} post/bonds_mesh.* c_wg_mesh[1] c_wg_mesh[2] c_wg_mesh[3] c_wg_mesh[4]".format(every))
                observed_mesh.append(mesh[-1])
            observed = True
        if head == ["run"]:
            line = _scaled_run(line, scale)
        out.append(line)
        if k == last_property and style:
            out.append(properties(style, r_min, density).rstrip())
    out += ["variable wg_atoms equal atoms", 'print "final atoms ${wg_atoms}"']
    if style == "willett_migration":
        out += ["compute wg_radius all property/atom radius", "variable wg_volume atom 4.0/3.0*PI*c_wg_radius^3",
                "compute wg_volume all reduce sum v_wg_volume",
                "thermo_style custom step atoms c_wg_volume c_wg_liquid[1] c_wg_liquid[4] c_wg_liquid[5] c_wg_liquid[6]",
                "thermo_modify norm no format float %.15g", "run 0",
                'print "liquid check done"']
    path = os.path.join(dst, "in.wetgran")
    with open(path, "w") as f:
        f.write("\n".join(out) + "\n")
    return path, primitive, observed_mesh


def _snapshots(pattern):
    """The tables of dump files `pattern` (LIGGGHTS puts the step for the *), in step order."""
    found = {}
    for path in glob.glob(pattern):
        with open(path) as f:
            lines = f.read().splitlines()
        header = next(k for k, l in enumerate(lines) if l.startswith(("ITEM: ENTRIES", "ITEM: ATOMS")))
        columns = len(lines[header].split()) - 2
        rows = [[float(x) for x in l.split()] for l in lines[header + 1:] if l.strip()]
        found[int(lines[1])] = np.array(rows, dtype=float).reshape(-1, columns)
    return [found[step] for step in sorted(found)]


def bond_events(snapshots, unordered=False):
    """Bonds formed and ruptured between consecutive snapshots (a bond is keyed by all columns
    but the last, the flag: the two atom ids of a pair, the atom id of a primitive wall
    contact, mesh, triangle and atom of a mesh contact), the largest number alive at once, and
    the set of flag values seen (a bond flag is 0 or 1). unordered: the key's columns are
    sorted (LIGGGHTS may list a pair either way round)."""
    formed = ruptured = alive_max = 0
    flags = set()
    previous = set()
    for rows in snapshots:
        flags.update(np.unique(rows[:, -1]).tolist())
        keys = rows[rows[:, -1] != 0.0, :-1]
        now = {tuple(sorted(k) if unordered else k) for k in keys}
        formed += len(now - previous)
        ruptured += len(previous - now)
        alive_max = max(alive_max, len(now))
        previous = now
    return {"formed": formed, "ruptured": ruptured, "alive_max": alive_max, "flags": flags,
            "snapshots": len(snapshots)}


def observed_bonds(deck_dir, primitive, mesh):
    """bond_events of the pairs and of each observed wall (name -> dict)."""
    post = os.path.join(deck_dir, "post")
    walls = list(primitive) + (["mesh"] if mesh else [])
    return {name: bond_events(_snapshots(os.path.join(post, "bonds_{}.*".format(name))), unordered=name == "pair")
            for name in ["pair"] + walls}
