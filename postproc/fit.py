"""Fits of the coarse-grained fields: the shear band (eq. 11) and the yield locus (eq. 12)."""
import numpy as np
import pandas as pd
from scipy import stats
from scipy.optimize import curve_fit
from scipy.special import erf


def erf_profile(r, r_c, w):
    """Eq. 11: omega / (2 pi f_rot) = (1 + erf((r - R_c) / W)) / 2."""
    return 0.5 * (1.0 + erf((r - r_c) / w))


def shear_band(fields, geometry, f_rot, min_cells=4):
    """R_c(z), W(z) and their standard errors (from the fit's covariance), one row per height
    with at least min_cells unmasked cells and a fit whose errors are below the cell's width."""
    rows = []
    omega_wall = 2.0 * np.pi * f_rot
    for z, layer in fields.groupby("z"):
        layer = layer[layer["omega"].notna()]
        if len(layer) < min_cells:
            continue
        try:
            p, cov = curve_fit(erf_profile, layer["r"].to_numpy(), layer["omega"].to_numpy() / omega_wall,
                               p0=(geometry["R_s"], 0.1 * (geometry["R_o"] - geometry["R_i"])),
                               bounds=([geometry["R_i"], 1e-5], [geometry["R_o"], geometry["R_o"]]))
        except (RuntimeError, ValueError):
            continue
        err = np.sqrt(np.diag(cov))
        if not np.all(np.isfinite(err)) or np.any(err > geometry["R_o"] - geometry["R_i"]):
            continue  # the data do not determine the profile (e.g. a layer that barely moves)
        rows.append({"z": float(z), "R_c": p[0], "R_c_err": err[0], "W": p[1], "W_err": err[1]})
    return pd.DataFrame(rows, columns=["z", "R_c", "R_c_err", "W", "W_err"])


def yield_locus(fields, rate_threshold, confidence=0.95):
    """Eq. 12, |tau| = mu_m p + c, fitted to the cells whose strain rate exceeds the threshold
    (paper: 0.08 1/s). Returns mu_m, c with standard errors and confidence half-widths, and the
    fit through the origin (c = 0) for dry material."""
    cells = fields[(fields["strain_rate"] > rate_threshold) & fields["p"].notna() & fields["tau"].notna()]
    out = {"n_cells": int(len(cells)), "rate_threshold": rate_threshold, "confidence": confidence}
    if len(cells) < 3:
        out.update(mu_m=None, mu_m_err=None, c=None, c_err=None, mu_m_origin=None, mu_m_origin_err=None)
        return out
    p, tau = cells["p"].to_numpy(), cells["tau"].to_numpy()
    fit = stats.linregress(p, tau)
    t = stats.t.ppf(0.5 + 0.5 * confidence, len(cells) - 2)
    origin = np.sum(p * tau) / np.sum(p * p)
    resid = tau - origin * p
    origin_err = np.sqrt(np.sum(resid ** 2) / (len(p) - 1) / np.sum(p * p))
    out.update(mu_m=fit.slope, mu_m_err=fit.stderr, mu_m_ci=t * fit.stderr,
               c=fit.intercept, c_err=fit.intercept_stderr, c_ci=t * fit.intercept_stderr,
               r_value=fit.rvalue, mu_m_origin=origin, mu_m_origin_err=origin_err)
    return out


def band_at_height(band, column, z):
    """A column of shear_band's result (a DataFrame or its records) at height z, linear between
    the fitted heights; NaN outside them or with fewer than two."""
    rows = sorted((b["z"], b[column]) for b in (band.to_dict(orient="records") if hasattr(band, "to_dict") else band)
                  if b.get(column) is not None and np.isfinite(b[column]))
    if len(rows) < 2 or z < rows[0][0] or z > rows[-1][0]:
        return np.nan
    zs, values = zip(*rows)
    return float(np.interp(z, zs, values))


def away_from_walls(fields, geometry, margin):
    """The cells farther than margin from the bottom and both cylinders (the yield locus's)."""
    return fields[(fields["z"] > margin) & (fields["r"] > geometry["R_i"] + margin)
                  & (fields["r"] < geometry["R_o"] - margin)]
