"""Reading LIGGGHTS text dumps and the run description.

Columns are found by the names of the ITEM: header lines, never by position; particle files
(`dump custom`, ITEM: ATOMS) and contact files (`dump local`, ITEM: ENTRIES) are told apart by
that header, pair and wall contacts by their number of columns (run_info.json names them).
A file may hold one snapshot or many; snapshots are yielded one at a time, so memory stays
bounded by one snapshot.
"""
import glob
import io
import json
import os

import numpy as np
import pandas as pd

PARTICLES, CONTACTS = "particles", "contacts"
PARTICLE_COLUMNS = ("id", "type", "x", "y", "z", "vx", "vy", "vz", "radius", "mass")


class DumpError(ValueError):
    """A dump that cannot be read; the message names the file and what is wrong."""


_TIMESTEP = b"ITEM: TIMESTEP"


def _snapshot_starts(data, path):
    """Byte offsets of the snapshots ('ITEM: TIMESTEP' at a line start) in a dump's bytes."""
    starts, at = [], data.find(_TIMESTEP)
    while at >= 0:
        if at == 0 or data[at - 1:at] == b"\n":
            starts.append(at)
        at = data.find(_TIMESTEP, at + 1)
    if not starts:
        raise DumpError("{}: not a LIGGGHTS dump: no 'ITEM: TIMESTEP' line".format(path))
    return starts


def _parse_body_strictly(body, names, path, step):
    """Rows of numbers, every row with len(names) of them (the slow path, for its diagnoses)."""
    lines = [l for l in body.decode(errors="replace").splitlines() if l.strip()]
    try:
        data = np.array(" ".join(lines).split(), dtype=float)
    except ValueError:
        raise DumpError("{} (step {}): a row holds text that is not a number".format(path, step))
    if data.size != len(lines) * len(names):
        raise DumpError("{} (step {}): rows do not all have the {} columns of the header".format(path, step, len(names)))
    return pd.DataFrame(data.reshape(len(lines), len(names)), columns=names)


def _parse_snapshot(data, path):
    """bytes of one snapshot -> (kind, step, DataFrame). The rows go to pandas' C parser; a
    snapshot it cannot read as numbers (or that it pads with NaN) is read again strictly for
    a message that says what is wrong."""
    head, rows_at, header_line, count_line = [], 0, None, None
    while True:  # the ITEM: lines and their values, up to the column header
        end = data.find(b"\n", rows_at)
        line = data[rows_at:end if end >= 0 else len(data)].decode(errors="replace")
        head.append(line)
        rows_at = len(data) if end < 0 else end + 1
        if line.startswith(("ITEM: ATOMS", "ITEM: ENTRIES")):
            header_line = line
            break
        if line.startswith("ITEM: NUMBER OF"):
            count_line = len(head)
        if end < 0:
            break
    try:
        step = int(head[1])
    except (IndexError, ValueError):
        raise DumpError("{}: no timestep after 'ITEM: TIMESTEP'".format(path))
    if header_line is None:
        raise DumpError("{} (step {}): no 'ITEM: ATOMS' or 'ITEM: ENTRIES' header with column names".format(path, step))
    kind = PARTICLES if header_line.startswith("ITEM: ATOMS") else CONTACTS
    names = header_line.split()[2:]
    if not names:
        raise DumpError("{} (step {}): the {} header names no columns".format(path, step, header_line[:12]))
    body = data[rows_at:]
    expected = int(head[count_line]) if count_line is not None and count_line < len(head) else None
    n_rows = body.count(b"\n") + (0 if body.endswith(b"\n") or not body else 1)
    if expected is not None and n_rows != expected:  # blank lines are no rows
        n_rows = sum(1 for l in body.split(b"\n") if l.strip())
    if expected is not None and n_rows != expected:
        raise DumpError("{} (step {}): truncated: {} rows of {} announced".format(path, step, n_rows, expected))
    if n_rows == 0 or (len(body) < 256 and not body.strip()):  # (no copy of a large body)
        return kind, step, pd.DataFrame(columns=names, dtype=float)
    try:
        frame = pd.read_csv(io.BytesIO(body), sep=r"\s+", header=None, names=names, index_col=False)
        numeric = all(dtype.kind == "f" or dtype.kind == "i" for dtype in frame.dtypes)
    except (ValueError, pd.errors.ParserError):
        numeric = False
    if not numeric or frame.isna().to_numpy().any():
        frame = _parse_body_strictly(body, names, path, step)
    return kind, step, frame.astype(float, copy=False)


def _steps_in(path):
    """The timesteps of a dump file (a byte search for the ITEM: TIMESTEP lines)."""
    with open(path, "rb") as f:
        data = f.read()
    steps = []
    for at in _snapshot_starts(data, path):
        line_end = data.find(b"\n", at)
        value_end = data.find(b"\n", line_end + 1) if line_end >= 0 else -1
        try:
            steps.append(int(data[line_end + 1:value_end if value_end >= 0 else len(data)]))
        except ValueError:
            raise DumpError("{}: no timestep after 'ITEM: TIMESTEP'".format(path))
    return steps


def iter_snapshots(path):
    """Yields (kind, step, frame) for each snapshot in a dump file."""
    with open(path, "rb") as f:
        data = f.read()
    starts = _snapshot_starts(data, path)
    for a, b in zip(starts, starts[1:] + [len(data)]):
        yield _parse_snapshot(data[a:b], path)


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
