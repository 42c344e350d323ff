// Compiled deposition kernel of postproc (bound with pybind11): grains and contact branches
// deposited on the r-z grid with the kernels of postproc/grid.py (bins, Gaussian, Lucy).
//
// It computes what postproc/grid.py and postproc/fields.py compute with numpy (the same
// quantities and the same node sets, so that fields agree to round-off) in one pass over the
// data: per branch point the radius, the cylindrical components of force and branch, their
// symmetric product, then the kernel's weights on the nodes and the sums. The numpy path stays
// the reference; tests/decks/test_cg_kernel.py compares both.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace py = pybind11;

namespace {

enum Kernel { kBins = 0, kGauss = 1, kLucy = 2 };

// The grid and its kernel, as postproc.grid.Grid describes them.
struct Grid {
    double r0, z0, dr, dz;
    int nr, nz;
    Kernel kernel;
    double width;    // the smooth kernels' standard deviation
    double cutoff2;  // squared cutoff of the smooth kernels (grid.py: 3 w Gaussian, 3.35 w Lucy)
    int reach_i, reach_j;
    double inv_dr, inv_dz;
    double gauss_factor;  // -1/(2 w^2)
    double inv_cutoff;
};

// Largest footprint of a smooth kernel (grid.py refuses wider ones): 41 x 41 nodes.
constexpr int kMaxReach = 20;

// exp(x) for the n values x[0..n), |x| < 700, to 2 ulp: 2^k e^f with |f| <= ln(2)/2 and e^f by its
// Taylor polynomial of degree 13 (remainder < 1e-17), evaluated by Estrin's scheme (depth 5
// instead of Horner's 13). A loop without branches or calls, which the compiler vectorizes.
inline __attribute__((always_inline)) void exp_n(double *__restrict x, int n) {
    const double log2e = 1.4426950408889634, ln2_hi = 0.6931471805598903, ln2_lo = 5.497923018708371e-14;
    // 1/k! for k = 0..13
    const double c0 = 1.0, c1 = 1.0, c2 = 0.5, c3 = 1.0 / 6, c4 = 1.0 / 24, c5 = 1.0 / 120, c6 = 1.0 / 720,
                 c7 = 1.0 / 5040, c8 = 1.0 / 40320, c9 = 1.0 / 362880, c10 = 1.0 / 3628800,
                 c11 = 1.0 / 39916800, c12 = 1.0 / 479001600, c13 = 1.0 / 6227020800.0;
    for (int i = 0; i < n; ++i) {
        const double xi = std::min(std::max(x[i], -700.0), 700.0);
        const double k = std::floor(xi * log2e + 0.5);
        const double f = (xi - k * ln2_hi) - k * ln2_lo;
        const double f2 = f * f, f4 = f2 * f2, f8 = f4 * f4;
        const double p01 = c0 + c1 * f, p23 = c2 + c3 * f, p45 = c4 + c5 * f, p67 = c6 + c7 * f;
        const double p89 = c8 + c9 * f, p1011 = c10 + c11 * f, p1213 = c12 + c13 * f;
        const double q0 = p01 + p23 * f2, q1 = p45 + p67 * f2, q2 = p89 + p1011 * f2;
        const double low = q0 + q1 * f4, high = q2 + p1213 * f4;
        const double p = low + high * f8;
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

// A node's quantities as one vector of 8 lanes (AVX-512; two AVX2 or four SSE2 operations
// elsewhere); unaligned access allowed.
typedef double Lanes __attribute__((vector_size(64), aligned(8)));
constexpr int kLanes = 8;

// A point's N quantities (N = 0: known at run time only) spread by a smooth kernel over the
// nodes within its cutoff, with weights normalized to one per point (as grid.py does).
// The smooth kernels deposit into a padded copy of the grid, each node a run of Lanes (8 or 16
// doubles for the 6 or 13 quantities), with a margin around the grid as wide as a footprint.
// A point's footprint, the rectangle of nodes that can be within the cutoff (3 x 3 to 4 x 4 for
// a cutoff of 1.5 cells), then needs no test per node: nodes beyond the cutoff or off the grid
// get weight zero (and add nothing to the normalization), and every node of the rectangle gets
// one or two vector multiply-adds. fold() adds the copy's grid nodes to the output.
class Footprint {
public:
    Footprint(const Grid &g, int nv)
        : g_(g), nv_(nv), stride_((nv + kLanes - 1) / kLanes * kLanes),
          margin_(2 * std::max(g.reach_i, g.reach_j) + 3), rows_(g.nr + 2 * margin_), cols_(g.nz + 2 * margin_),
          storage_(static_cast<size_t>(rows_) * cols_ * stride_ + kLanes, 0.0),
          weight_((2 * g.reach_i + 3) * std::max(2 * g.reach_j + 3, 8)), dz2_(std::max(2 * g.reach_j + 3, 8)),
          column_(std::max(2 * g.reach_j + 3, 8)), row_(2 * g.reach_i + 3) {
        // the widest footprint, in columns: the cutoff's extent (widened as in place()) plus one
        max_cols_ = static_cast<int>(std::floor(2.0 * std::sqrt(g.cutoff2) * (1.0 + 1e-9) * g.inv_dz)) + 1;
        // exp(-h^2 / (2 w^2)) of a column and a row spacing h, for the recurrences
        gauss_step_ = std::exp(g.gauss_factor * g.dz * g.dz);
        gauss_step_r_ = std::exp(g.gauss_factor * g.dr * g.dr);
        // nodes on 64-byte boundaries: a node's vector never straddles two cache lines
        const uintptr_t at = reinterpret_cast<uintptr_t>(storage_.data());
        acc_ = storage_.data() + ((64 - at % 64) % 64) / sizeof(double);
    }

    // out[k] = first * step_0 * ... * step_k-1, with step_k+1 = step_k * ratio, k < n
    static inline void recurrence(double *__restrict out, int n, double first, double step, double ratio) {
        for (int k = 0; k < n; ++k) {
            out[k] = first;
            first *= step;
            step *= ratio;
        }
    }

    // Where a point's footprint lies: its rectangle of nodes that can be within the cutoff (the
    // disc's extent widened by a relative 1e-9; the test d2 <= cutoff^2 decides exactly, as
    // grid.py's), and for the Gaussian the arguments of its two exponentials. Branch-free, so
    // that a loop over points vectorizes. Returns false when no node is within reach.
    struct Place {
        int i_lo, n_rows, j_lo, n_cols;
    };
    inline bool place(double r, double z, Place &at, double *exp_r, double *exp_z) const {
        const double cutoff = std::sqrt(g_.cutoff2) * (1.0 + 1e-9);
        const double fi_lo = std::ceil((r - g_.r0 - cutoff) * g_.inv_dr - 0.5);
        const double fi_hi = std::floor((r - g_.r0 + cutoff) * g_.inv_dr - 0.5);
        const double fj_lo = std::ceil((z - g_.z0 - cutoff) * g_.inv_dz - 0.5);
        const double fj_hi = std::floor((z - g_.z0 + cutoff) * g_.inv_dz - 0.5);
        // off the grid by more than a footprint (or not a number): keeps the casts defined
        const bool near = fi_hi >= 0.0 && fi_lo < g_.nr && fj_hi >= 0.0 && fj_lo < g_.nz && fi_hi >= fi_lo &&
                          fj_hi >= fj_lo && fi_lo > -margin_ && fj_lo > -margin_;
        at.i_lo = near ? static_cast<int>(fi_lo) : 0;
        at.j_lo = near ? static_cast<int>(fj_lo) : 0;
        at.n_rows = near ? static_cast<int>(fi_hi - fi_lo) + 1 : 0;
        at.n_cols = near ? static_cast<int>(fj_hi - fj_lo) + 1 : 0;
        // Gaussian: exp(-d^2 / 2w^2) of the rows and the columns by recurrences over the nodes,
        // each relative to its first node (d_k = d_0 - k h: e_k+1 = e_k exp(2 g d_0 h) exp(g h^2)^(2k+1),
        // e_0 = 1): factors common to all nodes cancel in the normalization, and the first node
        // is within the cutoff, so no ratio exceeds exp(cutoff^2 / 2w^2) = exp(4.5).
        const double dr0 = r - (g_.r0 + (at.i_lo + 0.5) * g_.dr), dz0 = z - (g_.z0 + (at.j_lo + 0.5) * g_.dz);
        *exp_r = -2.0 * g_.gauss_factor * dr0 * g_.dr;
        *exp_z = -2.0 * g_.gauss_factor * dz0 * g_.dz;
        return near;
    }

    // One point: place, exponentials, spread.
    template <Kernel K, int N>
    inline void add(double r, double z, const double *v) {
        Place at;
        double e[2];
        if (!place(r, z, at, &e[0], &e[1])) return;
        if (K == kGauss) exp_n(e, 2);
        spread<K, N>(r, z, v, at, e[0], e[1]);
    }

    // The point's quantities v to the nodes of its footprint `at`; for the Gaussian, exp_r and
    // exp_z are the exponentials of place()'s arguments.
    // C > 0: the footprint's rows are taken C columns wide (columns past its own get weight
    // zero), a loop the compiler unrolls and vectorizes; C = 0: as wide as the footprint.
    template <Kernel K, int N, int C = 0>
    inline void spread(double r, double z, const double *v, const Place &at, double exp_r, double exp_z) {
        // The grid's numbers as locals: for the compiler, stores to the scratch arrays could alias g_.
        const double r0 = g_.r0, z0 = g_.z0, dr_ = g_.dr, dz_ = g_.dz, cutoff2 = g_.cutoff2;
        const double inv_cutoff = g_.inv_cutoff;
        const int nr = g_.nr, nz = g_.nz;
        const int nv = N > 0 ? N : nv_;
        const int i_lo = at.i_lo, j_lo = at.j_lo, n_rows = at.n_rows, n_cols = at.n_cols;
        const int nc = C > 0 ? C : n_cols;
        double *__restrict dz2 = dz2_.data();
        double *__restrict col = column_.data();
        double *__restrict row_factor = row_.data();
        double *__restrict weight = weight_.data();
        for (int jj = 0; jj < nc; ++jj) {
            const int j = j_lo + jj;
            const double dz = z - (z0 + (j + 0.5) * dz_);
            dz2[jj] = dz * dz;
            col[jj] = (jj < n_cols && j >= 0 && j < nz) ? 1.0 : 0.0;  // nodes off the grid weigh nothing
        }
        if (K == kGauss) {
            recurrence(row_factor, n_rows, 1.0, exp_r * gauss_step_r_, gauss_step_r_ * gauss_step_r_);
            double gauss_col[2 * kMaxReach + 3];
            recurrence(gauss_col, nc, 1.0, exp_z * gauss_step_, gauss_step_ * gauss_step_);
            for (int jj = 0; jj < nc; ++jj) col[jj] *= gauss_col[jj];
        }
        double norm = 0.0;
        for (int ii = 0; ii < n_rows; ++ii) {
            const int i = i_lo + ii;
            const double dr = r - (r0 + (i + 0.5) * dr_);
            const double dr2 = dr * dr;
            const double on_grid = (i >= 0 && i < nr) ? 1.0 : 0.0;
            double *__restrict w = weight + ii * nc;
            if (K == kGauss) {
                const double factor = on_grid * row_factor[ii];
                for (int jj = 0; jj < nc; ++jj) w[jj] = dr2 + dz2[jj] <= cutoff2 ? factor * col[jj] : 0.0;
            } else {  // Lucy: (1 + 3q)(1 - q)^3 with q = d / c, zero at q = 1 and beyond
                for (int jj = 0; jj < nc; ++jj) {
                    const double q = std::sqrt(std::min(dr2 + dz2[jj], cutoff2)) * inv_cutoff;
                    const double one_q = 1.0 - q;
                    w[jj] = on_grid * col[jj] * ((1.0 + 3.0 * q) * (one_q * one_q * one_q));
                }
            }
            double row_sum = 0.0;
            for (int jj = 0; jj < nc; ++jj) row_sum += w[jj];
            norm += row_sum;
        }
        if (!(norm > 0.0)) return;
        const double inv_norm = 1.0 / norm;
        constexpr int kVectors = N > 0 ? (N + kLanes - 1) / kLanes : 0;
        const int vectors = kVectors > 0 ? kVectors : stride_ / kLanes;
        Lanes quantities[4];  // up to 32 quantities through this path
        double padded[4 * kLanes] = {0.0};
        for (int k = 0; k < nv; ++k) padded[k] = v[k];
        std::memcpy(quantities, padded, sizeof(Lanes) * vectors);
        for (int ii = 0; ii < n_rows; ++ii) {
            double *node = acc_ + (static_cast<size_t>(i_lo + ii + margin_) * cols_ + (j_lo + margin_)) * stride_;
            const double *w = weight + ii * nc;
            for (int jj = 0; jj < nc; ++jj, node += stride_) {
                const double share = w[jj] * inv_norm;
                Lanes *lanes = reinterpret_cast<Lanes *>(node);
                for (int q = 0; q < vectors; ++q) lanes[q] += quantities[q] * share;
            }
        }
    }

    // Adds what was deposited on the grid's nodes to out (nr x nz x nv).
    void fold(double *out) const {
        for (int i = 0; i < g_.nr; ++i)
            for (int j = 0; j < g_.nz; ++j) {
                const double *node = acc_ + (static_cast<size_t>(i + margin_) * cols_ + (j + margin_)) * stride_;
                double *cell = out + (static_cast<size_t>(i) * g_.nz + j) * nv_;
                for (int k = 0; k < nv_; ++k) cell[k] += node[k];
            }
    }

    static constexpr int kMaxQuantities = 4 * kLanes;
    int max_cols() const { return max_cols_; }

private:
    const Grid &g_;
    int nv_, stride_, margin_, rows_, cols_;
    std::vector<double> storage_, weight_, dz2_, column_, row_;
    int max_cols_;
    double *acc_;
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

// One deposition (a call from Python): bins straight to their cell, smooth kernels by a
// Footprint, added to the output when the deposition ends.
template <Kernel K, int N>
class Deposit {
public:
    Deposit(const Grid &g, double *out, int nv) : g_(g), out_(out), nv_(nv) {
        if (K != kBins) {
            if (nv > Footprint::kMaxQuantities)
                throw std::invalid_argument("cg_kernel: at most " + std::to_string(Footprint::kMaxQuantities) +
                                            " quantities per point with a smooth kernel");
            footprint_.reset(new Footprint(g, nv));
        }
    }
    ~Deposit() {
        if (footprint_) footprint_->fold(out_);
    }
    Footprint &footprint() { return *footprint_; }
    inline void operator()(double r, double z, const double *v) {
        if (K == kBins)
            add_to_bin<N>(g_, out_, r, z, v, nv_);
        else
            footprint_->template add<K, N>(r, z, v);
    }

private:
    const Grid &g_;
    double *out_;
    int nv_;
    std::unique_ptr<Footprint> footprint_;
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
    if (g.kernel != kBins && !(width >= std::min(dr, dz) / 50))
        throw std::invalid_argument("cg_kernel: kernel width below 1/50 of a cell: use bins");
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

// The points of one contact's branch: positions, radii and the 6 components of f (x) l / points
// in cylindrical components at each point. A loop over the points without branches, which the
// compiler vectorizes across them.
struct BranchBatch {
    double px[64], py[64], r[64], z[64], v[64][6];
    inline void compute(const BranchPoints &bp, const double *s, const double *e, const double *f) {
        const double sx = s[0], sy = s[1], sz = s[2];
        const double bx = e[0] - sx, by = e[1] - sy, bz = e[2] - sz;
        const double fx = f[0] * bp.share, fy = f[1] * bp.share, fz = f[2] * bp.share;
        const double zz = fz * bz;  // the z-z component is the same at every point
        for (int k = 0; k < bp.count; ++k) {
            const double t = bp.fraction[k];
            px[k] = sx + t * bx;
            py[k] = sy + t * by;
            z[k] = sz + t * bz;
            const double rk = std::sqrt(px[k] * px[k] + py[k] * py[k]);
            const double inv_r = 1.0 / rk;
            const double cs = px[k] * inv_r, sn = py[k] * inv_r;
            const double fr = fx * cs + fy * sn, fp = fy * cs - fx * sn;
            const double lr = bx * cs + by * sn, lp = by * cs - bx * sn;
            r[k] = rk;
            v[k][0] = fr * lr;
            v[k][1] = fp * lp;
            v[k][2] = zz;
            v[k][3] = 0.5 * (fr * lp + fp * lr);
            v[k][4] = 0.5 * (fr * bz + fz * lr);
            v[k][5] = 0.5 * (fp * bz + fz * lp);
        }
    }
};

// Bins, a contact at a time: the points' cells in a vectorized loop, then the sums.
void bins_branches_loop(const Grid &g, const Sector &sector, const BranchPoints &bp, double *sums, long n,
                        const double *s, const double *e, const double *f) {
    BranchBatch batch;
    long cell[64];
    const int m = bp.count, nr = g.nr, nz = g.nz;
    const double r0 = g.r0, z0 = g.z0, inv_dr = g.inv_dr, inv_dz = g.inv_dz;
    for (long c = 0; c < n; ++c) {
        batch.compute(bp, s + 3 * c, e + 3 * c, f + 3 * c);
        for (int k = 0; k < m; ++k) {
            const double fi = std::floor((batch.r[k] - r0) * inv_dr), fj = std::floor((batch.z[k] - z0) * inv_dz);
            const bool on_grid = fi >= 0.0 && fi < nr && fj >= 0.0 && fj < nz;  // false for NaN too
            cell[k] = on_grid ? static_cast<long>(fi) * nz + static_cast<long>(fj) : -1;
        }
        if (!sector.all)
            for (int k = 0; k < m; ++k)
                if (!sector.contains(batch.px[k], batch.py[k])) cell[k] = -1;
        for (int k = 0; k < m; ++k) {
            if (cell[k] < 0) continue;
            double *out = sums + cell[k] * 6;
            for (int q = 0; q < 6; ++q) out[q] += batch.v[k][q];
        }
    }
}

// The smooth kernels, a contact at a time: the points' geometry and quantities, their
// footprints and the Gaussian's exponentials in loops over the points (vectorized), then the
// points spread one by one.
template <Kernel K>
void smooth_branches_loop(const Grid &g, const Sector &sector, const BranchPoints &bp, double *sums, long n,
                          const double *s, const double *e, const double *f) {
    Deposit<K, 6> deposit(g, sums, 6);
    Footprint &footprint = deposit.footprint();
    const int m = bp.count;
    BranchBatch batch;
    double E[128];
    Footprint::Place at[64];
    bool keep[64];
    for (long c = 0; c < n; ++c) {
        batch.compute(bp, s + 3 * c, e + 3 * c, f + 3 * c);
        for (int k = 0; k < m; ++k) keep[k] = footprint.place(batch.r[k], batch.z[k], at[k], &E[k], &E[64 + k]);
        if (!sector.all)
            for (int k = 0; k < m; ++k) keep[k] = keep[k] && sector.contains(batch.px[k], batch.py[k]);
        if (K == kGauss) {
            exp_n(E, m);
            exp_n(E + 64, m);
        }
        const int width = footprint.max_cols();
        for (int k = 0; k < m; ++k) {
            if (!keep[k]) continue;
            if (width <= 4)  // the cutoffs up to 1.5 cells: the paper's grid with the default width
                footprint.spread<K, 6, 4>(batch.r[k], batch.z[k], batch.v[k], at[k], E[k], E[64 + k]);
            else if (width <= 8)
                footprint.spread<K, 6, 8>(batch.r[k], batch.z[k], batch.v[k], at[k], E[k], E[64 + k]);
            else
                footprint.spread<K, 6>(batch.r[k], batch.z[k], batch.v[k], at[k], E[k], E[64 + k]);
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
    case kBins: bins_branches_loop(g, sector, bp, sums, n, s, e, f); break;
    case kGauss: smooth_branches_loop<kGauss>(g, sector, bp, sums, n, s, e, f); break;
    case kLucy: smooth_branches_loop<kLucy>(g, sector, bp, sums, n, s, e, f); break;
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
