// Unit tests of the fused loop's contact block (src-plugin/fused/contact_block.h): the lanes
// against the linear contact written out here as the reference paper's eqs. 2-4 with a Coulomb
// slider (surface velocity, spring-dashpot normal force, tangential spring rotated into the
// contact plane and cut at mu |F_n|), for sticking, sliding and zero-length springs; and the
// cohesion path (normal lanes, a force added pair by pair, tangential lanes) against the dry
// path, bit for bit when nothing is added, and with Coulomb's limit raised by tangential_reduce.
#include <gtest/gtest.h>
#include <cmath>
#include <random>
#include <vector>

#include "fused/cohesion_lanes.h"
#include "fused/contact_block.h"
#include "laws/willett.h"
#include "willett_bridge_force.h"

using Wetgran::ContactBlock;
using Wetgran::GapBlock;

namespace {

struct Pair {
    double delta[3], vr[3], wi[3], wj[3], radi, radj, kn, kt, gamman, gammat, mu, shear[3];
};

// The law, with vectors: what the lanes must compute (up to rounding).
struct Expected {
    double fi[3], ti[3], tj[3], shear[3];
    bool sliding;
};

double dot(const double *a, const double *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

Expected law(const Pair &c, double dt, double extraNormal)
{
    Expected e;
    const double r = std::sqrt(dot(c.delta, c.delta));
    double n[3], vt[3], vtr[3], wr[3], s[3];
    for (int k = 0; k < 3; ++k) n[k] = c.delta[k] / r;
    const double overlap = c.radi + c.radj - r;
    const double vn = dot(c.vr, n);
    // Contact point at the middle of the overlap: radii r_i - overlap/2, r_j - overlap/2.
    const double ci = c.radi - overlap / 2, cj = c.radj - overlap / 2;
    for (int k = 0; k < 3; ++k) {
        vt[k] = c.vr[k] - vn * n[k];
        wr[k] = ci * c.wi[k] + cj * c.wj[k];
    }
    // Relative tangential velocity at the contact point: vt - (c_i w_i + c_j w_j) x n, n = (x_i - x_j) / r.
    vtr[0] = vt[0] - (n[2] * wr[1] - n[1] * wr[2]);
    vtr[1] = vt[1] - (n[0] * wr[2] - n[2] * wr[0]);
    vtr[2] = vt[2] - (n[1] * wr[0] - n[0] * wr[1]);
    const double fn = c.kn * overlap - c.gamman * vn;
    for (int k = 0; k < 3; ++k) s[k] = c.shear[k] + vtr[k] * dt;
    const double sn = dot(s, n);
    for (int k = 0; k < 3; ++k) s[k] -= sn * n[k];
    const double smag = std::sqrt(dot(s, s));
    double ft[3];
    const double limit = c.mu * std::fabs(fn + extraNormal);
    e.sliding = c.kt * smag > limit;
    if (e.sliding) {
        for (int k = 0; k < 3; ++k) {
            ft[k] = smag > 0.0 ? -c.kt * s[k] * limit / (c.kt * smag) : 0.0;
            if (smag > 0.0) s[k] = -ft[k] / c.kt;
        }
    } else {
        for (int k = 0; k < 3; ++k) ft[k] = -c.kt * s[k] - c.gammat * vtr[k];
    }
    double torque[3] = {n[1] * ft[2] - n[2] * ft[1], n[2] * ft[0] - n[0] * ft[2], n[0] * ft[1] - n[1] * ft[0]};
    for (int k = 0; k < 3; ++k) {
        e.fi[k] = (fn + extraNormal) * n[k] + ft[k];
        e.ti[k] = -ci * torque[k];
        e.tj[k] = -cj * torque[k];
        e.shear[k] = s[k];
    }
    return e;
}

void put(ContactBlock &b, int p, const Pair &c)
{
    b.d0[p] = c.delta[0]; b.d1[p] = c.delta[1]; b.d2[p] = c.delta[2];
    b.rsq[p] = dot(c.delta, c.delta);
    b.radi[p] = c.radi; b.radj[p] = c.radj; b.radsum[p] = c.radi + c.radj;
    b.vr1[p] = c.vr[0]; b.vr2[p] = c.vr[1]; b.vr3[p] = c.vr[2];
    b.wi0[p] = c.wi[0]; b.wi1[p] = c.wi[1]; b.wi2[p] = c.wi[2];
    b.wj0[p] = c.wj[0]; b.wj1[p] = c.wj[1]; b.wj2[p] = c.wj[2];
    b.kn[p] = c.kn; b.kt[p] = c.kt; b.gamman[p] = c.gamman; b.gammat[p] = c.gammat; b.mu[p] = c.mu;
    b.sh0[p] = c.shear[0]; b.sh1[p] = c.shear[1]; b.sh2[p] = c.shear[2];
}

// Contacts of mm grains (overlaps up to 1% of the radius), velocities ~ 0.1 m/s, spring
// elongations from none to well past Coulomb's limit.
std::vector<Pair> contacts(int n, unsigned seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0), radius(0.7e-3, 1.5e-3), depth(0.0, 0.01);
    std::vector<Pair> out;
    for (int p = 0; p < n; ++p) {
        Pair c;
        c.radi = radius(rng);
        c.radj = radius(rng);
        double dir[3] = {u(rng), u(rng), u(rng)};
        const double len = std::sqrt(dot(dir, dir));
        const double r = (c.radi + c.radj) * (1.0 - depth(rng));
        for (int k = 0; k < 3; ++k) {
            c.delta[k] = dir[k] / len * r;
            c.vr[k] = 0.1 * u(rng);
            c.wi[k] = 50.0 * u(rng);
            c.wj[k] = 50.0 * u(rng);
            // Every third contact starts with no elongation, one in six with a large one (sliding).
            c.shear[k] = p % 3 == 0 ? 0.0 : (p % 6 == 1 ? 1e-4 : 1e-7) * u(rng);
        }
        c.kn = 100.0;
        c.kt = 100.0 * 2.0 / 7.0;
        c.gamman = 2e-3 * 1e-5;  // meff * gamma_n
        c.gammat = c.gamman * 2.0 / 7.0;
        c.mu = p % 4 == 0 ? 0.0 : 0.5;  // mu = 0: every spring of non-zero length is cut to nothing
        out.push_back(c);
    }
    return out;
}

const double kDt = 1e-5;

void expectNear(double value, double expected, double scale)
{
    EXPECT_NEAR(value, expected, 1e-9 * scale + 1e-300);
}

TEST(ContactBlock, LanesComputeTheLinearContactWithCoulombsLimit)
{
    const std::vector<Pair> pairs = contacts(ContactBlock::kSize, 15485863u);
    static ContactBlock b;
    b.n = ContactBlock::kSize;
    for (int p = 0; p < b.n; ++p) put(b, p, pairs[p]);
    Wetgran::linearContacts<true, false>(b, kDt);
    int sliding = 0, sticking = 0;
    for (int p = 0; p < b.n; ++p) {
        const Expected e = law(pairs[p], kDt, 0.0);
        const double f = std::sqrt(dot(e.fi, e.fi));
        expectNear(b.fi0[p], e.fi[0], f);
        expectNear(b.fi1[p], e.fi[1], f);
        expectNear(b.fi2[p], e.fi[2], f);
        // Newton's third law: j gets the opposite force.
        EXPECT_EQ(b.fj0[p], -b.fi0[p]);
        EXPECT_EQ(b.fj2[p], -b.fi2[p]);
        const double t = f * 2e-3;
        expectNear(b.ti0[p], e.ti[0], t);
        expectNear(b.ti1[p], e.ti[1], t);
        expectNear(b.tj2[p], e.tj[2], t);
        const double s = std::sqrt(dot(e.shear, e.shear)) + 1e-12;
        expectNear(b.sh0[p], e.shear[0], s);
        expectNear(b.sh1[p], e.shear[1], s);
        expectNear(b.sh2[p], e.shear[2], s);
        e.sliding ? ++sliding : ++sticking;
    }
    EXPECT_GT(sliding, 5);   // the set covers both branches of the slider
    EXPECT_GT(sticking, 5);
}

TEST(ContactBlock, CohesionPathIsTheDryPathWhenNothingIsAdded)
{
    const std::vector<Pair> pairs = contacts(ContactBlock::kSize - 3, 104729u + 10000u);
    static ContactBlock dry, wet;
    dry.n = wet.n = static_cast<int>(pairs.size());
    for (int p = 0; p < dry.n; ++p) {
        put(dry, p, pairs[p]);
        put(wet, p, pairs[p]);
    }
    Wetgran::linearContacts<true, true>(dry, kDt);
    Wetgran::normalContacts<true>(wet);
    Wetgran::tangentialContacts<true>(wet, kDt);
    for (int p = 0; p < dry.n; ++p) {
        // The same operations in the same order: the same bits.
        EXPECT_EQ(dry.fi0[p], wet.fi0[p]);
        EXPECT_EQ(dry.fi1[p], wet.fi1[p]);
        EXPECT_EQ(dry.fj2[p], wet.fj2[p]);
        EXPECT_EQ(dry.ti0[p], wet.ti0[p]);
        EXPECT_EQ(dry.tj1[p], wet.tj1[p]);
        EXPECT_EQ(dry.sh0[p], wet.sh0[p]);
        EXPECT_EQ(dry.sh2[p], wet.sh2[p]);
    }
}

TEST(ContactBlock, AForceAddedBetweenTheLanesReachesTheTotalAndCoulombsLimit)
{
    // A cohesion model with tangential_reduce adds its (attractive) force to the pair's and to
    // the normal force that Coulomb's limit uses.
    const std::vector<Pair> pairs = contacts(64, 7919u + 10000u);
    static ContactBlock b;
    b.n = static_cast<int>(pairs.size());
    for (int p = 0; p < b.n; ++p) put(b, p, pairs[p]);
    Wetgran::normalContacts<false>(b);
    const double fCohesion = -2e-4;  // N, about a Willett bridge's f_max for mm grains
    for (int p = 0; p < b.n; ++p) {
        b.fi0[p] += fCohesion * b.en0[p];
        b.fi1[p] += fCohesion * b.en1[p];
        b.fi2[p] += fCohesion * b.en2[p];
        b.fj0[p] -= fCohesion * b.en0[p];
        b.fj1[p] -= fCohesion * b.en1[p];
        b.fj2[p] -= fCohesion * b.en2[p];
        b.Fn[p] += fCohesion;
    }
    Wetgran::tangentialContacts<true>(b, kDt);
    for (int p = 0; p < b.n; ++p) {
        const Expected e = law(pairs[p], kDt, fCohesion);
        const double f = std::sqrt(dot(e.fi, e.fi)) + std::fabs(fCohesion);
        expectNear(b.fi0[p], e.fi[0], f);
        expectNear(b.fi1[p], e.fi[1], f);
        expectNear(b.fi2[p], e.fi[2], f);
        expectNear(b.fj1[p], -e.fi[1], f);
        const double s = std::sqrt(dot(e.shear, e.shear)) + 1e-12;
        expectNear(b.sh1[p], e.shear[1], s);
    }
}

// The paper's bridge: V_b = 42 nl, gamma = 0.02 N/m, theta = 20 degrees.
const double kVb = 4.2e-11, kGamma = 0.02, kTheta = 20.0 * M_PI / 180.0;

// What WillettLanes reads of the Willett model (its accessors), set by hand: one atom type, the
// paper's bridge for the type pair (1, 1) (index 1 * 2 + 1).
struct WillettSettings {
    int offset;
    bool correction, reduce;
    std::vector<wetgran::laws::WillettPairConstants> table;
    WillettSettings(int offset, bool correction, bool reduce)
        : offset(offset), correction(correction), reduce(reduce),
          table(4, wetgran::laws::willettPairConstants(kVb, kGamma, kTheta))
    {
    }
    int bridgeHistoryOffset() const { return offset; }
    bool eventCorrection() const { return correction; }
    bool tangentialReduce() const { return reduce; }
    const wetgran::laws::WillettPairConstants *pairConstants() const { return &table[0]; }
    int typeStride() const { return 2; }
};

// f_max of a pair of radii as the model computed it when bridges cached it in the history.
double cachedFmax(double radi, double radj)
{
    return wetgran::laws::willettBridge(wetgran::laws::willettEffectiveRadius(radi, radj), kVb, kGamma, kTheta).fmax;
}

// A bridge's constants from its type pair's constants (what the model and the lanes compute each
// step) are those of eqs. 7-8 as written out for one bridge, to the bit: the history used to cache
// the latter, and trajectories must not change with the layout.
TEST(WillettLanes, BridgeConstantsFromTheTypePairAreTheFormulasToTheBit)
{
    std::mt19937 rng(15485863u);
    std::uniform_real_distribution<double> radius(0.5e-3, 2e-3), volume(1e-12, 1e-10), angle(0.0, 1.5);
    for (int k = 0; k < 1000; ++k) {
        const double radi = radius(rng), radj = radius(rng), vb = volume(rng), gamma = 0.01 + 0.05 * angle(rng);
        const double theta = angle(rng);
        const double rEff = 2.0 * radi * radj / (radi + radj);
        const double x = std::cbrt(vb) / rEff;
        const wetgran::laws::WillettBridge b =
            wetgran::laws::willettBridge(rEff, wetgran::laws::willettPairConstants(vb, gamma, theta));
        EXPECT_EQ(b.fmax, 2.0 * M_PI * gamma * rEff * std::cos(theta));
        EXPECT_EQ(b.invLength, std::sqrt(rEff / vb));
        EXPECT_EQ(b.sCrit, rEff * (1.0 + 0.5 * theta) * (x + 0.1 * x * x));
        EXPECT_EQ(rEff, wetgran::laws::willettEffectiveRadius(radj, radi));  // either order of the pair
    }
}

// The contacts' one loop with the bridges (WillettLanes::contacts) gives, bit for bit, what the
// three passes give with the bridge's -f_max added by hand between them on the pairs the lanes
// can do; the rest (no bridge yet, a contact that may have begun in this step) get the dry
// contact and byLane 0, for the model to redo.
TEST(WillettLanes, BridgedPairsPullWithFmaxInTheContactLoopAndTheRestGoToTheModel)
{
    // History of each pair: [unused, bridge flag]; offset 1.
    const std::vector<Pair> pairs = contacts(48, 15485867u);
    static ContactBlock b;
    b.n = static_cast<int>(pairs.size());
    std::vector<double> history(2 * b.n);
    Wetgran::WillettLanes lanes;
    const WillettSettings settings(1, true, true);
    lanes.connect(settings);
    for (int p = 0; p < b.n; ++p) {
        put(b, p, pairs[p]);
        history[2 * p + 1] = p % 5 == 0 ? 0.0 : 1.0;  // one in five has no bridge yet
        lanes.gather(b, p, &history[2 * p], 1, 1);
    }
    // One contact that may have begun in this step: overlap below 2 |v_n| dt.
    b.rsq[3] = std::pow(b.radsum[3] - 1e-9, 2);
    b.vr1[3] = 1.0 * b.d0[3] / std::sqrt(b.rsq[3]) * 10.0;
    static ContactBlock passes;
    passes = b;
    lanes.contacts<true, false>(b, kDt);

    Wetgran::normalContacts<false>(passes);
    std::vector<bool> expectLane(b.n);
    int byLane = 0;
    for (int p = 0; p < b.n; ++p) {
        const double gap = passes.r[p] - passes.radsum[p];
        const bool event = !(gap * gap > 4.0 * passes.vn[p] * passes.vn[p] * kDt * kDt);
        expectLane[p] = p % 5 != 0 && !event;
        if (!expectLane[p]) continue;
        const double fn = -cachedFmax(passes.radi[p], passes.radj[p]);
        const double fx = fn * passes.en0[p], fy = fn * passes.en1[p], fz = fn * passes.en2[p];
        passes.fi0[p] += fx; passes.fi1[p] += fy; passes.fi2[p] += fz;
        passes.fj0[p] -= fx; passes.fj1[p] -= fy; passes.fj2[p] -= fz;
        passes.Fn[p] += fn;  // tangential_reduce on
        ++byLane;
    }
    Wetgran::tangentialContacts<true>(passes, kDt);
    for (int p = 0; p < b.n; ++p) {
        EXPECT_EQ(b.byLane[p] != 0, expectLane[p]) << "pair " << p;
        EXPECT_EQ(b.fi0[p], passes.fi0[p]) << "pair " << p;
        EXPECT_EQ(b.fi1[p], passes.fi1[p]) << "pair " << p;
        EXPECT_EQ(b.fi2[p], passes.fi2[p]) << "pair " << p;
        EXPECT_EQ(b.fj0[p], passes.fj0[p]) << "pair " << p;
        EXPECT_EQ(b.fj2[p], passes.fj2[p]) << "pair " << p;
        EXPECT_EQ(b.ti1[p], passes.ti1[p]) << "pair " << p;
        EXPECT_EQ(b.tj2[p], passes.tj2[p]) << "pair " << p;
        EXPECT_EQ(b.sh0[p], passes.sh0[p]) << "pair " << p;
        EXPECT_EQ(b.sh2[p], passes.sh2[p]) << "pair " << p;
    }
    EXPECT_FALSE(b.byLane[3]);  // the event goes to the model
    EXPECT_GT(byLane, b.n / 2);
}

// Bridges on the gap: the lanes' force is the model's own (willettGapForce, the code its
// surfacesClose runs), bit for bit, times the normal; the pairs the lanes leave to the model are
// exactly those where the model does more than eq. 7: a possible exit from contact in this step,
// a rupture, a step too long for the contact distance. A pair without a bridge is dropped as the
// block is filled.
TEST(WillettLanes, GapBridgesPullWithEquation7AndEventsGoToTheModel)
{
    const double dt = 1.6e-5, reach = 0.35;  // LIGGGHTS' contact distance factor 1.35
    std::mt19937 rng(15485863u);
    std::uniform_real_distribution<double> u(-1.0, 1.0), radius(0.7e-3, 1.5e-3), gapShare(0.0, 1.15);
    static GapBlock g;
    g.n = 0;
    const int n = 96;
    std::vector<double> history(n);
    std::vector<int> flags(n, 0);
    std::vector<wetgran::laws::WillettBridge> bridges(n);
    std::vector<int> slot(n, -1);
    Wetgran::WillettLanes lanes;
    const WillettSettings settings(0, true, false);
    lanes.connect(settings);
    for (int p = 0; p < n; ++p) {
        const double radi = radius(rng), radj = radius(rng);
        // The constants as the model computed them when bridges cached them in the history.
        const wetgran::laws::WillettBridge bridge = wetgran::laws::willettBridge(
            wetgran::laws::willettEffectiveRadius(radi, radj), kVb, kGamma, kTheta);
        bridges[p] = bridge;
        double *h = &history[p];
        h[0] = p % 7 == 0 ? 0.0 : 1.0;  // one in seven has no bridge
        double dir[3] = {u(rng), u(rng), u(rng)};
        const double len = std::sqrt(dot(dir, dir));
        // Gaps from contact to past s_crit; one in eleven just off contact, moving out fast enough
        // to have left it in this step; one in thirteen near s_crit, moving in a step farther
        // than the contact distance reaches beyond s_crit (but less than its gap).
        const double margin = reach * (radi + radj) - bridge.sCrit;
        const double s = p % 11 == 0 ? 1e-8 : p % 13 == 0 ? 0.95 * bridge.sCrit : gapShare(rng) * bridge.sCrit;
        const double speed = p % 11 == 0 ? 0.01 : p % 13 == 0 ? 0.5 * (margin + s) / dt / std::sqrt(3.0) : 0.05;
        const int q = g.n;
        if (!lanes.bonded(h)) continue;
        lanes.gatherGap(g, q, 1, 1);
        slot[p] = q;
        for (int k = 0; k < 3; ++k) {
            const double e = dir[k] / len;
            (k == 0 ? g.d0 : k == 1 ? g.d1 : g.d2)[q] = e * (radi + radj + s);
            (k == 0 ? g.vr1 : k == 1 ? g.vr2 : g.vr3)[q] = speed * (p % 11 == 0 ? e : p % 13 == 0 ? 1.0 : u(rng));
        }
        g.rsq[q] = g.d0[q] * g.d0[q] + g.d1[q] * g.d1[q] + g.d2[q] * g.d2[q];
        g.radi[q] = radi;
        g.radj[q] = radj;
        g.radsum[q] = radi + radj;
        g.flags[q] = &flags[p];
        g.history[q] = h;
        ++g.n;
    }
    lanes.gap(g, dt, reach);
    int byLane = 0, events = 0, ruptures = 0, tooFast = 0;
    for (int p = 0; p < n; ++p) {
        EXPECT_EQ(slot[p] < 0, p % 7 == 0) << "pair " << p;
        if (slot[p] < 0) continue;
        const int q = slot[p];
        LIGGGHTS::ContactModels::SurfacesCloseData data;
        const double delta[3] = {g.d0[q], g.d1[q], g.d2[q]};
        double vi[3] = {g.vr1[q], g.vr2[q], g.vr3[q]}, vj[3] = {0.0, 0.0, 0.0};
        for (int k = 0; k < 3; ++k) data.delta[k] = delta[k];
        data.v_i = vi;
        data.v_j = vj;
        data.radsum = g.radsum[q];
        data.rsq = g.rsq[q];
        const double r = std::sqrt(g.rsq[q]), s = r - g.radsum[q];
        bool ruptured;
        const double fn = wetgran::willettGapForce(data, bridges[p], s, true, dt, ruptured);
        double step2 = 0.0, before;
        for (int k = 0; k < 3; ++k) step2 += vi[k] * dt * vi[k] * dt;
        const bool event = wetgran::laws::previousGapNear(delta, vi, vj, dt, g.radsum[q], s, 0.0, before);
        const double margin = reach * g.radsum[q] - bridges[p].sCrit;
        const bool fast = step2 > margin * margin;
        const bool expectLane = !ruptured && !event && !fast;
        EXPECT_EQ(g.byLane[q] != 0, expectLane) << "pair " << p;
        EXPECT_EQ(g.hasForce[q] != 0, expectLane) << "pair " << p;
        events += event && !ruptured;
        ruptures += ruptured;
        tooFast += fast && !ruptured && !event;
        if (!expectLane) continue;
        ++byLane;
        EXPECT_EQ(fn, wetgran::laws::willettForce(bridges[p], s));  // eq. 7 on the gap
        EXPECT_LT(fn, 0.0);
        const double rinv = 1.0 / r;
        EXPECT_EQ(g.fi0[q], fn * (delta[0] * rinv));
        EXPECT_EQ(g.fi2[q], fn * (delta[2] * rinv));
        EXPECT_EQ(g.fj1[q], 0.0 - fn * (delta[1] * rinv));
        EXPECT_EQ(g.ti0[q], 0.0);
        EXPECT_EQ(g.tj2[q], 0.0);
    }
    // Every kind of pair occurs, and most bridges are done by the lanes.
    EXPECT_GT(events, 0);
    EXPECT_GT(ruptures, 0);
    EXPECT_GT(tooFast, 0);
    EXPECT_GT(byLane, n / 2);
}

} // namespace
