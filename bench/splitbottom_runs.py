"""One split-bottom run for the benchmarks: inputs/in.splitbottom through LIGGGHTS (serial or
under mpirun, by run_cases.run_deck), and the loop times LIGGGHTS prints for each `run`."""
import math
import os
import re
import sys

import pandas as pd

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "inputs", "verify"))
import run_cases  # noqa: E402

INPUTS = os.path.join(ROOT, "inputs")
DECK = os.path.join(INPUTS, "in.splitbottom")
LOOP = re.compile(r"Loop time of ([\d.e+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms")
TIMESTEP = re.compile(r"^timestep ([\d.e+-]+)\s*$", re.M)  # the deck's `timestep` commands, echoed


def contact_time(density, r_min, kn, gamma_n):
    """The deck's t_c (in.splitbottom): the damped linear contact of two of the smallest grains."""
    m_eff = density * 4.0 / 3.0 * math.pi * r_min ** 3 / 2
    return math.pi / math.sqrt(kn / m_eff - (gamma_n / (2 * m_eff)) ** 2)


def read_packing(path):
    """Grains of a LIGGGHTS data file (atom style sphere: id type diameter density x y z) and the
    box's lower z."""
    text = open(path).read()
    zlo = float(re.search(r"([-\d.e+]+) [-\d.e+]+ zlo zhi", text).group(1))
    rows = text[text.index("Atoms"):text.index("Velocities")].splitlines()[2:]
    values = [[float(v) for v in line.split()[:7]] for line in rows if line.strip()]
    return pd.DataFrame(values, columns=["id", "type", "diameter", "density", "x", "y", "z"]), zlo


def loops(text):
    """(seconds, steps, atoms) of each `run` in LIGGGHTS' output."""
    return [(float(t), int(s), int(n)) for t, _, s, n in LOOP.findall(text)]


def shear_loops(text):
    """(seconds, steps, atoms) of the deck's shear-stage runs (one per part when the stage writes
    restart files). A part that LIGGGHTS ended early on a signal (it writes a "Forced restart"
    and stops, and its loop line still names the steps it was asked for) is left out: its steps
    are run again from the last restart file."""
    start = text.find("in.splitbottom: shearing")
    if start < 0:
        return []
    parts, previous = [], start
    for match in LOOP.finditer(text, start):
        if "Forced restart written" not in text[previous:match.start()]:
            seconds, _, steps, atoms = match.groups()
            parts.append((float(seconds), int(steps), int(atoms)))
        previous = match.end()
    return parts


def run(liggghts, work, variables, nprocs=1, on_line=None):
    """Runs the deck with -var NAME VALUE for each of `variables` (stops with the output's tail
    if LIGGGHTS fails); returns (output, [(seconds, steps, atoms) of each run command]).
    on_line: called with each line of LIGGGHTS' output as it comes."""
    text = run_cases.run_deck(liggghts, DECK, dict({"here": INPUTS}, **variables), work, nprocs=nprocs,
                              on_line=on_line).stdout
    return text, loops(text)
