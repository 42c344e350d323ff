// The linear contact of the fused loop (fused_linear_pair.h) evaluated for a block of touching
// pairs at once, so that the compiler runs it in SIMD registers (GCC 12 with -march=native:
// 256-bit vectors, four contacts per instruction; 512-bit ones ran slower, doc/performance.md
// 26b). Square roots, divisions, products and sums round in a vector lane exactly as in a scalar
// register, and every operation here is the per-pair loop's, in its order
// (the Coulomb cut's branches become selects of values computed in both): the results are the
// same to the last bit. The pairs are gathered in the neighbour list's order and their forces
// added to the grains afterwards in that order, so the sums over each grain are the same too.
//
// A contact is two lanes: the surface and normal models (normalLane), then the tangential model
// (tangentialLane). Without cohesion both run in one loop over the block, and so do they with a
// cohesion model that has lanes of its own between them (cohesion_lanes.h). Otherwise the
// cohesion model runs pair by pair between two loops (it adds to the forces, and may add to the
// normal force that Coulomb's limit uses: tangential_reduce), so that only the cohesion is scalar.
//
// Why: the per-pair loop is bound by its floating-point chain (two square roots and up to five
// divisions per contact), which one pair at a time cannot overlap (doc/performance.md 21).
#ifndef WETGRAN_FUSED_CONTACT_BLOCK_H
#define WETGRAN_FUSED_CONTACT_BLOCK_H

#include <cmath>

#include "contact_interface.h"

// The lanes must be inlined into the loops over the block, or the loops do not vectorize.
#define WETGRAN_LANE inline __attribute__((always_inline))

namespace Wetgran {

// What a block's pairs give their grains (ForceData's delta_F and delta_torque), one array per
// component so that the lanes store them as vectors; as ForceData for a model, and back.
template <int SIZE>
struct PairForces {
    static const int kSize = SIZE;
    double fi0[kSize], fi1[kSize], fi2[kSize], fj0[kSize], fj1[kSize], fj2[kSize];
    double ti0[kSize], ti1[kSize], ti2[kSize], tj0[kSize], tj1[kSize], tj2[kSize];

    void forcesOf(int p, LIGGGHTS::ContactModels::ForceData &iForces, LIGGGHTS::ContactModels::ForceData &jForces) const
    {
        iForces.delta_F[0] = fi0[p]; iForces.delta_F[1] = fi1[p]; iForces.delta_F[2] = fi2[p];
        iForces.delta_torque[0] = ti0[p]; iForces.delta_torque[1] = ti1[p]; iForces.delta_torque[2] = ti2[p];
        jForces.delta_F[0] = fj0[p]; jForces.delta_F[1] = fj1[p]; jForces.delta_F[2] = fj2[p];
        jForces.delta_torque[0] = tj0[p]; jForces.delta_torque[1] = tj1[p]; jForces.delta_torque[2] = tj2[p];
    }
    void setForces(int p, const LIGGGHTS::ContactModels::ForceData &iForces,
                   const LIGGGHTS::ContactModels::ForceData &jForces)
    {
        fi0[p] = iForces.delta_F[0]; fi1[p] = iForces.delta_F[1]; fi2[p] = iForces.delta_F[2];
        ti0[p] = iForces.delta_torque[0]; ti1[p] = iForces.delta_torque[1]; ti2[p] = iForces.delta_torque[2];
        fj0[p] = jForces.delta_F[0]; fj1[p] = jForces.delta_F[1]; fj2[p] = jForces.delta_F[2];
        tj0[p] = jForces.delta_torque[0]; tj1[p] = jForces.delta_torque[1]; tj2[p] = jForces.delta_torque[2];
    }
};

// Where a pair of a block is and how it moves, gathered as the neighbour list is read.
template <int SIZE>
struct PairGeometry : PairForces<SIZE> {
    static const int kSize = SIZE;
    double d0[kSize], d1[kSize], d2[kSize], rsq[kSize], radi[kSize], radj[kSize], radsum[kSize];
    double vr1[kSize], vr2[kSize], vr3[kSize];  // v_i - v_j
    int i[kSize], j[kSize];

    WETGRAN_LANE void putPair(int p, int gi, int gj, const double *delta, double rsqOf, double radiOf, double radjOf,
                              double radsumOf, const double *vi, const double *vj)
    {
        d0[p] = delta[0];
        d1[p] = delta[1];
        d2[p] = delta[2];
        rsq[p] = rsqOf;
        radi[p] = radiOf;
        radj[p] = radjOf;
        radsum[p] = radsumOf;
        vr1[p] = vi[0] - vj[0];
        vr2[p] = vi[1] - vj[1];
        vr3[p] = vi[2] - vj[2];
        i[p] = gi;
        j[p] = gj;
    }
};

// The touching pairs of a pass; their outputs are PairForces'.
struct ContactBlock : PairGeometry<128> {
    int n;
    // Inputs, gathered per pair (and PairGeometry's).
    double wi0[kSize], wi1[kSize], wi2[kSize], wj0[kSize], wj1[kSize], wj2[kSize];
    double kn[kSize], kt[kSize], gamman[kSize], gammat[kSize], mu[kSize];
    // The tangential spring's elongation: read from the contact history, written back.
    double sh0[kSize], sh1[kSize], sh2[kSize];
    // What the normal lane hands the cohesion model and the tangential lane (SurfacesIntersectData's).
    double r[kSize], rinv[kSize], en0[kSize], en1[kSize], en2[kSize], vn[kSize], deltan[kSize];
    double cri[kSize], crj[kSize], wr1[kSize], wr2[kSize], wr3[kSize], vtr1[kSize], vtr2[kSize], vtr3[kSize];
    double Fn[kSize];
    // For a cohesion model's lanes (cohesion_lanes.h): its bond's flag from the history, what
    // its touching force needs of the type pair (Willett: 2 pi gamma, cos theta), and which pairs
    // the lanes did (1) or the model must do (0).
    double bond[kSize], bondGamma[kSize], bondCos[kSize];
    int byLane[kSize];
    // Where each pair goes back to (and PairGeometry's i, j).
    int itype[kSize], jtype[kSize];
    int *flags[kSize];
    double *history[kSize];
    double *shear[kSize];
};

// What the tangential lane needs of a contact: its normal, relative tangential velocity, contact
// radii, normal force (for Coulomb's limit) and the forces so far. Without cohesion it stays in
// registers from the normal lane to the tangential lane; with cohesion it goes through the
// block's arrays, and the cohesion model, in between.
struct LaneContact {
    double en0, en1, en2, vtr1, vtr2, vtr3, cri, crj, Fn;
    double fi0, fi1, fi2, fj0, fj1, fj2, ti0, ti1, ti2, tj0, tj1, tj2;
    double r, vn;  // for a cohesion model's touching lane (cohesion_lanes.h)
};

// Surface model default and normal model hooke/stiffness for pair p: the relative velocities at
// the contact point, and the spring-dashpot force along the normal (the per-pair loop's
// iForces.reset() and += Fn * en, so 0.0 + ...).
template <bool LIMIT_FORCE, bool STORE>
WETGRAN_LANE LaneContact normalLane(ContactBlock &b, int p)
{
    LaneContact c;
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
    c.vtr1 = vt1 - (delta2 * wr2 - delta1 * wr3);
    c.vtr2 = vt2 - (delta0 * wr3 - delta2 * wr1);
    c.vtr3 = vt3 - (delta1 * wr1 - delta0 * wr2);
    c.en0 = en0;
    c.en1 = en1;
    c.en2 = en2;
    c.cri = cri;
    c.crj = crj;
    c.r = r;
    c.vn = vn;

    const double FnRaw = -b.gamman[p] * vn + b.kn[p] * deltan;
    c.Fn = (LIMIT_FORCE && FnRaw < 0.0) ? 0.0 : FnRaw;
    c.fi0 = 0.0 + c.Fn * en0;
    c.fi1 = 0.0 + c.Fn * en1;
    c.fi2 = 0.0 + c.Fn * en2;
    c.fj0 = 0.0 + -c.fi0;
    c.fj1 = 0.0 + -c.fi1;
    c.fj2 = 0.0 + -c.fi2;
    c.ti0 = c.ti1 = c.ti2 = c.tj0 = c.tj1 = c.tj2 = 0.0;
    if (STORE) {
        // For the cohesion model (SurfacesIntersectData's fields) and the tangential lane.
        b.r[p] = r; b.rinv[p] = rinv; b.vn[p] = vn; b.deltan[p] = deltan;
        b.wr1[p] = wr1; b.wr2[p] = wr2; b.wr3[p] = wr3;
        b.en0[p] = en0; b.en1[p] = en1; b.en2[p] = en2;
        b.vtr1[p] = c.vtr1; b.vtr2[p] = c.vtr2; b.vtr3[p] = c.vtr3;
        b.cri[p] = cri; b.crj[p] = crj; b.Fn[p] = c.Fn;
        b.fi0[p] = c.fi0; b.fi1[p] = c.fi1; b.fi2[p] = c.fi2;
        b.fj0[p] = c.fj0; b.fj1[p] = c.fj1; b.fj2[p] = c.fj2;
        b.ti0[p] = b.ti1[p] = b.ti2[p] = b.tj0[p] = b.tj1[p] = b.tj2[p] = 0.0;
    }
    return c;
}

// The contact as the normal lane and the cohesion model left it in the block's arrays.
WETGRAN_LANE LaneContact storedContact(const ContactBlock &b, int p)
{
    const LaneContact c = {b.en0[p], b.en1[p], b.en2[p], b.vtr1[p], b.vtr2[p], b.vtr3[p], b.cri[p], b.crj[p], b.Fn[p],
                           b.fi0[p], b.fi1[p], b.fi2[p], b.fj0[p], b.fj1[p], b.fj2[p],
                           b.ti0[p], b.ti1[p], b.ti2[p], b.tj0[p], b.tj1[p], b.tj2[p], b.r[p], b.vn[p]};
    return c;
}

// Tangential model history for pair p: the spring's elongation, rotated into the contact plane
// and cut at Coulomb's limit, added to the contact's forces into the block's outputs.
template <bool UPDATE_HISTORY>
WETGRAN_LANE void tangentialLane(ContactBlock &b, int p, const LaneContact &c, double dt)
{
    const double en0 = c.en0, en1 = c.en1, en2 = c.en2;
    const double vtr1 = c.vtr1, vtr2 = c.vtr2, vtr3 = c.vtr3;
    const double kt = b.kt[p];
    const double gammat = b.gammat[p];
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
    const double ftFriction = b.mu[p] * std::fabs(c.Fn);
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
    b.fi0[p] = c.fi0 + Ft1;
    b.fi1[p] = c.fi1 + Ft2;
    b.fi2[p] = c.fi2 + Ft3;
    b.fj0[p] = c.fj0 + -Ft1;
    b.fj1[p] = c.fj1 + -Ft2;
    b.fj2[p] = c.fj2 + -Ft3;
    b.ti0[p] = c.ti0 + -c.cri * tor1;
    b.ti1[p] = c.ti1 + -c.cri * tor2;
    b.ti2[p] = c.ti2 + -c.cri * tor3;
    b.tj0[p] = c.tj0 + -c.crj * tor1;
    b.tj1[p] = c.tj1 + -c.crj * tor2;
    b.tj2[p] = c.tj2 + -c.crj * tor3;
}

// Both lanes for the block's n pairs, without cohesion.
template <bool UPDATE_HISTORY, bool LIMIT_FORCE>
void linearContacts(ContactBlock &b, double dt)
{
    const int n = b.n;
#pragma GCC ivdep
    for (int p = 0; p < n; ++p) tangentialLane<UPDATE_HISTORY>(b, p, normalLane<LIMIT_FORCE, false>(b, p), dt);
}

// With cohesion: the normal lanes of the block, then (after the cohesion model) the tangential.
template <bool LIMIT_FORCE>
void normalContacts(ContactBlock &b)
{
    const int n = b.n;
#pragma GCC ivdep
    for (int p = 0; p < n; ++p) normalLane<LIMIT_FORCE, true>(b, p);
}

template <bool UPDATE_HISTORY>
void tangentialContacts(ContactBlock &b, double dt)
{
    const int n = b.n;
#pragma GCC ivdep
    for (int p = 0; p < n; ++p) tangentialLane<UPDATE_HISTORY>(b, p, storedContact(b, p), dt);
}

// The pairs on the gap (not touching, within LIGGGHTS' contact distance) that a cohesion model
// may pull together: what the model reads of them, what a model's gap lanes need for its bond's
// constants (cohesion_lanes.h), and the forces, kept until the block is applied in the list's order.
struct GapBlock : PairGeometry<ContactBlock::kSize> {
    int n;
    // What the bond's constants need of the type pair (Willett: 2 pi gamma, cos theta, V_b,
    // V_b^(1/3), 1 + theta/2; laws::WillettPairConstants).
    double bondGamma[kSize], bondCos[kSize], bondVolume[kSize], bondCbrtVolume[kSize], bondThetaFactor[kSize];
    // Whether the pair has a force (the model's has_force_update), and whether the lanes did the
    // pair (1) or the model must (0).
    int hasForce[kSize], byLane[kSize];
    int itype[kSize], jtype[kSize];
    int *flags[kSize];
    double *history[kSize];
};

// The order of the block's pairs and the gap's in the neighbour list: a grain's forces are
// summed in that order.
struct PairOrder {
    int n;
    int entry[2 * ContactBlock::kSize];  // p >= 0: the block's pair p; ~q < 0: the gap's pair q
};

} // namespace Wetgran

#endif
