// A cohesion model's touching force over a contact block (contact_block.h), for the pairs where
// it is a plain function of the block's values: those pairs skip the pass that hands each pair
// to the model, the rest go to it as before. The lanes do the model's operations in its order,
// so the bits are the model's (tests/decks/test_fused_loop.py compares with LIGGGHTS' loop).
//
// The same for the pairs on the gap within LIGGGHTS' contact distance (a GapBlock).
//
// NoLanes: every pair goes to the model (linear/irreversible).
// WillettLanes: cohesion willett/capillary. A bridged pair in contact pulls with -f_max (from its
// radii and its type pair's constants, as the model computes it); only the step in which a
// contact may have begun (|gap| within 2 |v_n| dt, the model's test) and a pair without a bridge
// yet (it forms here) need the model. On the gap, a pair without a bridge has no force (the
// model's first test, done as the block is filled), and a bridged one pulls with eq. 7; only the
// step in which it may have left contact (gap within |v_i - v_j| dt) or passed s_crit (it
// ruptures), and a pair that moves too far in a step for the contact distance (the model warns),
// need the model.
#ifndef WETGRAN_FUSED_COHESION_LANES_H
#define WETGRAN_FUSED_COHESION_LANES_H

#include <cmath>

#include "contact_interface.h"
#include "fused/contact_block.h"
#include "laws/willett.h"

namespace Wetgran {

struct NoLanes {
    static const bool ENABLED = false;
    template <typename Model>
    void connect(const Model &) {}
    WETGRAN_LANE void gather(ContactBlock &, int, const double *, int, int) const {}
    template <bool UPDATE_HISTORY, bool LIMIT_FORCE>
    void contacts(ContactBlock &, double) const {}
    WETGRAN_LANE bool bonded(const double *) const { return true; }
    WETGRAN_LANE void gatherGap(GapBlock &, int, int, int) const {}
    void gap(GapBlock &, double, double) const {}
};

class WillettLanes {
public:
    static const bool ENABLED = true;
    WillettLanes() : bridgeOffset_(0), eventCorrection_(true), tangentialReduce_(false), constants_(0), typeStride_(0)
    {
    }

    template <typename Model>
    void connect(const Model &willett)
    {
        bridgeOffset_ = willett.bridgeHistoryOffset();
        eventCorrection_ = willett.eventCorrection();
        tangentialReduce_ = willett.tangentialReduce();
        constants_ = willett.pairConstants();
        typeStride_ = willett.typeStride();
    }

    // The bridge's flag, from the pair's history, and what its f_max needs of the type pair, as
    // the block is filled.
    WETGRAN_LANE void gather(ContactBlock &b, int p, const double *history, int itype, int jtype) const
    {
        const wetgran::laws::WillettPairConstants &k = constants_[itype * typeStride_ + jtype];
        b.bond[p] = history[bridgeOffset_];
        b.bondGamma[p] = k.twoPiGamma;
        b.bondCos[p] = k.cosTheta;
    }

    // The block's contacts in one loop, as linearContacts without cohesion: the normal lane, the
    // bridge's force on the pairs the lanes can do (b.byLane[p] = 1) as
    // CohesionModel<COHESION_WILLETT_CAPILLARY>::surfacesIntersect, willettTouchingForce and
    // addNormalForce compute it, and the tangential lane, all in registers. A pair with
    // b.byLane[p] = 0 goes through the lanes without the bridge; the caller redoes it from the
    // history (normal lane, model, tangential lane: FusedLinearPair::contactWithModel). One loop
    // instead of three (normal lanes stored, the bridges, tangential lanes): Willett 1.06x in the
    // paper quarter (doc/performance.md, study 35).
    template <bool UPDATE_HISTORY, bool LIMIT_FORCE>
    void contacts(ContactBlock &b, double dt) const
    {
        const int n = b.n;
        const bool eventCorrection = eventCorrection_, tangentialReduce = tangentialReduce_;
#pragma GCC ivdep
        for (int p = 0; p < n; ++p) {
            LaneContact c = normalLane<LIMIT_FORCE, false>(b, p);
            const double gap = c.r - b.radsum[p];
            const double vn = c.vn;
            // (& and |, not && and ||: a branch in the loop keeps it from being vectorized.)
            const bool noEvent = !eventCorrection | (gap * gap > 4.0 * vn * vn * dt * dt);
            // (A bridge of a type pair made dry since it formed, 2 pi gamma = 0, goes to the model.)
            const bool lane = (b.bond[p] != 0.0) & (b.bondGamma[p] != 0.0) & noEvent;
            const wetgran::laws::WillettPairConstants k = {b.bondGamma[p], b.bondCos[p], 0.0, 0.0, 0.0};
            const double fn = -wetgran::laws::willettFmax(wetgran::laws::willettEffectiveRadius(b.radi[p], b.radj[p]), k);
            const double fx = fn * c.en0, fy = fn * c.en1, fz = fn * c.en2;
            c.fi0 = lane ? c.fi0 + fx : c.fi0;
            c.fi1 = lane ? c.fi1 + fy : c.fi1;
            c.fi2 = lane ? c.fi2 + fz : c.fi2;
            c.fj0 = lane ? c.fj0 - fx : c.fj0;
            c.fj1 = lane ? c.fj1 - fy : c.fj1;
            c.fj2 = lane ? c.fj2 - fz : c.fj2;
            c.Fn = lane & tangentialReduce ? c.Fn + fn : c.Fn;
            b.byLane[p] = lane;
            tangentialLane<UPDATE_HISTORY>(b, p, c, dt);
        }
    }

    // Whether a pair has a bridge: one on the gap without has no force (the model's surfacesClose
    // would only clear its cohesion flag), and the fused loop does not gather it.
    WETGRAN_LANE bool bonded(const double *history) const { return history[bridgeOffset_] != 0.0; }

    // A bridged pair on the gap, as the gap block is filled: its type pair's constants.
    WETGRAN_LANE void gatherGap(GapBlock &g, int q, int itype, int jtype) const
    {
        const wetgran::laws::WillettPairConstants &k = constants_[itype * typeStride_ + jtype];
        g.bondGamma[q] = k.twoPiGamma;
        g.bondCos[q] = k.cosTheta;
        g.bondVolume[q] = k.vb;
        g.bondCbrtVolume[q] = k.cbrtVb;
        g.bondThetaFactor[q] = k.thetaFactor;
    }

    // The bridges on the gap the lanes can do (g.byLane[q] = 1), as
    // CohesionModel<COHESION_WILLETT_CAPILLARY>::surfacesClose, willettGapForce, its ReachGuard and
    // addNormalForce compute them; reach = LIGGGHTS' contact distance factor - 1.
    void gap(GapBlock &g, double dt, double reach) const
    {
        const int n = g.n;
        const bool eventCorrection = eventCorrection_;
#pragma GCC ivdep
        for (int q = 0; q < n; ++q) {
            const wetgran::laws::WillettPairConstants k = {g.bondGamma[q], g.bondCos[q], g.bondVolume[q],
                                                           g.bondCbrtVolume[q], g.bondThetaFactor[q]};
            const wetgran::laws::WillettBridge bridge =
                wetgran::laws::willettBridge(wetgran::laws::willettEffectiveRadius(g.radi[q], g.radj[q]), k);
            const double r = std::sqrt(g.rsq[q]);
            const double s = r - g.radsum[q];
            // The relative motion of a step: what the event test and the reach guard compare.
            const double dv0 = g.vr1[q] * dt, dv1 = g.vr2[q] * dt, dv2 = g.vr3[q] * dt;
            double step2 = 0.0;
            step2 += dv0 * dv0;
            step2 += dv1 * dv1;
            step2 += dv2 * dv2;
            const double margin = reach * g.radsum[q] - bridge.sCrit;
            const bool noEvent = !eventCorrection | (s * s > step2);
            const bool lane = (s > 0.0) & !(s > bridge.sCrit) & noEvent & (step2 <= margin * margin);
            const double sh = s * bridge.invLength;
            const double fn = -bridge.fmax / (1.0 + sh * (1.05 + 2.5 * sh));
            const double rinv = 1.0 / r;
            const double fx = fn * (g.d0[q] * rinv), fy = fn * (g.d1[q] * rinv), fz = fn * (g.d2[q] * rinv);
            g.fi0[q] = 0.0 + fx;
            g.fi1[q] = 0.0 + fy;
            g.fi2[q] = 0.0 + fz;
            g.fj0[q] = 0.0 - fx;
            g.fj1[q] = 0.0 - fy;
            g.fj2[q] = 0.0 - fz;
            g.ti0[q] = g.ti1[q] = g.ti2[q] = g.tj0[q] = g.tj1[q] = g.tj2[q] = 0.0;
            g.hasForce[q] = lane;
            g.byLane[q] = lane;
        }
    }

private:
    int bridgeOffset_;
    bool eventCorrection_;
    bool tangentialReduce_;
    const wetgran::laws::WillettPairConstants *constants_;  // the model's, per type pair
    int typeStride_;
};

} // namespace Wetgran

#endif
