"""The r-z grid of the coarse-graining and its kernels (bins or a Gaussian with cutoff 3 w).

Quantities carried by points (grain centres, points along a contact's branch) are deposited
on the grid nodes with weights that sum to one per point (for the Gaussian: normalized over
the nodes within the cutoff), so that sums over the grid conserve what was deposited; the
fields are these sums divided by the node's volume, an annulus sector of the angular range.
"""
import numpy as np


class Grid:
    def __init__(self, r_min, r_max, z_max, dr, dz, sweep=2 * np.pi, kernel="bins", width=None):
        if dr <= 0 or dz <= 0:
            raise ValueError("grid spacing dr, dz must be > 0 (got {}, {})".format(dr, dz))
        if kernel not in ("bins", "gauss"):
            raise ValueError("kernel must be 'bins' or 'gauss' (got {!r})".format(kernel))
        self.r_edges = np.arange(r_min, r_max + 0.5 * dr, dr)
        self.z_edges = np.arange(0.0, z_max + 0.5 * dz, dz)
        if len(self.r_edges) < 2 or len(self.z_edges) < 2:
            raise ValueError("the grid has no cell: r in [{}, {}], z in [0, {}]".format(r_min, r_max, z_max))
        self.r = 0.5 * (self.r_edges[1:] + self.r_edges[:-1])
        self.z = 0.5 * (self.z_edges[1:] + self.z_edges[:-1])
        self.dr, self.dz, self.sweep = dr, dz, sweep
        self.kernel = kernel
        self.width = width if width is not None else 0.5 * min(dr, dz)
        self.shape = (len(self.r), len(self.z))
        r2 = self.r_edges[1:] ** 2 - self.r_edges[:-1] ** 2
        self.volume = np.outer(0.5 * sweep * r2, np.diff(self.z_edges))  # per node [m^3]

    def deposit(self, r, z, values):
        """Sum of values (n points x k quantities) over the grid: array (nr, nz, k)."""
        values = np.asarray(values, dtype=float).reshape(len(r), -1)
        out = np.zeros(self.shape + (values.shape[1],))
        if len(r) == 0:
            return out
        if self.kernel == "bins":
            i = np.floor((r - self.r_edges[0]) / self.dr).astype(int)
            j = np.floor((z - self.z_edges[0]) / self.dz).astype(int)
            self._add(out, i, j, values, np.ones(len(r)))
            return out
        # Gaussian: nodes within 3 w of each point, weights normalized per point.
        reach_i = int(np.ceil(3 * self.width / self.dr))
        reach_j = int(np.ceil(3 * self.width / self.dz))
        i0 = np.floor((r - self.r_edges[0]) / self.dr).astype(int)
        j0 = np.floor((z - self.z_edges[0]) / self.dz).astype(int)
        offsets = [(a, b) for a in range(-reach_i, reach_i + 1) for b in range(-reach_j, reach_j + 1)]
        weights, norm = [], np.zeros(len(r))
        for a, b in offsets:  # a loop over the kernel's footprint, vectorized over the points
            i, j = i0 + a, j0 + b
            inside = (i >= 0) & (i < self.shape[0]) & (j >= 0) & (j < self.shape[1])
            rn = self.r_edges[0] + (i + 0.5) * self.dr
            zn = self.z_edges[0] + (j + 0.5) * self.dz
            d2 = (r - rn) ** 2 + (z - zn) ** 2
            w = np.where(inside & (d2 <= 9 * self.width ** 2), np.exp(-0.5 * d2 / self.width ** 2), 0.0)
            weights.append(w)
            norm += w
        norm = np.where(norm > 0, norm, 1.0)
        for (a, b), w in zip(offsets, weights):
            self._add(out, i0 + a, j0 + b, values, w / norm)
        return out

    def _add(self, out, i, j, values, w):
        ok = (i >= 0) & (i < self.shape[0]) & (j >= 0) & (j < self.shape[1]) & (w > 0)
        flat = i[ok] * self.shape[1] + j[ok]
        n = self.shape[0] * self.shape[1]
        for k in range(values.shape[1]):
            out[..., k] += np.bincount(flat, weights=values[ok, k] * w[ok], minlength=n).reshape(self.shape)
