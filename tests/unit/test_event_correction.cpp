// Unit tests of the event correction (src-plugin/laws/event_correction.h): the fraction of a
// step before a crossing, the crossing force against hand values, and the property it exists
// for: along a prescribed motion the leapfrog impulse up to t_n + dt/2 equals the exact
// integral of the law, for a jump and for a kink, wherever in the step the crossing falls;
// without the correction it is off by first order.
#include <gtest/gtest.h>
#include <cmath>

#include "laws/event_correction.h"
#include "laws/linear_irreversible.h"
#include "laws/willett.h"

using namespace wetgran::laws;

TEST(EventCorrection, FractionOfTheStepBeforeTheCrossing)
{
    EXPECT_DOUBLE_EQ(eventFraction(3.0, -1.0, 0.0), 0.75);   // contact after 3/4 of the step
    EXPECT_DOUBLE_EQ(eventFraction(0.9, 1.3, 1.0), 0.25);    // rupture distance 1 passed after 1/4
    EXPECT_DOUBLE_EQ(eventFraction(-0.5, 0.5, 0.0), 0.5);    // leaving contact half way
    EXPECT_EQ(eventFraction(2.0, 1.0, 0.0), -1.0);           // both apart: no event
    EXPECT_EQ(eventFraction(-2.0, -1.0, 0.0), -1.0);         // both touching (bond made at run start)
}

TEST(EventCorrection, JumpBetweenConstantBranches)
{
    const NoBond none;
    const LinearIrreversibleTouching touching = {0.0013};
    for (double phi : {0.0, 0.2, 0.5, 0.9, 1.0}) {
        // after + (before - after)(phi - 1/2): from 0.5 to 1.5 times the new force.
        const double f = crossingForce(phi, phi - 1.0, phi, none, touching);
        EXPECT_NEAR(f, -0.0013 * (1.5 - phi), 1e-18) << phi;
    }
}

TEST(EventCorrection, PreviousGapOnlyNearTheThreshold)
{
    const double delta[3] = {0.0, 0.0, 2.0e-3 + 4.0e-6};  // centres 2.004 mm apart, radii sum 2 mm
    const double vi[3] = {0.0, 0.0, 0.5}, vj[3] = {0.0, 0.0, -0.5};
    double before = 0.0;
    // 1 m/s apart for 10 us: the gap grew from -6 um to 4 um, so it crossed contact.
    ASSERT_TRUE(previousGapNear(delta, vi, vj, 1e-5, 2.0e-3, 4.0e-6, 0.0, before));
    EXPECT_NEAR(before, -6.0e-6, 1e-15);
    // Not the rupture distance 50 um away: no square root taken.
    EXPECT_FALSE(previousGapNear(delta, vi, vj, 1e-5, 2.0e-3, 4.0e-6, 50e-6, before));
    // A resting wall (vj null).
    ASSERT_TRUE(previousGapNear(delta, vi, nullptr, 1e-5, 2.0e-3, 4.0e-6, 0.0, before));
    EXPECT_NEAR(before, -1.0e-6, 1e-15);
}

namespace {

template <typename F>
double simpson(F f, double a, double b, int n = 2000)
{
    const double h = (b - a) / n;
    double sum = f(a) + f(b);
    for (int i = 1; i < n; ++i) sum += f(a + i * h) * (i % 2 ? 4.0 : 2.0);
    return sum * h / 3.0;
}

// Leapfrog impulse, sum of F_k dt over the steps up to the first after the crossing, of a law
// that changes from `before` to `after` at the gap `threshold`, along s(t) = s0 + v t with the
// crossing at t_e inside step (t_10, t_11]; against the exact integral up to t_11 + dt/2. The
// largest error over crossings spread through the step, in units of the force scale times dt.
template <typename Before, typename After>
double impulseError(Before before, After after, double threshold, double v, bool corrected)
{
    const double dt = 1e-6;
    double worst = 0.0;
    for (double phi : {0.03, 0.25, 0.49, 0.51, 0.77, 0.98}) {
        const double te = 10.0 * dt + phi * dt;
        const double s0 = threshold - v * te;
        auto s = [&](double t) { return s0 + v * t; };
        double impulse = 0.0;
        for (int k = 1; k <= 10; ++k) impulse += before(s(k * dt)) * dt;
        const double sPrev = s(10 * dt), sNow = s(11 * dt);
        impulse += (corrected ? crossingForce(sPrev, sNow, eventFraction(sPrev, sNow, threshold), before, after)
                              : after(sNow)) * dt;
        // Exact: each branch integrated over its part of [t_1 - dt/2, t_11 + dt/2] (Simpson).
        const double a = 0.5 * dt, b = te, c = 11.5 * dt;
        const double exact = simpson([&](double t) { return before(s(t)); }, a, b) +
                             simpson([&](double t) { return after(s(t)); }, b, c);
        const double scale = std::fabs(before(s(dt))) + std::fabs(after(s(c))) + std::fabs(before(s(b))) +
                             std::fabs(after(s(b)));
        worst = std::fmax(worst, std::fabs(impulse - exact) / (scale * dt));
    }
    return worst;
}

} // namespace

TEST(EventCorrection, ImpulseExactAcrossJumpsAndKinks)
{
    const double f0 = 0.0013, kc = 50.0, v = 0.5;
    const NoBond none;
    const LinearIrreversibleTouching touching = {f0};
    const LinearIrreversibleOnGap onGap = {f0, kc};
    EXPECT_LT(impulseError(none, touching, 0.0, -v, true), 1e-9);           // bond forms at contact
    EXPECT_LT(impulseError(touching, onGap, 0.0, v, true), 1e-9);           // leaves contact: kink
    EXPECT_LT(impulseError(onGap, touching, 0.0, -v, true), 1e-9);          // regains contact: kink
    EXPECT_LT(impulseError(onGap, none, f0 / kc, v, true), 1e-9);           // passes the range: kink
    // Eq. 7 is not linear in s: what is left is the midpoint rule's own second-order error on
    // the eleven steps, (v dt)^2 against the bridge's length sqrt(V_b / r_eff) = 0.2 mm,
    // against half a step of the force without the correction.
    const WillettBridge b = willettBridge(1e-3, 42e-12, 0.02, 20.0 * M_PI / 180.0);
    const WillettOnGap willettGap = {b};
    const WillettTouching willettTouching = {b.fmax};
    EXPECT_LT(impulseError(willettGap, none, b.sCrit, v, true), 1e-3);               // rupture: jump
    EXPECT_GT(impulseError(willettGap, none, b.sCrit, v, false), 0.1);
    EXPECT_LT(impulseError(willettGap, willettTouching, 0.0, -v, true), 1e-3);       // regains contact
    EXPECT_LT(impulseError(willettTouching, willettGap, 0.0, v, true), 1e-3);        // leaves contact
}

TEST(EventCorrection, WithoutItTheJumpIsFirstOrder)
{
    const NoBond none;
    const LinearIrreversibleTouching touching = {0.0013};
    // Uncorrected, the impulse is off by (1/2 - phi) f0 dt: up to half a step of the force
    // (0.48 f0 dt at phi = 0.98, against the scale 2 f0 dt).
    EXPECT_GT(impulseError(none, touching, 0.0, -0.5, false), 0.2);
}
