"""The r-z grid of the coarse-graining and its kernels: bins, a Gaussian (cutoff 3 w) or Lucy's
polynomial (the default of MercuryCG).

Quantities carried by points (grain centres, points along a contact's branch) are deposited
on the grid nodes with weights that sum to one per point (smooth kernels: the kernel at each
node within the cutoff, normalized over those nodes), so that sums over the grid conserve what
was deposited; the fields are these sums divided by the node's volume, an annulus sector of the
angular range.

The width w of both smooth kernels is their standard deviation along r (and along z), so that
a Gaussian and a Lucy kernel of the same w smooth alike. Lucy's kernel in the r-z plane,
phi(d) = 5 / (pi c^2) (1 + 3 q)(1 - q)^3 with q = d / c < 1, has the variance 5 c^2 / 56 per
coordinate: its cutoff is c = sqrt(56 / 5) w = 3.35 w (MercuryCG names Lucy's kernel by c).

Two implementations of the deposition: the compiled kernel (postproc/kernel/cg_kernel.cpp) and
the numpy path here, kept as the reference; `backend` chooses ('auto': compiled when built).
"""
import numpy as np

from . import kernel as compiled_kernel

KERNELS = {"bins": 0, "gauss": 1, "lucy": 2}
LUCY_CUTOFF_PER_WIDTH = np.sqrt(56.0 / 5.0)
GAUSS_CUTOFF_PER_WIDTH = 3.0


def lucy(d, cutoff):
    """Lucy's kernel in two dimensions, normalized: its integral over the plane is one."""
    q = np.asarray(d, dtype=float) / cutoff
    return np.where(q < 1.0, 5.0 / (np.pi * cutoff ** 2) * (1 + 3 * q) * (1 - q) ** 3, 0.0)


class Grid:
    def __init__(self, r_min, r_max, z_max, dr, dz, sweep=2 * np.pi, kernel="bins", width=None,
                 backend="auto"):
        if dr <= 0 or dz <= 0:
            raise ValueError("grid spacing dr, dz must be > 0 (got {}, {})".format(dr, dz))
        if kernel not in KERNELS:
            raise ValueError("kernel must be one of {} (got {!r})".format(", ".join(KERNELS), kernel))
        if width is not None and not width > 0:
            raise ValueError("kernel width must be > 0 (got {})".format(width))
        self.r_edges = np.arange(r_min, r_max + 0.5 * dr, dr)
        self.z_edges = np.arange(0.0, z_max + 0.5 * dz, dz)
        if len(self.r_edges) < 2 or len(self.z_edges) < 2:
            raise ValueError("the grid has no cell: r in [{}, {}], z in [0, {}]".format(r_min, r_max, z_max))
        self.r = 0.5 * (self.r_edges[1:] + self.r_edges[:-1])
        self.z = 0.5 * (self.z_edges[1:] + self.z_edges[:-1])
        self.dr, self.dz, self.sweep = dr, dz, sweep
        self.kernel = kernel
        self.width = width if width is not None else 0.5 * min(dr, dz)
        per_width = {"bins": 0.0, "gauss": GAUSS_CUTOFF_PER_WIDTH, "lucy": LUCY_CUTOFF_PER_WIDTH}[kernel]
        self.cutoff = per_width * self.width
        if kernel != "bins" and max(self.cutoff / dr, self.cutoff / dz) > 20:
            raise ValueError("kernel cutoff {:.3g} m spans more than 20 cells of {:.3g} x {:.3g} m: use a "
                             "coarser grid or a smaller width".format(self.cutoff, dr, dz))
        if kernel != "bins" and self.width < min(dr, dz) / 50:
            raise ValueError("kernel width {:.3g} m is below 1/50 of a cell ({:.3g} x {:.3g} m): use bins".format(
                self.width, dr, dz))
        self.shape = (len(self.r), len(self.z))
        r2 = self.r_edges[1:] ** 2 - self.r_edges[:-1] ** 2
        self.volume = np.outer(0.5 * sweep * r2, np.diff(self.z_edges))  # per node [m^3]
        self.backend = compiled_kernel.backend(backend)

    def kernel_arguments(self):
        """The grid as the compiled kernel takes it (keyword arguments)."""
        return dict(r0=float(self.r_edges[0]), z0=float(self.z_edges[0]), dr=float(self.dr), dz=float(self.dz),
                    nr=self.shape[0], nz=self.shape[1], kernel=KERNELS[self.kernel],
                    width=float(self.width), cutoff=float(self.cutoff))

    def weight(self, d2):
        """The smooth kernel's (unnormalized) weight at squared distance d2, zero beyond the cutoff."""
        inside = d2 <= self.cutoff ** 2
        if self.kernel == "gauss":
            return np.where(inside, np.exp(-0.5 * d2 / self.width ** 2), 0.0)
        q = np.sqrt(np.minimum(d2, self.cutoff ** 2)) / self.cutoff
        return np.where(inside, (1 + 3 * q) * (1 - q) ** 3, 0.0)

    def deposit(self, r, z, values):
        """Sum of values (n points x k quantities) over the grid: array (nr, nz, k)."""
        values = np.asarray(values, dtype=float).reshape(len(r), -1)
        out = np.zeros(self.shape + (values.shape[1],))
        if len(r) == 0:
            return out
        if self.backend == "compiled":
            compiled_kernel.load().deposit_values(out, np.asarray(r, float), np.asarray(z, float), values,
                                                  **self.kernel_arguments())
            return out
        return self.deposit_numpy(r, z, values, out)

    def deposit_numpy(self, r, z, values, out):
        with np.errstate(invalid="ignore"):  # a NaN position casts to an index off the grid
            i0 = np.floor((r - self.r_edges[0]) / self.dr).astype(int)
            j0 = np.floor((z - self.z_edges[0]) / self.dz).astype(int)
        if self.kernel == "bins":
            self._add(out, i0, j0, values, np.ones(len(r)))
            return out
        # Smooth kernels: nodes within the cutoff of each point, weights normalized per point.
        reach_i = int(np.ceil(self.cutoff / self.dr))
        reach_j = int(np.ceil(self.cutoff / self.dz))
        offsets = [(a, b) for a in range(-reach_i, reach_i + 1) for b in range(-reach_j, reach_j + 1)]
        weights, norm = [], np.zeros(len(r))
        for a, b in offsets:  # a loop over the kernel's footprint, vectorized over the points
            i, j = i0 + a, j0 + b
            inside = (i >= 0) & (i < self.shape[0]) & (j >= 0) & (j < self.shape[1])
            rn = self.r_edges[0] + (i + 0.5) * self.dr
            zn = self.z_edges[0] + (j + 0.5) * self.dz
            w = np.where(inside, self.weight((r - rn) ** 2 + (z - zn) ** 2), 0.0)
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
