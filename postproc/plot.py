"""Figures of one run (fields, shear band, yield locus, force-overlap scatter) and of several
runs side by side (WCPT7 2014, Figs. 2-6)."""
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from .fit import erf_profile  # noqa: E402

MAPS = [("solid_fraction", "solid fraction", None), ("density", "density [kg/m^3]", None),
        ("omega_ratio", "omega / (2 pi f_rot)", (0, 1)), ("strain_rate", "strain rate [1/s]", None),
        ("p", "pressure p [Pa]", None), ("tau", "|tau| [Pa]", None),
        ("viscosity", "apparent viscosity |tau|/strain rate (log10) [Pa s]", None),
        ("inertial_number", "inertial number I (log10)", None)]


def _label(info):
    params = info.get("model_params") or {}
    extra = " V_b={:g} nl".format(params["V_b"] * 1e12) if "V_b" in params else ""
    return "{}{}".format(info["model"], extra)


def _finish(fig, ax, xlabel, ylabel, title, path, legend=True):
    """Labels, legend, layout, a PNG, and the figure closed."""
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=10)
    if legend:
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def field_maps(fields, band, info, path):
    g = info["geometry"]
    def log10(column):
        return np.log10(fields[column].where(fields[column] > 0))
    table = fields.assign(omega_ratio=fields["omega"] / (2 * np.pi * info["f_rot"]),
                          inertial_number=log10("inertial_number"), viscosity=log10("viscosity"))
    fig, axes = plt.subplots(2, 4, figsize=(20, 8))
    for ax, (column, title, limits) in zip(axes.flat, MAPS):
        grid = table.pivot(index="z", columns="r", values=column)
        kw = {"vmin": limits[0], "vmax": limits[1]} if limits else {}
        mesh = ax.pcolormesh(grid.columns * 1e3, grid.index * 1e3, grid.to_numpy(), shading="nearest", **kw)
        fig.colorbar(mesh, ax=ax)
        if column == "omega_ratio":
            _band_lines(ax, band)
        ax.axvline(g["R_s"] * 1e3, color="r", lw=1, ls=":")
        ax.set_title(title, fontsize=10)
        ax.set_xlabel("r [mm]")
        ax.set_ylabel("z [mm]")
    fig.suptitle("{} scene, {}: fields averaged over the angle and t in [{:g}, {:g}] s".format(
        info["scene"], _label(info), *info["window"]))
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def shear_band_profiles(fields, band, info, path):
    g = info["geometry"]
    fig, ax = plt.subplots(figsize=(7, 5))
    layers = list(fields.groupby("z"))
    for z, layer in layers[:: max(1, len(layers) // 6)]:
        layer = layer[layer["omega"].notna()]
        line, = ax.plot(layer["r"] * 1e3, layer["omega"] / (2 * np.pi * info["f_rot"]), "o", ms=3,
                        label="z = {:.1f} mm".format(z * 1e3))
        fit = band[np.isclose(band["z"], z)]
        if len(fit):
            r = np.linspace(g["R_i"], g["R_o"], 200)
            ax.plot(r * 1e3, erf_profile(r, fit["R_c"].iloc[0], fit["W"].iloc[0]), "-", color=line.get_color(), lw=1)
    ax.axvline(g["R_s"] * 1e3, color="r", lw=1, ls=":", label="R_s")
    _finish(fig, ax, "r [mm]", "omega / (2 pi f_rot)",
            "{}: angular velocity and erf fits (eq. 11)".format(_label(info)), path)


def force_overlap(contacts, info, path):
    """Figs. 2-3: normal force against overlap of every pair contact of one snapshot."""
    fig, ax = plt.subplots(figsize=(7, 5))
    if contacts is not None and len(contacts):
        x1 = contacts[["x1", "y1", "z1"]].to_numpy()
        x2 = contacts[["x2", "y2", "z2"]].to_numpy()
        n = (x1 - x2) / np.linalg.norm(x1 - x2, axis=1)[:, None]
        fn = np.einsum("ij,ij->i", contacts[["fx", "fy", "fz"]].to_numpy(), n)
        keep = fn != 0
        delta = contacts["delta"].to_numpy()[keep] * 1e6
        ax.plot(delta, fn[keep] * 1e3, ".", ms=2, alpha=0.5)
        if keep.sum() > 100:  # frame the bulk; say how many lie beyond
            lo, hi = np.percentile(delta, [0.05, 99.95])
            flo, fhi = np.percentile(fn[keep] * 1e3, [0.05, 99.95])
            pad = 0.05 * (hi - lo)
            ax.set_xlim(lo - pad, hi + pad)
            ax.set_ylim(flo - 0.05 * (fhi - flo), fhi + 0.05 * (fhi - flo))
            outside = int(np.sum((delta < lo - pad) | (delta > hi + pad)))
            ax.text(0.02, 0.95, "{} of {} contacts beyond the frame".format(outside, int(keep.sum())),
                    transform=ax.transAxes, fontsize=8, va="top")
    ax.axhline(0, color="k", lw=0.5)
    ax.axvline(0, color="k", lw=0.5)
    _finish(fig, ax, "overlap delta [um]", "normal force [mN] (> 0 repulsive)",
            "{}: all pair contacts with a force, last snapshot".format(_label(info)), path, legend=False)


def yield_locus(runs, path, rate_threshold):
    """Figs. 5a/6: |tau| against p of the sheared cells, with the fits of eq. 12."""
    fig, ax = plt.subplots(figsize=(7, 5))
    for k, (info, fields, locus) in enumerate(runs):
        cells = fields[fields["strain_rate"] > rate_threshold]
        color = "C{}".format(k)
        ax.plot(cells["p"], cells["tau"], ".", color=color, ms=4, alpha=0.6)
        if locus.get("mu_m") is not None:
            p = np.linspace(0, np.nanmax(fields["p"]), 50)
            ax.plot(p, locus["mu_m"] * p + locus["c"], "-", color=color,
                    label="{}: mu_m={:.3f}+-{:.3f}, c={:.2f}+-{:.2f} Pa".format(
                        _label(info), locus["mu_m"], locus["mu_m_err"], locus["c"], locus["c_err"]))
    _finish(fig, ax, "pressure p [Pa]", "shear stress |tau| [Pa]",
            "yield locus: cells with strain rate > {:g} 1/s".format(rate_threshold), path)


def shear_bands(runs, path):
    """Fig. 4: R_c and R_c -/+ W against height for several runs."""
    fig, ax = plt.subplots(figsize=(7, 5))
    for k, (info, band) in enumerate(runs):
        color = "C{}".format(k)
        ax.plot(band["R_c"] * 1e3, band["z"] * 1e3, "-", color=color, lw=2, label=_label(info))
        ax.plot((band["R_c"] - band["W"]) * 1e3, band["z"] * 1e3, "--", color=color, lw=1)
        ax.plot((band["R_c"] + band["W"]) * 1e3, band["z"] * 1e3, "--", color=color, lw=1)
    _finish(fig, ax, "r [mm]", "z [mm]", "shear band: R_c (solid) and R_c -/+ W (dashed)", path)


def cohesion_against_volume(points, path):
    """Fig. 5b: macroscopic cohesion c against the liquid bridge volume."""
    fig, ax = plt.subplots(figsize=(6, 4.5))
    vb, c, err = zip(*points)
    ax.errorbar(np.array(vb) * 1e12, c, yerr=err, fmt="o-")
    _finish(fig, ax, "liquid bridge volume V_b [nl]", "macroscopic cohesion c [Pa]",
            "c against V_b (eq. 12 fits)", path, legend=False)


def band_evolution(evolution, info, path, n_heights=3):
    """R_c and W against time (window middles) at a few heights: does the band settle?"""
    fig, (ax_r, ax_w) = plt.subplots(1, 2, figsize=(11, 4.2))
    heights = sorted(evolution["z"].unique())
    picks = [heights[round(k * (len(heights) - 1) / max(n_heights - 1, 1))] for k in range(n_heights)] if heights else []
    for z in sorted(set(picks)):
        rows = evolution[evolution["z"] == z]
        t = 0.5 * (rows["t_first"] + rows["t_last"])
        ax_r.errorbar(t, rows["R_c"] * 1e3, yerr=rows["R_c_err"] * 1e3, marker="o", capsize=3,
                      label="z = {:.1f} mm".format(z * 1e3))
        ax_w.errorbar(t, rows["W"] * 1e3, yerr=rows["W_err"] * 1e3, marker="o", capsize=3,
                      label="z = {:.1f} mm".format(z * 1e3))
    n = int(evolution["n_snapshots"].max()) if len(evolution) else 0
    title = "{} scene, {}: shear band per window of {} snapshots".format(info["scene"], _label(info), n)
    ax_r.set_xlabel("t [s]")
    ax_r.set_ylabel("R_c [mm]")
    ax_r.set_title(title, fontsize=10)
    ax_r.legend(fontsize=8)
    _finish(fig, ax_w, "t [s]", "W [mm]", "width of the band (eq. 11), fit errors as bars", path)


LIQUID_MAPS = [("liquid_film", "liquid in films per volume"), ("liquid_bridges", "liquid in bridges per volume"),
               ("saturation", "saturation: liquid / pore volume")]


def _band_lines(ax, band):
    if len(band):
        ax.plot(band["R_c"] * 1e3, band["z"] * 1e3, "w-", lw=2)
        ax.plot((band["R_c"] - band["W"]) * 1e3, band["z"] * 1e3, "w--", lw=1)
        ax.plot((band["R_c"] + band["W"]) * 1e3, band["z"] * 1e3, "w--", lw=1)


def liquid_maps(fields, band, info, path, split=None):
    """r-z maps of the liquid (liquid migration): in films, in bridges, the saturation; the shear
    band (R_c, R_c +- W) drawn over them; `split` (postproc.liquid.band_and_outside) in the title."""
    fig, axes = plt.subplots(1, 3, figsize=(16, 4.6))
    for ax, (column, title) in zip(axes, LIQUID_MAPS):
        grid = fields.pivot(index="z", columns="r", values=column)
        mesh = ax.pcolormesh(grid.columns * 1e3, grid.index * 1e3, grid.to_numpy(), shading="nearest")
        fig.colorbar(mesh, ax=ax)
        _band_lines(ax, band)
        ax.axvline(info["geometry"]["R_s"] * 1e3, color="r", lw=1, ls=":")
        ax.set_title(title, fontsize=10)
        ax.set_xlabel("r [mm]")
        ax.set_ylabel("z [mm]")
    note = ""
    if split and split.get("saturation_ratio") is not None:
        note = "\nsaturation in the band {:.4f}, outside {:.4f} (ratio {:.3f}); white: R_c and R_c +- W".format(
            split["band"]["saturation"], split["outside"]["saturation"], split["saturation_ratio"])
    fig.suptitle("{} scene, {}: liquid averaged over the angle and t in [{:g}, {:g}] s{}".format(
        info["scene"], _label(info), *info["window"], note), fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def liquid_evolution(log, windows, info, path):
    """The liquid in films and in bridges over the whole run (fix liquid/migration's log), with
    its total; with windows (--every), beside it the saturation inside and outside the band."""
    panels = 2 if windows is not None and len(windows) else 1
    fig, axes = plt.subplots(1, panels, figsize=(6 * panels, 4.2), squeeze=False)
    ax_l = axes[0, 0]
    if log is not None:
        t = log["step"] * info["dt"]
        for column, label in (("films", "in films"), ("in_bridges", "in bridges"), ("total", "total")):
            ax_l.plot(t, log[column] * 1e9, label=label)
        drift = (log["total"] / log["total"].iloc[0] - 1).abs().max()
        ax_l.set_title("{} scene, {}: liquid of the simulated cell\n(total conserved to {:.1e} relative)".format(
            info["scene"], _label(info), drift), fontsize=10)
        ax_l.legend(fontsize=8)
    ax_l.set_xlabel("t [s] (from the start of the shear)")
    ax_l.set_ylabel("liquid [mm^3]")
    if panels == 2:
        ax_r = axes[0, 1]
        t = 0.5 * (windows["t_first"] + windows["t_last"])
        ax_r.plot(t, windows["saturation_band"], "o-", label="in the band (|r - R_c| <= W)")
        ax_r.plot(t, windows["saturation_outside"], "s-", label="outside the band")
        _finish(fig, ax_r, "t [s]", "saturation (liquid / pore volume)", "saturation per window", path)
        return
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
