// The linear contact of the fused loop (fused_linear_pair.h) evaluated for a block of touching
// pairs at once, so that the compiler runs it in SIMD registers (AVX-512 on this machine: eight
// contacts per instruction). Square roots, divisions, products and sums round in a vector lane
// exactly as in a scalar register, and every operation here is the per-pair loop's, in its order
// (the Coulomb cut's branches become selects of values computed in both): the results are the
// same to the last bit. The pairs are gathered in the neighbour list's order and their forces
// added to the grains afterwards in that order, so the sums over each grain are the same too.
//
// Why: the per-pair loop is bound by its floating-point chain (two square roots and up to five
// divisions per contact), which one pair at a time cannot overlap (doc/performance.md 21).
#ifndef WETGRAN_FUSED_CONTACT_BLOCK_H
#define WETGRAN_FUSED_CONTACT_BLOCK_H

#include <cmath>

namespace Wetgran {

struct ContactBlock {
    static const int kSize = 128;
    int n;
    // Inputs, gathered per pair.
    double d0[kSize], d1[kSize], d2[kSize], rsq[kSize], radi[kSize], radj[kSize], radsum[kSize];
    double vr1[kSize], vr2[kSize], vr3[kSize];
    double wi0[kSize], wi1[kSize], wi2[kSize], wj0[kSize], wj1[kSize], wj2[kSize];
    double kn[kSize], kt[kSize], gamman[kSize], gammat[kSize], mu[kSize];
    // The tangential spring's elongation: read from the contact history, written back.
    double sh0[kSize], sh1[kSize], sh2[kSize];
    // Outputs: each grain's force and torque from the pair (ForceData's delta_F, delta_torque).
    double fi0[kSize], fi1[kSize], fi2[kSize], fj0[kSize], fj1[kSize], fj2[kSize];
    double ti0[kSize], ti1[kSize], ti2[kSize], tj0[kSize], tj1[kSize], tj2[kSize];
    // Where each pair goes back to.
    int i[kSize], j[kSize];
    int *flags[kSize];
    double *shear[kSize];
};

// Surface model default, normal model hooke/stiffness, tangential model history, for the
// block's n pairs: the per-pair loop's touching branch without cohesion, line for line.
template <bool UPDATE_HISTORY, bool LIMIT_FORCE>
void linearContacts(ContactBlock &b, double dt)
{
    const int n = b.n;
#pragma GCC ivdep
    for (int p = 0; p < n; ++p) {
        const double delta0 = b.d0[p], delta1 = b.d1[p], delta2 = b.d2[p];
        const double r = std::sqrt(b.rsq[p]);
        const double rinv = 1.0 / r;
        const double en0 = delta0 * rinv, en1 = delta1 * rinv, en2 = delta2 * rinv;
        const double vr1 = b.vr1[p], vr2 = b.vr2[p], vr3 = b.vr3[p];
        const double vn = vr1 * en0 + vr2 * en1 + vr3 * en2;
        const double vt1 = vr1 - vn * en0;
        const double vt2 = vr2 - vn * en1;
        const double vt3 = vr3 - vn * en2;
        const double deltan = b.radsum[p] - r;
        const double cri = b.radi[p] - 0.5 * deltan;
        const double crj = b.radj[p] - 0.5 * deltan;
        const double wr1 = (cri * b.wi0[p] + crj * b.wj0[p]) * rinv;
        const double wr2 = (cri * b.wi1[p] + crj * b.wj1[p]) * rinv;
        const double wr3 = (cri * b.wi2[p] + crj * b.wj2[p]) * rinv;
        const double vtr1 = vt1 - (delta2 * wr2 - delta1 * wr3);
        const double vtr2 = vt2 - (delta0 * wr3 - delta2 * wr1);
        const double vtr3 = vt3 - (delta1 * wr1 - delta0 * wr2);

        const double kt = b.kt[p];
        const double gammat = b.gammat[p];
        const double FnRaw = -b.gamman[p] * vn + b.kn[p] * deltan;
        const double Fn = (LIMIT_FORCE && FnRaw < 0.0) ? 0.0 : FnRaw;
        const double Fi0 = 0.0 + Fn * en0, Fi1 = 0.0 + Fn * en1, Fi2 = 0.0 + Fn * en2;
        const double Fj0 = 0.0 + -Fi0, Fj1 = 0.0 + -Fi1, Fj2 = 0.0 + -Fi2;

        double s0 = b.sh0[p], s1 = b.sh1[p], s2 = b.sh2[p];
        if (UPDATE_HISTORY) {
            s0 += vtr1 * dt;
            s1 += vtr2 * dt;
            s2 += vtr3 * dt;
            const double rsht = s0 * en0 + s1 * en1 + s2 * en2;
            s0 -= rsht * en0;
            s1 -= rsht * en1;
            s2 -= rsht * en2;
        }
        const double shrmag = std::sqrt(s0 * s0 + s1 * s1 + s2 * s2);
        const double Fe1 = -(kt * s0), Fe2 = -(kt * s1), Fe3 = -(kt * s2);
        const double ftShear = kt * shrmag;
        const double ftFriction = b.mu[p] * std::fabs(Fn);
        // Sliding: cut to Coulomb's limit (or zero for a spring of zero length); else damped.
        const bool slide = ftShear > ftFriction;
        const bool cut = slide && shrmag != 0.0;
        const double ratio = ftFriction / ftShear;  // used only where cut (ftShear > 0)
        const double Fc1 = Fe1 * ratio, Fc2 = Fe2 * ratio, Fc3 = Fe3 * ratio;
        const double Ft1 = cut ? Fc1 : slide ? 0.0 : Fe1 - gammat * vtr1;
        const double Ft2 = cut ? Fc2 : slide ? 0.0 : Fe2 - gammat * vtr2;
        const double Ft3 = cut ? Fc3 : slide ? 0.0 : Fe3 - gammat * vtr3;
        if (UPDATE_HISTORY) {
            s0 = cut ? -Fc1 / kt : s0;
            s1 = cut ? -Fc2 / kt : s1;
            s2 = cut ? -Fc3 / kt : s2;
        }
        b.sh0[p] = s0;
        b.sh1[p] = s1;
        b.sh2[p] = s2;

        const double tor1 = en1 * Ft3 - en2 * Ft2;
        const double tor2 = en2 * Ft1 - en0 * Ft3;
        const double tor3 = en0 * Ft2 - en1 * Ft1;
        b.fi0[p] = Fi0 + Ft1;
        b.fi1[p] = Fi1 + Ft2;
        b.fi2[p] = Fi2 + Ft3;
        b.fj0[p] = Fj0 + -Ft1;
        b.fj1[p] = Fj1 + -Ft2;
        b.fj2[p] = Fj2 + -Ft3;
        b.ti0[p] = 0.0 + -cri * tor1;
        b.ti1[p] = 0.0 + -cri * tor2;
        b.ti2[p] = 0.0 + -cri * tor3;
        b.tj0[p] = 0.0 + -crj * tor1;
        b.tj1[p] = 0.0 + -crj * tor2;
        b.tj2[p] = 0.0 + -crj * tor3;
    }
}

} // namespace Wetgran

#endif
