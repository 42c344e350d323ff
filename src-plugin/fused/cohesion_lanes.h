// A cohesion model's touching force over a contact block (contact_block.h), for the pairs where
// it is a plain function of the block's values: those pairs skip the pass that hands each pair
// to the model, the rest go to it as before. The lanes do the model's operations in its order,
// so the bits are the model's (tests/decks/test_fused_loop.py compares with LIGGGHTS' loop).
//
// NoLanes: every touching pair goes to the model (linear/irreversible).
// WillettLanes: cohesion willett/capillary. A bridged pair in contact pulls with -f_max (cached in
// its history); only the step in which a contact may have begun (|gap| within 2 |v_n| dt, the
// model's test) and a pair without a bridge yet (it forms here) need the model.
#ifndef WETGRAN_FUSED_COHESION_LANES_H
#define WETGRAN_FUSED_COHESION_LANES_H

#include "contact_interface.h"
#include "fused/contact_block.h"

namespace Wetgran {

struct NoLanes {
    static const bool ENABLED = false;
    template <typename Model>
    void connect(const Model &) {}
    WETGRAN_LANE void gather(ContactBlock &, int, const double *) const {}
    void touching(ContactBlock &, double) const {}
};

class WillettLanes {
public:
    static const bool ENABLED = true;
    WillettLanes() : bridgeOffset_(0), eventCorrection_(true), tangentialReduce_(false) {}

    template <typename Model>
    void connect(const Model &willett)
    {
        bridgeOffset_ = willett.bridgeHistoryOffset();
        eventCorrection_ = willett.eventCorrection();
        tangentialReduce_ = willett.tangentialReduce();
    }

    // The bridge's flag and f_max, from the pair's history, as the block is filled.
    WETGRAN_LANE void gather(ContactBlock &b, int p, const double *history) const
    {
        b.bond[p] = history[bridgeOffset_];
        b.bondForce[p] = history[bridgeOffset_ + 1];
    }

    // After the normal lanes: the bridge's force on the pairs it can do (b.byLane[p] = 1), as
    // CohesionModel<COHESION_WILLETT_CAPILLARY>::surfacesIntersect, willettTouchingForce and
    // addNormalForce compute it.
    void touching(ContactBlock &b, double dt) const
    {
        const int n = b.n;
        const bool eventCorrection = eventCorrection_, tangentialReduce = tangentialReduce_;
#pragma GCC ivdep
        for (int p = 0; p < n; ++p) {
            const double gap = b.r[p] - b.radsum[p];
            const double vn = b.vn[p];
            const bool noEvent = !eventCorrection || gap * gap > 4.0 * vn * vn * dt * dt;
            const bool lane = b.bond[p] != 0.0 && noEvent;
            const double fn = -b.bondForce[p];
            const double fx = fn * b.en0[p], fy = fn * b.en1[p], fz = fn * b.en2[p];
            b.fi0[p] = lane ? b.fi0[p] + fx : b.fi0[p];
            b.fi1[p] = lane ? b.fi1[p] + fy : b.fi1[p];
            b.fi2[p] = lane ? b.fi2[p] + fz : b.fi2[p];
            b.fj0[p] = lane ? b.fj0[p] - fx : b.fj0[p];
            b.fj1[p] = lane ? b.fj1[p] - fy : b.fj1[p];
            b.fj2[p] = lane ? b.fj2[p] - fz : b.fj2[p];
            b.Fn[p] = lane && tangentialReduce ? b.Fn[p] + fn : b.Fn[p];
            b.byLane[p] = lane;
        }
    }

private:
    int bridgeOffset_;
    bool eventCorrection_;
    bool tangentialReduce_;
};

} // namespace Wetgran

#endif
