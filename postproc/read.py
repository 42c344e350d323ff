"""Reading LIGGGHTS text dumps and the run description.

Columns are found by the names of the ITEM: header lines, never by position; particle files
(`dump custom`, ITEM: ATOMS) and contact files (`dump local`, ITEM: ENTRIES) are told apart by
that header, pair and wall contacts by their number of columns (run_info.json names them).
A file may hold one snapshot or many; snapshots are yielded one at a time, so memory stays
bounded by one snapshot.
"""
import glob
import json
import os

import numpy as np
import pandas as pd

PARTICLES, CONTACTS = "particles", "contacts"
PARTICLE_COLUMNS = ("id", "type", "x", "y", "z", "vx", "vy", "vz", "radius", "mass")


class DumpError(ValueError):
    """A dump that cannot be read; the message names the file and what is wrong."""


def _snapshot_starts(lines, path):
    starts = [i for i, l in enumerate(lines) if l.startswith("ITEM: TIMESTEP")]
    if not starts:
        raise DumpError("{}: not a LIGGGHTS dump: no 'ITEM: TIMESTEP' line".format(path))
    return starts


def _parse_snapshot(lines, path):
    """lines of one snapshot -> (kind, step, DataFrame)."""
    try:
        step = int(lines[1])
    except (IndexError, ValueError):
        raise DumpError("{}: no timestep after 'ITEM: TIMESTEP'".format(path))
    header = next((i for i, l in enumerate(lines) if l.startswith(("ITEM: ATOMS", "ITEM: ENTRIES"))), None)
    if header is None:
        raise DumpError("{} (step {}): no 'ITEM: ATOMS' or 'ITEM: ENTRIES' header with column names".format(path, step))
    kind = PARTICLES if lines[header].startswith("ITEM: ATOMS") else CONTACTS
    names = lines[header].split()[2:]
    if not names:
        raise DumpError("{} (step {}): the {} header names no columns".format(path, step, lines[header][:12]))
    count_line = next((i for i, l in enumerate(lines) if l.startswith("ITEM: NUMBER OF")), None)
    expected = int(lines[count_line + 1]) if count_line is not None else None
    body = [l for l in lines[header + 1:] if l.strip()]
    if expected is not None and len(body) != expected:
        raise DumpError("{} (step {}): truncated: {} rows of {} announced".format(path, step, len(body), expected))
    if not body:
        return kind, step, pd.DataFrame(columns=names, dtype=float)
    try:
        data = np.array(" ".join(body).split(), dtype=float)
    except ValueError:
        raise DumpError("{} (step {}): a row holds text that is not a number".format(path, step))
    if data.size != len(body) * len(names):
        raise DumpError("{} (step {}): rows do not all have the {} columns of the header".format(path, step, len(names)))
    return kind, step, pd.DataFrame(data.reshape(len(body), len(names)), columns=names)


def _steps_in(path):
    """The timesteps of a dump file, streamed (the index is built without holding the file)."""
    steps, after_item = [], False
    with open(path) as f:
        for line in f:
            if after_item:
                try:
                    steps.append(int(line))
                except ValueError:
                    raise DumpError("{}: no timestep after 'ITEM: TIMESTEP'".format(path))
            after_item = line.startswith("ITEM: TIMESTEP")
    if not steps:
        raise DumpError("{}: not a LIGGGHTS dump: no 'ITEM: TIMESTEP' line".format(path))
    return steps


def iter_snapshots(path):
    """Yields (kind, step, frame) for each snapshot in a dump file."""
    with open(path) as f:
        lines = f.read().splitlines()
    starts = _snapshot_starts(lines, path)
    for a, b in zip(starts, starts[1:] + [len(lines)]):
        yield _parse_snapshot(lines[a:b], path)


def read_dump(path):
    """The first snapshot of a dump file as a DataFrame (.attrs: step, kind)."""
    kind, step, frame = next(iter_snapshots(path))
    frame.attrs.update(step=step, kind=kind)
    return frame


def snapshot_files(run_dir, pattern="*.dump"):
    """Dump files of a run matching a glob, in timestep order of their names."""
    def order(f):
        digits = "".join(c if c.isdigit() else " " for c in os.path.basename(f)).split()
        return int(digits[-1]) if digits else -1
    return sorted(glob.glob(os.path.join(run_dir, pattern)), key=order)


def run_info(run_dir):
    path = os.path.join(run_dir, "run_info.json")
    if not os.path.exists(path):
        raise DumpError("{}: no run_info.json (not an in.splitbottom output directory?)".format(run_dir))
    with open(path) as f:
        return json.load(f)


def name_contact_columns(frame, info):
    """Renames c_pgl[k] / c_wgl[k] columns with the names in run_info.json; returns
    (kind 'pair' or 'wall', renamed frame)."""
    n = frame.shape[1]
    for kind, key in (("pair", "contact_columns"), ("wall", "wall_contact_columns")):
        names = info.get(key, [])
        if n == len(names):
            return kind, frame.set_axis(names, axis=1)
    raise DumpError("a contact dump with {} columns matches neither contact_columns ({}) nor "
                    "wall_contact_columns ({}) of run_info.json".format(
                        n, len(info.get("contact_columns", [])), len(info.get("wall_contact_columns", []))))


def snapshots_in_window(run_dir, info, tmin, tmax, progress=None):
    """Yields (time, {'particles': frame, 'pair': frame, 'wall': frame}) for each output step
    of the run with tmin <= t <= tmax (t = step * dt), reading one step at a time."""
    by_step = {}
    for path in snapshot_files(run_dir):
        for step in _steps_in(path):
            by_step.setdefault(step, []).append(path)
    slack = 0.5 * info["dt"]  # the window's ends fall on whole steps
    steps = [s for s in sorted(by_step) if tmin - slack <= s * info["dt"] <= tmax + slack]
    if not steps:
        raise DumpError("{}: no snapshot in the time window [{}, {}] s (steps {}..{} found)".format(
            run_dir, tmin, tmax, min(by_step, default=None), max(by_step, default=None)))
    for k, step in enumerate(steps):
        if progress:
            progress(k, len(steps))
        parts = {}
        for path in by_step[step]:
            for kind, s, frame in iter_snapshots(path):
                if s != step:
                    continue
                if kind == PARTICLES:
                    missing = [c for c in PARTICLE_COLUMNS if c not in frame.columns]
                    if missing:
                        raise DumpError("{}: particle dump lacks the columns {}".format(path, missing))
                    parts["particles"] = frame
                else:
                    contact_kind, named = name_contact_columns(frame, info)
                    parts[contact_kind] = named
        if "particles" not in parts:
            raise DumpError("{}: no particle dump for step {}".format(run_dir, step))
        yield step * info["dt"], parts
    if progress:
        progress(len(steps), len(steps))
