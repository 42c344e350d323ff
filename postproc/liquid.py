"""Where the liquid is, with liquid migration (cohesion willett/migration): the liquid of the
coarse-grained fields inside the shear band against outside it, and the totals that fix
liquid/migration logs (runs' liquid.txt)."""
import os

import numpy as np
import pandas as pd

LOG_COLUMNS = ["step", "total", "films", "in_bridges", "bridges", "ruptures", "dropped"]


def read_log(run_dir):
    """The run's liquid.txt (models/willett_migration.in), or None if it has none."""
    path = os.path.join(run_dir, "liquid.txt")
    if not os.path.exists(path):
        return None
    return pd.read_csv(path, comment="#", sep=r"\s+", names=LOG_COLUMNS)


def in_band(fields, band):
    """Cells whose centre lies within the band, |r - R_c(z)| <= W(z), with R_c and W interpolated
    between the fitted heights (cells above or below them: outside)."""
    inside = np.zeros(len(fields), dtype=bool)
    if band is None or len(band) < 2:
        return inside
    band = band.sort_values("z")
    z = fields["z"].to_numpy()
    covered = (z >= band["z"].iloc[0]) & (z <= band["z"].iloc[-1])
    r_c = np.interp(z, band["z"], band["R_c"])
    width = np.interp(z, band["z"], band["W"])
    return covered & (np.abs(fields["r"].to_numpy() - r_c) <= width)


def band_and_outside(fields, band):
    """Liquid per volume (films, bridges, all), saturation (per pore volume) and content (per grain
    volume), volume-weighted over the cells with grains, inside the band and outside it, and the
    ratios inside/outside."""
    if "liquid" not in fields.columns:
        return None
    inside = in_band(fields, band)
    filled = fields["solid_fraction"].notna().to_numpy()
    result = {}
    for name, mask in (("band", inside & filled), ("outside", ~inside & filled)):
        v = fields["volume"].to_numpy()[mask]
        if v.sum() == 0:
            result[name] = None
            continue
        part = fields[mask]
        mean = lambda column: float(np.nansum(part[column].to_numpy() * v) / v.sum())  # noqa: E731
        result[name] = {"liquid_film": mean("liquid_film"), "liquid_bridges": mean("liquid_bridges"),
                        "liquid": mean("liquid"), "solid_fraction": mean("solid_fraction"),
                        "cells": int(mask.sum())}
        pores = 1.0 - result[name]["solid_fraction"]
        result[name]["saturation"] = result[name]["liquid"] / pores if pores > 0 else None
        # liquid per grain volume: what a grain carries, whatever the dilation of its cell
        result[name]["content"] = result[name]["liquid"] / result[name]["solid_fraction"]
    if result["band"] and result["outside"] and result["outside"]["saturation"]:
        result["saturation_ratio"] = result["band"]["saturation"] / result["outside"]["saturation"]
        result["content_ratio"] = result["band"]["content"] / result["outside"]["content"]
    return result


def per_window(windows, min_snapshots=1):
    """The band/outside split of each window of cli.coarse_grain's --every result (windows of
    fewer than min_snapshots snapshots left out), one row per window."""
    rows = []
    for k, (t_first, t_last, n, table, band) in enumerate(windows):
        if n < min_snapshots:
            continue
        split = band_and_outside(table, band)
        row = {"window": k, "t_first": t_first, "t_last": t_last, "n_snapshots": n}
        for where in ("band", "outside"):
            for quantity in ("saturation", "content", "liquid_bridges", "liquid_film"):
                row["{}_{}".format(quantity, where)] = (split[where] or {}).get(quantity)
        rows.append(row)
    return pd.DataFrame(rows)
