// Unit tests of the header-only force laws against the paper's formulas (WCPT7 2014,
// eqs. 5-10), independent of LIGGGHTS.
#include <gtest/gtest.h>
#include <cmath>
#include <functional>

#include "laws/linear_irreversible.h"
#include "laws/willett.h"

using namespace wetgran::laws;

namespace {

// Composite Simpson rule, for the work integrals.
double integrate(const std::function<double(double)> &f, double a, double b, int n = 20000)
{
    const double h = (b - a) / n;
    double sum = f(a) + f(b);
    for (int i = 1; i < n; ++i) sum += f(a + i * h) * (i % 2 ? 4.0 : 2.0);
    return sum * h / 3.0;
}

const double kF0 = 0.0013, kKc = 50.0;                       // paper, sec. 5.1
const double kVb = 42e-12, kGamma = 0.020, kTheta = 20.0 * M_PI / 180.0;  // paper, sec. 4.4
const double kReff = 1.1e-3;

} // namespace

TEST(LinearIrreversible, ValuesOnEachBranch)
{
    EXPECT_DOUBLE_EQ(linearIrreversibleForce(1e-5, kF0, kKc), -kF0);       // in contact
    EXPECT_DOUBLE_EQ(linearIrreversibleForce(0.0, kF0, kKc), -kF0);        // at delta = 0
    EXPECT_DOUBLE_EQ(linearIrreversibleForce(-1e-5, kF0, kKc), -kF0 + kKc * 1e-5);
    EXPECT_DOUBLE_EQ(linearIrreversibleForce(-2e-5, kF0, kKc), -0.0013 + 50.0 * 2e-5);
    EXPECT_EQ(linearIrreversibleForce(-3e-5, kF0, kKc), 0.0);              // beyond f0/kc = 2.6e-5
}

TEST(LinearIrreversible, ContinuousAtZeroAndZeroBeyondRange)
{
    const double range = linearIrreversibleRange(kF0, kKc);
    EXPECT_DOUBLE_EQ(range, 2.6e-5);
    EXPECT_NEAR(linearIrreversibleForce(-1e-15, kF0, kKc), -kF0, 1e-12);
    EXPECT_LT(linearIrreversibleForce(-range * (1 - 1e-9), kF0, kKc), 0.0);
    EXPECT_EQ(linearIrreversibleForce(-range * (1 + 1e-9), kF0, kKc), 0.0);
    EXPECT_TRUE(linearIrreversibleHolds(-range * (1 - 1e-9), kF0, kKc));
    EXPECT_FALSE(linearIrreversibleHolds(-range * (1 + 1e-9), kF0, kKc));
}

TEST(LinearIrreversible, WorkOfOneSeparation)
{
    const double range = linearIrreversibleRange(kF0, kKc);
    const double work = integrate([](double s) { return -linearIrreversibleForce(-s, kF0, kKc); },
                                  0.0, range);
    EXPECT_NEAR(work, kF0 * kF0 / (2 * kKc), 1e-12 * work);
    EXPECT_DOUBLE_EQ(linearIrreversibleWork(kF0, kKc), 1.69e-8);  // paper: same as a 42 nl bridge
}

TEST(Willett, EffectiveRadius)
{
    EXPECT_DOUBLE_EQ(willettEffectiveRadius(1e-3, 1e-3), 1e-3);
    EXPECT_DOUBLE_EQ(willettEffectiveRadius(1e-3, 3e-3), 1.5e-3);
    EXPECT_NEAR(willettEffectiveRadius(1e-3, 1e9), willettEffectiveRadiusWall(1e-3), 1e-14);
}

TEST(Willett, RuptureDistanceEq8)
{
    // r (1 + theta/2) [ (V/r^3)^(1/3) + 0.1 (V/r^3)^(2/3) ], written out independently.
    const double x = std::pow(kVb / std::pow(kReff, 3), 1.0 / 3.0);
    const double expected = kReff * (1 + kTheta / 2) * (x + 0.1 * std::pow(kVb / std::pow(kReff, 3), 2.0 / 3.0));
    EXPECT_NEAR(willettRuptureDistance(kReff, kVb, kTheta), expected, 1e-15 * expected);
    EXPECT_NEAR(x, 0.31600, 1e-5);  // (42 nl)^(1/3) / 1.1 mm
}

TEST(Willett, ValuesAtChosenSeparations)
{
    const WillettBridge b = willettBridge(kReff, kVb, kGamma, kTheta);
    const double fmax = 2 * M_PI * kGamma * kReff * std::cos(kTheta);
    EXPECT_NEAR(b.fmax, fmax, 1e-15 * fmax);
    EXPECT_DOUBLE_EQ(willettForce(b, -1e-5), -b.fmax);  // in contact
    for (double s : {1e-6, 1e-5, 5e-5, 1e-4, 3e-4}) {
        const double sh = s * std::sqrt(kReff / kVb);
        const double expected = -fmax / (1 + 1.05 * sh + 2.5 * sh * sh);
        EXPECT_NEAR(willettForce(b, s), expected, 1e-13 * std::fabs(expected)) << "s = " << s;
    }
}

TEST(Willett, ContinuousAtContactAndZeroBeyondRupture)
{
    const WillettBridge b = willettBridge(kReff, kVb, kGamma, kTheta);
    EXPECT_DOUBLE_EQ(willettForce(b, 0.0), -b.fmax);
    EXPECT_NEAR(willettForce(b, 1e-15), -b.fmax, 1e-9 * b.fmax);
    EXPECT_LT(willettForce(b, b.sCrit * (1 - 1e-12)), 0.0);
    EXPECT_EQ(willettForce(b, b.sCrit * (1 + 1e-12)), 0.0);
}

TEST(Willett, VolumeToZeroLimit)
{
    // Rupture distance and work vanish with V_b; the force at contact does not depend on V_b.
    double previous = 1e300;
    for (double vb : {1e-9, 1e-12, 1e-15, 1e-18, 1e-21}) {
        const WillettBridge b = willettBridge(kReff, vb, kGamma, kTheta);
        EXPECT_LT(b.sCrit, previous);
        previous = b.sCrit;
        EXPECT_DOUBLE_EQ(b.fmax, willettBridge(kReff, kVb, kGamma, kTheta).fmax);
        EXPECT_TRUE(std::isfinite(willettWork(b)));
    }
    // s_crit -> (1 + theta/2) V^(1/3) and the work -> 0 like sqrt(V) as V -> 0.
    EXPECT_NEAR(previous / std::cbrt(1e-21), 1 + kTheta / 2, 1e-3);
    EXPECT_LT(willettWork(willettBridge(kReff, 1e-21, kGamma, kTheta)),
              1e-4 * willettWork(willettBridge(kReff, kVb, kGamma, kTheta)));
    EXPECT_EQ(willettRuptureDistance(kReff, 0.0, kTheta), 0.0);  // V_b = 0: dry, finite
}

TEST(Willett, WorkOfOneSeparationArctanForm)
{
    for (double vb : {4.2e-12, 20e-12, 42e-12, 130e-12}) {
        const WillettBridge b = willettBridge(kReff, vb, kGamma, kTheta);
        const double numeric = integrate([&b](double s) { return -willettForce(b, s); }, 0.0, b.sCrit);
        EXPECT_NEAR(willettWork(b), numeric, 1e-10 * numeric) << "V_b = " << vb;
    }
}

TEST(Willett, WorkGrowsWithVolumeAndEqualsLinearIrreversibleNear42nl)
{
    // Paper, sec. 5.1: f0 = 1.3 mN, k_c = 50 N/m give the adhesive energy of a 42 nl bridge
    // (for its mean radius). Check the order of magnitude: within a factor of two.
    const double w42 = willettWork(willettBridge(kReff, 42e-12, kGamma, kTheta));
    EXPECT_GT(w42, 0.5 * linearIrreversibleWork(kF0, kKc));
    EXPECT_LT(w42, 2.0 * linearIrreversibleWork(kF0, kKc));
    EXPECT_LT(willettWork(willettBridge(kReff, 4.2e-12, kGamma, kTheta)), w42);
    EXPECT_GT(willettWork(willettBridge(kReff, 130e-12, kGamma, kTheta)), w42);
}
