"""Continuum fields of a split-bottom run on an r-z grid, averaged over the angle and the time
window (WCPT7 2014, section 3): solid fraction, density, cylindrical velocity, angular velocity,
strain rate, stress (kinetic + contact), pressure, shear stress, viscosity, inertial number; with
liquid migration (dump columns f_liquidFilm, f_liquidBridges: cohesion willett/migration) also
the liquid per volume in films and in bridges and the local saturation (liquid over pore volume).
Each grain's liquid, film and its own shares of its bridges, is counted at its centre.

Stress: sigma = (1/V) [ sum_grains m v'(x)v' + sum_contacts f (x) l ], compression positive,
with v' the velocity relative to the local mean, f the force on the first grain of a contact and
l the branch vector from the second centre to the first (walls: from the contact point to the
grain's centre). Each contact's f (x) l is spread along its branch (8 points), so that a branch
crossing cells contributes to each in proportion to its length in it. Tensors are taken in
cylindrical components (r, psi, z) at each point before the angular average.
"""
import numpy as np
import pandas as pd

from . import kernel as compiled_kernel

COMPONENTS = ("rr", "pp", "zz", "rp", "rz", "pz")
LIQUID_COLUMNS = ("f_liquidFilm", "f_liquidBridges")  # m^3 per grain (fix liquid/migration)
BRANCH_POINTS = 8


def _cylindrical(ax, ay, az, c, s):
    return ax * c + ay * s, -ax * s + ay * c, az


def _sym_outer(a, b):
    ar, ap, az = a
    br, bp, bz = b
    return np.column_stack([ar * br, ap * bp, az * bz, 0.5 * (ar * bp + ap * br),
                            0.5 * (ar * bz + az * br), 0.5 * (ap * bz + az * bp)])


class CoarseGrainer:
    """Accumulates snapshots on a postproc.grid.Grid; `fields()` turns the sums into fields."""

    def __init__(self, grid, psi_range=None):
        self.grid = grid
        self.psi_range = psi_range  # (start, end) radians, None: full ring
        self.n_snapshots = 0
        self.particle_sums = np.zeros(grid.shape + (13,))
        self.contact_sums = np.zeros(grid.shape + (6,))
        self.mass_in_range = 0.0  # sum over snapshots of the mass whose centre is on the grid
        self.liquid_sums = None     # (film, bridges) per cell, when the dumps carry liquid

    def merge(self, other):
        """Adds the snapshots of another CoarseGrainer on the same grid (sums are additive)."""
        if other.grid is not self.grid:
            raise ValueError("merge: the two coarse-grainers must share one grid")
        self.particle_sums += other.particle_sums
        self.contact_sums += other.contact_sums
        self.mass_in_range += other.mass_in_range
        self.n_snapshots += other.n_snapshots
        if other.liquid_sums is not None:
            self.liquid_sums = other.liquid_sums + (0.0 if self.liquid_sums is None else self.liquid_sums)

    def _in_sector(self, x, y):
        if self.psi_range is None:
            return np.ones(len(x), dtype=bool)
        psi = np.mod(np.arctan2(y, x) - self.psi_range[0], 2 * np.pi)
        return psi <= (self.psi_range[1] - self.psi_range[0])

    def add_liquid(self, frame):
        if LIQUID_COLUMNS[0] not in frame.columns:
            return
        x, y, z = (frame[c].to_numpy(dtype=float) for c in ("x", "y", "z"))
        keep = self._in_sector(x, y)
        values = frame[list(LIQUID_COLUMNS)].to_numpy(dtype=float)[keep]
        sums = self.grid.deposit(np.hypot(x[keep], y[keep]), z[keep], values)
        self.liquid_sums = sums if self.liquid_sums is None else self.liquid_sums + sums

    def add_particles(self, frame):
        g = self.grid
        self.add_liquid(frame)
        if g.backend == "compiled":
            self.mass_in_range += compiled_kernel.load().deposit_grains(
                self.particle_sums, frame[["x", "y", "z"]].to_numpy(dtype=float),
                frame[["vx", "vy", "vz"]].to_numpy(dtype=float), frame["mass"].to_numpy(dtype=float),
                frame["radius"].to_numpy(dtype=float), psi_range=self.psi_range, **g.kernel_arguments())
            self.n_snapshots += 1
            return
        x, y, z = (frame[c].to_numpy() for c in ("x", "y", "z"))
        keep = self._in_sector(x, y)
        x, y, z = x[keep], y[keep], z[keep]
        m = frame["mass"].to_numpy()[keep]
        rad = frame["radius"].to_numpy()[keep]
        r = np.hypot(x, y)
        c, s = x / r, y / r
        v = _cylindrical(frame["vx"].to_numpy()[keep], frame["vy"].to_numpy()[keep],
                         frame["vz"].to_numpy()[keep], c, s)
        mvv = m[:, None] * _sym_outer(v, v)
        values = np.column_stack([m, m * v[0], m * v[1], m * v[2], mvv, 4.0 / 3.0 * np.pi * rad ** 3,
                                  np.ones(len(m)), m * v[1] / r])
        self.particle_sums += g.deposit(r, z, values)
        on_grid = (r >= g.r_edges[0]) & (r < g.r_edges[-1]) & (z >= g.z_edges[0]) & (z < g.z_edges[-1])
        self.mass_in_range += m[on_grid].sum()
        self.n_snapshots += 1

    def add_branches(self, start, end, force):
        """Contacts: force on the grain at `end`, branch from `start` to `end` (n x 3 each)."""
        start, end, force = (np.asarray(a, dtype=float).reshape(-1, 3) for a in (start, end, force))
        if len(force) == 0:
            return
        if self.grid.backend == "compiled":
            compiled_kernel.load().deposit_branches(self.contact_sums, start, end, force, psi_range=self.psi_range,
                                                    points=BRANCH_POINTS, **self.grid.kernel_arguments())
            return
        branch = end - start
        t = (np.arange(BRANCH_POINTS) + 0.5) / BRANCH_POINTS
        points = start[:, None, :] + t[None, :, None] * branch[:, None, :]  # n x K x 3
        px, py, pz = (points[..., k].ravel() for k in range(3))
        keep = self._in_sector(px, py)
        r = np.hypot(px, py)
        c, s = px / r, py / r
        f = np.repeat(force, BRANCH_POINTS, axis=0)
        l = np.repeat(branch, BRANCH_POINTS, axis=0)
        tensor = _sym_outer(_cylindrical(f[:, 0], f[:, 1], f[:, 2], c, s),
                            _cylindrical(l[:, 0], l[:, 1], l[:, 2], c, s)) / BRANCH_POINTS
        self.contact_sums += self.grid.deposit(r[keep], pz[keep], tensor[keep])

    def add_pair_contacts(self, frame):
        x1 = frame[["x1", "y1", "z1"]].to_numpy()
        x2 = frame[["x2", "y2", "z2"]].to_numpy()
        self.add_branches(x2, x1, frame[["fx", "fy", "fz"]].to_numpy())

    def add_wall_contacts(self, frame):
        self.add_branches(frame[["cx", "cy", "cz"]].to_numpy(), frame[["x", "y", "z"]].to_numpy(),
                          frame[["fx", "fy", "fz"]].to_numpy())

    def fields(self, particle_density, diameter, min_samples=1):
        """The fields as a tidy DataFrame, one row per cell; cells with fewer than min_samples
        grain centres over the window are masked (NaN), not zero."""
        if self.n_snapshots == 0:
            raise ValueError("no snapshot was added")
        g = self.grid
        n = self.n_snapshots
        vol = g.volume[..., None]
        P = self.particle_sums / (vol * n)
        mass = self.particle_sums[..., 0]
        n_samples = self.particle_sums[..., 11]
        masked = n_samples < min_samples
        with np.errstate(invalid="ignore", divide="ignore"):
            density = P[..., 0]
            u = self.particle_sums[..., 1:4] / mass[..., None]
            kinetic = P[..., 4:10] - density[..., None] * _sym_outer(
                (u[..., 0].ravel(), u[..., 1].ravel(), u[..., 2].ravel()),
                (u[..., 0].ravel(), u[..., 1].ravel(), u[..., 2].ravel())).reshape(g.shape + (6,))
            contact = self.contact_sums / (vol * n)
            stress = kinetic + contact
            R = np.broadcast_to(g.r[:, None], g.shape)
            # omega: mass average of each grain's v_psi / r (exact for a rigid rotation, where
            # u_psi / r of the cell centre is off by the spread of radii within the cell)
            omega = self.particle_sums[..., 12] / mass
            omega_masked = np.where(masked, np.nan, omega)
            d_r = np.gradient(omega_masked, g.dr, axis=0) if g.shape[0] > 1 else np.full(g.shape, np.nan)
            d_z = np.gradient(omega_masked, g.dz, axis=1) if g.shape[1] > 1 else np.full(g.shape, np.nan)
            strain_rate = 0.5 * R * np.sqrt(d_r ** 2 + d_z ** 2)
            p = stress[..., 0:3].sum(axis=-1) / 3.0
            tau = np.sqrt(stress[..., 3] ** 2 + stress[..., 5] ** 2)
            viscosity = tau / strain_rate
            inertial = strain_rate * diameter / np.sqrt(p / particle_density)
        columns = {
            "r": R, "z": np.broadcast_to(g.z[None, :], g.shape),
            "solid_fraction": P[..., 10], "density": density,
            "v_r": u[..., 0], "v_psi": u[..., 1], "v_z": u[..., 2], "omega": omega,
            "strain_rate": strain_rate, "p": p, "tau": tau, "viscosity": viscosity,
            "inertial_number": inertial,
        }
        if self.liquid_sums is not None:
            liquid = self.liquid_sums / (vol * n)
            columns["liquid_film"], columns["liquid_bridges"] = liquid[..., 0], liquid[..., 1]
            columns["liquid"] = liquid[..., 0] + liquid[..., 1]
            with np.errstate(invalid="ignore", divide="ignore"):
                columns["saturation"] = columns["liquid"] / (1.0 - P[..., 10])
        for k, comp in enumerate(COMPONENTS):
            columns["sigma_" + comp] = stress[..., k]
            columns["sigma_contact_" + comp] = contact[..., k]
        table = pd.DataFrame({k: np.asarray(v, dtype=float).ravel() for k, v in columns.items()})
        table.loc[masked.ravel(), [c for c in table.columns if c not in ("r", "z")]] = np.nan
        table["n_samples"] = n_samples.ravel()
        table["volume"] = np.broadcast_to(g.volume, g.shape).ravel()
        return table
