"""One split-bottom run for the benchmarks: inputs/in.splitbottom through LIGGGHTS (serial or
under mpirun, by run_cases.run_deck), and the loop times LIGGGHTS prints for each `run`."""
import math
import os
import re
import struct
import sys
import time

import pandas as pd

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "inputs", "verify"))
import run_cases  # noqa: E402

INPUTS = os.path.join(ROOT, "inputs")
DECK = os.path.join(INPUTS, "in.splitbottom")
LOOP = re.compile(r"Loop time of ([\d.e+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms"
                  r"(?:, finish time ([^\n]+))?")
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


def read_pause_log(path):
    """[(stopped, resumed)] epoch seconds of the pauses in a log of lines "<epoch> stop|cont"
    (bench/pause_runs.py, benchmeta.paused with a log); a stop without its cont lasts until now."""
    pauses, stopped = [], None
    for line in open(path):
        words = line.split()
        if len(words) == 2 and words[1] == "stop" and stopped is None:
            stopped = float(words[0])
        elif len(words) == 2 and words[1] == "cont" and stopped is not None:
            pauses.append((stopped, float(words[0])))
            stopped = None
    return pauses + ([(stopped, time.time())] if stopped is not None else [])


def paused_within(pauses, start, end):
    """Seconds of the pauses that fall in [start, end]."""
    return sum(max(0.0, min(end, b) - max(start, a)) for a, b in pauses)


def loop_seconds(seconds, finish, pauses):
    """A loop's time without the pauses that fell in it (LIGGGHTS prints when it finished, to the
    second, in this machine's time zone)."""
    seconds = float(seconds)
    if not pauses or not finish:
        return seconds
    end = time.mktime(time.strptime(finish.strip(), "%a %b %d %H:%M:%S %Y"))
    return seconds - paused_within(pauses, end - seconds, end)


def loops(text, pauses=None):
    """(seconds, steps, atoms) of each `run` in LIGGGHTS' output; with pauses (read_pause_log),
    the seconds the run was not stopped."""
    return [(loop_seconds(t, finish, pauses), int(s), int(n)) for t, _, s, n, finish in LOOP.findall(text)]


def restart_step(path):
    """The time step a LIGGGHTS 3.8 restart file was written at: its header is (flag, value)
    pairs, strings as (flag, length, bytes): VERSION, SMALLINT, TAGINT, BIGINT, UNITS, then
    NTIMESTEP as a 64-bit integer (write_restart.cpp, WriteRestart::header)."""
    with open(path, "rb") as f:
        head = f.read(4096)
    offset = 0

    def take(fmt):
        nonlocal offset
        value = struct.unpack_from(fmt, head, offset)
        offset += struct.calcsize(fmt)
        return value

    for kind in ("string", "int", "int", "int", "string"):
        _flag, value = take("<ii")
        if kind == "string":
            offset += value
    flag, = take("<i")
    if flag != 5:
        sys.exit("{}: not a LIGGGHTS 3.8 restart file (no time step where expected)".format(path))
    return take("<q")[0]


def shear_loop_matches(text):
    """The LOOP matches of the deck's shear-stage runs (one per part when the stage writes restart
    files). A part that LIGGGHTS ended early on a signal (it writes a "Forced restart" and stops,
    and its loop line still names the steps it was asked for) is left out: its steps are run
    again from the last restart file."""
    start = text.find("in.splitbottom: shearing")
    if start < 0:
        return []
    matches, previous = [], start
    for match in LOOP.finditer(text, start):
        if "Forced restart written" not in text[previous:match.start()]:
            matches.append(match)
        previous = match.end()
    return matches


def shear_loops(text, pauses=None):
    """(seconds, steps, atoms) of the deck's shear-stage runs (shear_loop_matches), as loops()
    gives them."""
    parts = []
    for match in shear_loop_matches(text):
        seconds, _, steps, atoms, finish = match.groups()
        parts.append((loop_seconds(seconds, finish, pauses), int(steps), int(atoms)))
    return parts


def run(liggghts, work, variables, nprocs=1, on_line=None):
    """Runs the deck with -var NAME VALUE for each of `variables` (stops with the output's tail
    if LIGGGHTS fails); returns (output, [(seconds, steps, atoms) of each run command]).
    on_line: called with each line of LIGGGHTS' output as it comes."""
    variables = dict({"here": INPUTS}, **variables)
    deck = os.path.join(variables["here"], "in.splitbottom")  # the deck of those inputs (default DECK)
    text = run_cases.run_deck(liggghts, deck, variables, work, nprocs=nprocs, on_line=on_line).stdout
    return text, loops(text)
