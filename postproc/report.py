"""Fitted numbers as a person reads them: each value with its error, to the digits the error
allows (the error to two significant digits, the value to the same decimal place), and the
headline results of a run (R_c and W at a few heights, mu_m, c) as Markdown."""
import math


def with_error(value, error, unit="", scale=1.0):
    """'0.161 ± 0.004' style text of value ± error (both divided by scale, then unit appended).
    The error keeps two significant digits; the value is rounded to the error's last digit;
    values below 1e-4 or from 1e6 on share a power of ten with their error.
    Without a usable error the value gets four significant digits and '(no error)'."""
    if value is None or not math.isfinite(value):
        return "n/a"
    v = value / scale
    suffix = " " + unit if unit else ""
    if error is None or not math.isfinite(error) or error <= 0:
        return "{:.4g}{} (no error)".format(v, suffix)
    e = error / scale
    magnitude = int(math.floor(math.log10(abs(v) if v != 0 else e)))
    if magnitude < -4 or magnitude >= 6:  # a common power of ten: (1.60 ± 0.21)e-15
        text = with_error(v / 10.0 ** magnitude, e / 10.0 ** magnitude)
        return "({})e{}{}".format(text, magnitude, suffix)
    decimals = 1 - int(math.floor(math.log10(e)))  # two significant digits of the error
    if decimals <= 0:  # error of 10 or more: integers, rounded to the error's digits
        step = 10.0 ** (-decimals)
        return "{:.0f} ± {:.0f}{}".format(round(v / step) * step, round(e / step) * step, suffix)
    return "{:.{d}f} ± {:.{d}f}{}".format(v, e, suffix, d=decimals)


def headline(summary, fractions=(0.25, 0.5, 0.75)):
    """Markdown lines: the run's shear band at the fitted heights nearest to the given fractions
    of the filling height H, and its yield locus."""
    band = summary.get("shear_band") or []
    locus = summary.get("yield_locus") or {}
    lines = []
    if band:
        H = summary["geometry"]["H"]
        picks = sorted({min(range(len(band)), key=lambda k: abs(band[k]["z"] - f * H)) for f in fractions})
        lines.append("| z [mm] | R_c [mm] | W [mm] |")
        lines.append("|---|---|---|")
        for k in picks:
            row = band[k]
            lines.append("| {:.2f} | {} | {} |".format(row["z"] * 1e3, with_error(row["R_c"], row["R_c_err"], scale=1e-3),
                                                       with_error(row["W"], row["W_err"], scale=1e-3)))
    else:
        lines.append("no height with a fitted shear band")
    lines.append("")
    lines.append("- yield locus |tau| = mu_m p + c over {} cells: mu_m = {}, c = {} (standard errors of the fit)".format(
        locus.get("n_cells"), with_error(locus.get("mu_m"), locus.get("mu_m_err")),
        with_error(locus.get("c"), locus.get("c_err"), "Pa")))
    if locus.get("mu_m_origin") is not None:
        lines.append("- through the origin (c = 0): mu_m = {}".format(
            with_error(locus["mu_m_origin"], locus.get("mu_m_origin_err"))))
    return lines
