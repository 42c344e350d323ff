"""Reading LIGGGHTS text dumps: columns by the names of their ITEM: header, never by position."""
import glob
import json
import os
import re

import numpy as np
import pandas as pd


def read_dump(path):
    """One snapshot of a `dump custom` (ITEM: ATOMS ...) or `dump local` (ITEM: ENTRIES ...)
    file as a DataFrame with the header's column names; the timestep in .attrs['step']."""
    with open(path) as f:
        lines = f.read().splitlines()
    try:
        step = int(lines[lines.index("ITEM: TIMESTEP") + 1])
        header = next(i for i, l in enumerate(lines) if l.startswith(("ITEM: ATOMS", "ITEM: ENTRIES")))
    except (ValueError, StopIteration, IndexError):
        raise ValueError("{}: not a LIGGGHTS dump (no ITEM: TIMESTEP or ITEM: ATOMS/ENTRIES line)".format(path))
    names = lines[header].split()[2:]
    rows = [l.split() for l in lines[header + 1:] if l.strip()]
    if any(len(r) != len(names) for r in rows):
        raise ValueError("{}: rows do not have the {} columns of the header".format(path, len(names)))
    frame = pd.DataFrame(np.array(rows, dtype=float).reshape(-1, len(names)), columns=names)
    frame.attrs["step"] = step
    return frame


def snapshot_files(run_dir, pattern):
    """Files of a run matching a glob (e.g. 'particles.*.dump'), in timestep order."""
    files = glob.glob(os.path.join(run_dir, pattern))

    def step(f):
        numbers = re.findall(r"(\d+)", os.path.basename(f))
        return int(numbers[-1]) if numbers else -1

    return sorted(files, key=step)


def run_info(run_dir):
    with open(os.path.join(run_dir, "run_info.json")) as f:
        return json.load(f)
