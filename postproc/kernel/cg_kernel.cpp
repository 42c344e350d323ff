// Compiled deposition kernel of postproc (bound with pybind11): grains and contact branches
// deposited on the r-z grid with the kernels of postproc/grid.py (bins, Gaussian, Lucy).
//
// It computes what postproc/grid.py and postproc/fields.py compute with numpy, in the same
// order of operations per point (so that fields agree to round-off), in one pass over the
// data and without temporaries: per branch point the radius, the cylindrical components of
// force and branch, their symmetric product, then the kernel's weights on the nodes.
// The numpy path stays the reference; tests/decks/test_cg_kernel.py compares both.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <vector>
#include <stdexcept>
#include <string>

namespace py = pybind11;

namespace {

enum Kernel { kBins = 0, kGauss = 1, kLucy = 2 };

// The grid and its kernel, as postproc.grid.Grid describes them.
struct Grid {
    double r0, z0, dr, dz;
    int nr, nz;
    Kernel kernel;
    double width;    // Gaussian: standard deviation; Lucy: its cutoff c (grid.py converts)
    double cutoff2;  // squared cutoff of the smooth kernels
    int reach_i, reach_j;
    double inv_dr, inv_dz;
    double gauss_factor;  // -1/(2 w^2)
    double inv_cutoff;
};

// Largest footprint of a smooth kernel (grid.py refuses wider ones): 41 x 41 nodes.
constexpr int kMaxReach = 20;

// exp(x) for the n values x[0..n), |x| < 700, to 2 ulp: 2^k e^f with |f| <= ln(2)/2 and e^f by its
// Taylor polynomial of degree 13 (remainder < 1e-17). A loop without branches or calls, which the
// compiler vectorizes: the Gaussian's four exponentials of a point cost about as much as one of libm.
inline __attribute__((always_inline)) void exp_n(double *__restrict x, int n) {
    const double log2e = 1.4426950408889634, ln2_hi = 0.6931471805598903, ln2_lo = 5.497923018708371e-14;
    for (int i = 0; i < n; ++i) {
        const double xi = std::min(std::max(x[i], -700.0), 700.0);
        const double k = std::floor(xi * log2e + 0.5);
        const double f = (xi - k * ln2_hi) - k * ln2_lo;
        double p = 1.0 / 6227020800.0;  // 1/13!
        p = p * f + 1.0 / 479001600.0;
        p = p * f + 1.0 / 39916800.0;
        p = p * f + 1.0 / 3628800.0;
        p = p * f + 1.0 / 362880.0;
        p = p * f + 1.0 / 40320.0;
        p = p * f + 1.0 / 5040.0;
        p = p * f + 1.0 / 720.0;
        p = p * f + 1.0 / 120.0;
        p = p * f + 1.0 / 24.0;
        p = p * f + 1.0 / 6.0;
        p = p * f + 0.5;
        p = p * f + 1.0;
        p = p * f + 1.0;
        const int64_t bits = (static_cast<int64_t>(k) + 1023) << 52;
        double scale;
        std::memcpy(&scale, &bits, sizeof scale);
        x[i] = p * scale;
    }
}

// The angular range of the coarse-graining; all points are in it when `all`.
struct Sector {
    bool all;
    double start, span;
    bool contains(double x, double y) const {
        if (all) return true;
        // as numpy's mod(atan2(y, x) - start, 2 pi) <= span
        const double two_pi = 2.0 * M_PI;
        double psi = std::fmod(std::atan2(y, x) - start, two_pi);
        if (psi < 0) psi += two_pi;
        return psi <= span;
    }
};

// Adds the quantities v[0..N) of a point at (r, z) to `sums`, spread by the kernel K over the
// nodes within its cutoff with weights normalized to one per point (as grid.py does).
// N = 0: the number of quantities is known at run time only.
//
// The smooth kernels evaluate every node of the point's footprint (2 reach + 1 squared) and keep
// those with a weight, without a branch per node (a branch on the cutoff would be mispredicted
// a third of the time): each node is written to the list and the list grows when its weight is
// not zero. Only the nodes kept (about pi (cutoff / cell)^2) receive the N quantities.
class Footprint {
public:
    Footprint(const Grid &g, int nv)
        : g_(g), nv_(nv), weight_((2 * g.reach_i + 1) * (2 * g.reach_j + 1) + 1),
          node_(weight_.size()), dz2_(2 * g.reach_j + 2), column_(2 * g.reach_j + 2), row_(2 * g.reach_i + 2) {
        // exp(-h^2 / (2 w^2)) of a column and a row spacing h, for the recurrences
        gauss_step_ = std::exp(g.gauss_factor * g.dz * g.dz);
        gauss_step_r_ = std::exp(g.gauss_factor * g.dr * g.dr);
    }

    // out[k] = first * step_k-1 * ... with step_0 = step and step_k+1 = step_k * ratio, k < n
    static inline void recurrence(double *__restrict out, int n, double first, double step, double ratio) {
        for (int k = 0; k < n; ++k) {
            out[k] = first;
            first *= step;
            step *= ratio;
        }
    }

    template <Kernel K, int N>
    inline void add(double *out, double r, double z, const double *v) {
        // The grid's numbers as locals: for the compiler, stores to the scratch arrays could alias g_.
        const double r0 = g_.r0, z0 = g_.z0, dr_ = g_.dr, dz_ = g_.dz, cutoff2 = g_.cutoff2;
        const double gauss_factor = g_.gauss_factor, inv_cutoff = g_.inv_cutoff;
        const int nr = g_.nr, nz = g_.nz, reach_i = g_.reach_i, reach_j = g_.reach_j;
        const int nv = N > 0 ? N : nv_;
        const double fi = std::floor((r - r0) * g_.inv_dr), fj = std::floor((z - z0) * g_.inv_dz);
        // far off the grid (or not a number): no node within reach; also keeps the casts defined
        if (!(fi >= -1.0 - reach_i && fi <= nr + reach_i && fj >= -1.0 - reach_j && fj <= nz + reach_j)) return;
        // The rows, and in each row the columns, of the nodes that can be within the cutoff: the
        // disc's extent widened by a relative 1e-9 (the test d2 <= cutoff^2 below decides exactly).
        const double cutoff = std::sqrt(cutoff2) * (1.0 + 1e-9);
        const int i_lo = std::max(static_cast<int>(std::ceil((r - r0 - cutoff) * g_.inv_dr - 0.5)), 0);
        const int i_hi = std::min(static_cast<int>(std::floor((r - r0 + cutoff) * g_.inv_dr - 0.5)), nr - 1);
        const int j_lo = std::max(static_cast<int>(std::ceil((z - z0 - cutoff) * g_.inv_dz - 0.5)), 0);
        const int j_hi = std::min(static_cast<int>(std::floor((z - z0 + cutoff) * g_.inv_dz - 0.5)), nz - 1);
        if (i_hi < i_lo || j_hi < j_lo) return;
        const int n_cols = j_hi - j_lo + 1;
        double *__restrict dz2 = dz2_.data();
        double *__restrict col = column_.data();
        double *__restrict weight = weight_.data();
        int *__restrict node = node_.data();
        for (int jj = 0; jj < n_cols; ++jj) {
            const double dz = z - (z0 + (j_lo + jj + 0.5) * dz_);
            dz2[jj] = dz * dz;
        }
        double *__restrict row_factor = row_.data();
        if (K == kGauss) {
            // exp(-d^2 / 2w^2) for the rows and the columns by recurrences over the nodes
            // (d = d0 - k h: e_k+1 = e_k exp(2 d0 h g) exp(g h^2)^(2k+1)): four exponentials a point
            const double dr0 = r - (r0 + (i_lo + 0.5) * dr_), dz0 = z - (z0 + (j_lo + 0.5) * dz_);
            double e[4] = {gauss_factor * (dr0 * dr0), -2.0 * gauss_factor * dr0 * dr_,
                           gauss_factor * (dz0 * dz0), -2.0 * gauss_factor * dz0 * dz_};
            exp_n(e, 4);
            recurrence(row_factor, i_hi - i_lo + 1, e[0], e[1] * gauss_step_r_, gauss_step_r_ * gauss_step_r_);
            recurrence(col, n_cols, e[2], e[3] * gauss_step_, gauss_step_ * gauss_step_);
        }
        int count = 0;
        double norm = 0.0;
        for (int i = i_lo; i <= i_hi; ++i) {
            const double dr = r - (r0 + (i + 0.5) * dr_);
            const double dr2 = dr * dr;
            const double gauss_r = K == kGauss ? row_factor[i - i_lo] : 0.0;
            for (int jj = 0; jj < n_cols; ++jj) {
                const double d2 = dr2 + dz2[jj];
                double w;
                if (K == kGauss) {
                    w = d2 <= cutoff2 ? gauss_r * col[jj] : 0.0;
                } else {  // Lucy: (1 + 3q)(1 - q)^3 with q = d / c, zero at q = 1 and beyond
                    const double q = std::sqrt(std::min(d2, cutoff2)) * inv_cutoff;
                    const double one_q = 1.0 - q;
                    w = (1.0 + 3.0 * q) * (one_q * one_q * one_q);
                }
                weight[count] = w;
                node[count] = i * nz + j_lo + jj;
                norm += w;
                count += w > 0.0;
            }
        }
        if (!(norm > 0.0)) return;
        const double inv_norm = 1.0 / norm;
        for (int n = 0; n < count; ++n) {
            const double share = weight[n] * inv_norm;
            double *__restrict cell = out + static_cast<long>(node[n]) * nv;
            for (int k = 0; k < nv; ++k) cell[k] += v[k] * share;
        }
    }

private:
    const Grid &g_;
    int nv_;
    std::vector<double> weight_;
    std::vector<int> node_;
    std::vector<double> dz2_, column_, row_;
    double gauss_step_, gauss_step_r_;
};

// Bins: the point's quantities to its cell, if it is on the grid.
template <int N>
inline void add_to_bin(const Grid &g, double *out, double r, double z, const double *v, int n_values = N) {
    const int nv = N > 0 ? N : n_values;
    const double fi = std::floor((r - g.r0) * g.inv_dr), fj = std::floor((z - g.z0) * g.inv_dz);
    if (!(fi >= 0.0 && fi < g.nr && fj >= 0.0 && fj < g.nz)) return;  // also false for NaN
    double *cell = out + (static_cast<long>(fi) * g.nz + static_cast<long>(fj)) * nv;
    for (int k = 0; k < nv; ++k) cell[k] += v[k];
}

// One deposition (a call from Python): bins straight to their cell, smooth kernels by a Footprint.
template <Kernel K, int N>
class Deposit {
public:
    Deposit(const Grid &g, double *out, int nv) : g_(g), out_(out), nv_(nv), footprint_(g, nv) {}
    inline void operator()(double r, double z, const double *v) {
        if (K == kBins)
            add_to_bin<N>(g_, out_, r, z, v, nv_);
        else
            footprint_.template add<K, N>(out_, r, z, v);
    }

private:
    const Grid &g_;
    double *out_;
    int nv_;
    Footprint footprint_;
};

Grid make_grid(double r0, double z0, double dr, double dz, int nr, int nz, int kernel, double width,
               double cutoff) {
    if (!(dr > 0) || !(dz > 0) || nr < 1 || nz < 1)
        throw std::invalid_argument("cg_kernel: grid needs dr, dz > 0 and at least one cell");
    if (kernel < kBins || kernel > kLucy) throw std::invalid_argument("cg_kernel: kernel must be 0, 1 or 2");
    Grid g;
    g.r0 = r0; g.z0 = z0; g.dr = dr; g.dz = dz; g.nr = nr; g.nz = nz;
    g.kernel = static_cast<Kernel>(kernel);
    g.width = width;
    g.inv_dr = 1.0 / dr;
    g.inv_dz = 1.0 / dz;
    g.cutoff2 = cutoff * cutoff;
    g.reach_i = g.kernel == kBins ? 0 : static_cast<int>(std::ceil(cutoff / dr));
    g.reach_j = g.kernel == kBins ? 0 : static_cast<int>(std::ceil(cutoff / dz));
    if (g.reach_i > kMaxReach || g.reach_j > kMaxReach)
        throw std::invalid_argument("cg_kernel: kernel cutoff spans more than " + std::to_string(kMaxReach) +
                                    " cells; use a coarser grid or a smaller width");
    g.gauss_factor = g.kernel == kGauss ? -0.5 / (width * width) : 0.0;
    g.inv_cutoff = cutoff > 0 ? 1.0 / cutoff : 0.0;
    return g;
}

Sector make_sector(py::object psi_range) {
    Sector s{true, 0.0, 0.0};
    if (!psi_range.is_none()) {
        py::sequence range = psi_range.cast<py::sequence>();
        s.all = false;
        s.start = range[0].cast<double>();
        s.span = range[1].cast<double>() - s.start;
    }
    return s;
}

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

double *checked_out(Array &out, const Grid &g, int n_values) {
    if (out.ndim() != 3 || out.shape(0) != g.nr || out.shape(1) != g.nz || out.shape(2) != n_values)
        throw std::invalid_argument("cg_kernel: out must be a C-contiguous float64 array (nr, nz, " +
                                    std::to_string(n_values) + ")");
    return out.mutable_data();
}

const double *checked_rows(const Array &a, long n, int columns, const char *name) {
    if (a.ndim() != 2 || a.shape(0) != n || a.shape(1) != columns)
        throw std::invalid_argument(std::string("cg_kernel: ") + name + " must be (n, " +
                                    std::to_string(columns) + ")");
    return a.data();
}

// The points of a contact's branch: their fractions along it and the share of each.
struct BranchPoints {
    int count;
    double fraction[64];
    double share;
    explicit BranchPoints(int points) : count(points), share(1.0 / points) {
        if (points < 1 || points > 64) throw std::invalid_argument("cg_kernel: points must be in 1..64");
        for (int k = 0; k < points; ++k) fraction[k] = (k + 0.5) / points;
    }
};

template <Kernel K>
void branches_loop(const Grid &g, const Sector &sector, const BranchPoints &bp, double *sums, long n,
                   const double *s, const double *e, const double *f) {
    Deposit<K, 6> deposit(g, sums, 6);
    for (long c = 0; c < n; ++c) {
        const double sx = s[3 * c], sy = s[3 * c + 1], sz = s[3 * c + 2];
        const double bx = e[3 * c] - sx, by = e[3 * c + 1] - sy, bz = e[3 * c + 2] - sz;
        const double fx = f[3 * c] * bp.share, fy = f[3 * c + 1] * bp.share, fz = f[3 * c + 2] * bp.share;
        const double zz = fz * bz;  // the z-z component is the same at every point
        for (int k = 0; k < bp.count; ++k) {
            const double t = bp.fraction[k];
            const double px = sx + t * bx, py_ = sy + t * by, pz = sz + t * bz;
            if (!sector.contains(px, py_)) continue;
            const double r = std::sqrt(px * px + py_ * py_);
            const double inv_r = 1.0 / r;
            const double cs = px * inv_r, sn = py_ * inv_r;
            const double fr = fx * cs + fy * sn, fp = fy * cs - fx * sn;
            const double lr = bx * cs + by * sn, lp = by * cs - bx * sn;
            const double v[6] = {fr * lr, fp * lp, zz, 0.5 * (fr * lp + fp * lr), 0.5 * (fr * bz + fz * lr),
                                 0.5 * (fp * bz + fz * lp)};
            deposit(r, pz, v);
        }
    }
}

// Contact branches: force on the grain at `end`, branch from `start` to `end`; each branch's
// f (x) l, in cylindrical components at the point, shared among `points` points along it.
void deposit_branches(Array out, Array start, Array end, Array force, double r0, double z0, double dr,
                      double dz, int nr, int nz, int kernel, double width, double cutoff, py::object psi_range,
                      int points) {
    const Grid g = make_grid(r0, z0, dr, dz, nr, nz, kernel, width, cutoff);
    const Sector sector = make_sector(psi_range);
    const BranchPoints bp(points);
    double *sums = checked_out(out, g, 6);
    const long n = start.ndim() == 2 ? start.shape(0) : 0;
    const double *s = checked_rows(start, n, 3, "start");
    const double *e = checked_rows(end, n, 3, "end");
    const double *f = checked_rows(force, n, 3, "force");
    py::gil_scoped_release release;
    switch (g.kernel) {
    case kBins: branches_loop<kBins>(g, sector, bp, sums, n, s, e, f); break;
    case kGauss: branches_loop<kGauss>(g, sector, bp, sums, n, s, e, f); break;
    case kLucy: branches_loop<kLucy>(g, sector, bp, sums, n, s, e, f); break;
    }
}

template <Kernel K>
double grains_loop(const Grid &g, const Sector &sector, double *sums, long n, const double *x, const double *u,
                   const double *m, const double *rad) {
    const double r_end = g.r0 + g.nr * g.dr, z_end = g.z0 + g.nz * g.dz;
    double on_grid = 0.0;
    Deposit<K, 13> deposit(g, sums, 13);
    for (long p = 0; p < n; ++p) {
        const double px = x[3 * p], py_ = x[3 * p + 1], pz = x[3 * p + 2];
        if (!sector.contains(px, py_)) continue;
        const double r = std::sqrt(px * px + py_ * py_);
        const double inv_r = 1.0 / r;
        const double cs = px * inv_r, sn = py_ * inv_r;
        const double vr = u[3 * p] * cs + u[3 * p + 1] * sn, vp = u[3 * p + 1] * cs - u[3 * p] * sn;
        const double vz = u[3 * p + 2];
        const double mp = m[p];
        const double v[13] = {mp, mp * vr, mp * vp, mp * vz,
                              mp * (vr * vr), mp * (vp * vp), mp * (vz * vz), mp * (vr * vp),
                              mp * (vr * vz), mp * (vp * vz),
                              4.0 / 3.0 * M_PI * (rad[p] * rad[p] * rad[p]), 1.0, mp * vp * inv_r};
        deposit(r, pz, v);
        if (r >= g.r0 && r < r_end && pz >= g.z0 && pz < z_end) on_grid += mp;
    }
    return on_grid;
}

// Grains: mass, momentum (r, psi, z), m v v (6), volume, count, m v_psi / r at their centres.
// Returns the mass whose centre is on the grid (in the angular range).
double deposit_grains(Array out, Array position, Array velocity, Array mass, Array radius, double r0, double z0,
                      double dr, double dz, int nr, int nz, int kernel, double width, double cutoff,
                      py::object psi_range) {
    const Grid g = make_grid(r0, z0, dr, dz, nr, nz, kernel, width, cutoff);
    const Sector sector = make_sector(psi_range);
    double *sums = checked_out(out, g, 13);
    const long n = position.ndim() == 2 ? position.shape(0) : 0;
    const double *x = checked_rows(position, n, 3, "position");
    const double *u = checked_rows(velocity, n, 3, "velocity");
    if (mass.ndim() != 1 || mass.shape(0) != n || radius.ndim() != 1 || radius.shape(0) != n)
        throw std::invalid_argument("cg_kernel: mass and radius must be (n,)");
    const double *m = mass.data(), *rad = radius.data();
    py::gil_scoped_release release;
    switch (g.kernel) {
    case kBins: return grains_loop<kBins>(g, sector, sums, n, x, u, m, rad);
    case kGauss: return grains_loop<kGauss>(g, sector, sums, n, x, u, m, rad);
    default: return grains_loop<kLucy>(g, sector, sums, n, x, u, m, rad);
    }
}

template <Kernel K, int N>
void values_loop(const Grid &g, double *sums, long n, const double *r, const double *z, const double *v, int k) {
    Deposit<K, N> deposit(g, sums, k);
    for (long p = 0; p < n; ++p) deposit(r[p], z[p], v + k * p);
}

template <Kernel K>
void values_loop(const Grid &g, double *sums, long n, const double *r, const double *z, const double *v, int k) {
    switch (k) {  // the inner loop unrolled for the common widths
    case 1: values_loop<K, 1>(g, sums, n, r, z, v, k); break;
    case 2: values_loop<K, 2>(g, sums, n, r, z, v, k); break;
    case 3: values_loop<K, 3>(g, sums, n, r, z, v, k); break;
    default: values_loop<K, 0>(g, sums, n, r, z, v, k);
    }
}

// Any per-point quantities (n x k) at (r, z), as postproc.grid.Grid.deposit.
void deposit_values(Array out, Array r, Array z, Array values, double r0, double z0, double dr, double dz, int nr,
                    int nz, int kernel, double width, double cutoff) {
    const Grid g = make_grid(r0, z0, dr, dz, nr, nz, kernel, width, cutoff);
    const long n = r.size();
    if (z.size() != n || values.ndim() != 2 || values.shape(0) != n)
        throw std::invalid_argument("cg_kernel: r, z and values must have one row per point");
    const int k = static_cast<int>(values.shape(1));
    double *sums = checked_out(out, g, k);
    const double *rr = r.data(), *zz = z.data(), *v = values.data();
    py::gil_scoped_release release;
    switch (g.kernel) {
    case kBins: values_loop<kBins>(g, sums, n, rr, zz, v, k); break;
    case kGauss: values_loop<kGauss>(g, sums, n, rr, zz, v, k); break;
    case kLucy: values_loop<kLucy>(g, sums, n, rr, zz, v, k); break;
    }
}

}  // namespace

PYBIND11_MODULE(_cg_kernel, m) {
    m.doc() = "Compiled deposition kernel of postproc (see postproc/kernel.py)";
    m.def("deposit_branches", &deposit_branches, py::arg("out"), py::arg("start"), py::arg("end"), py::arg("force"),
          py::arg("r0"), py::arg("z0"), py::arg("dr"), py::arg("dz"), py::arg("nr"), py::arg("nz"),
          py::arg("kernel"), py::arg("width"), py::arg("cutoff"), py::arg("psi_range"), py::arg("points"));
    m.def("deposit_grains", &deposit_grains, py::arg("out"), py::arg("position"), py::arg("velocity"),
          py::arg("mass"), py::arg("radius"), py::arg("r0"), py::arg("z0"), py::arg("dr"), py::arg("dz"),
          py::arg("nr"), py::arg("nz"), py::arg("kernel"), py::arg("width"), py::arg("cutoff"),
          py::arg("psi_range"));
    m.def("deposit_values", &deposit_values, py::arg("out"), py::arg("r"), py::arg("z"), py::arg("values"),
          py::arg("r0"), py::arg("z0"), py::arg("dr"), py::arg("dz"), py::arg("nr"), py::arg("nz"),
          py::arg("kernel"), py::arg("width"), py::arg("cutoff"));
}
