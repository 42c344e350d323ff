// Linear irreversible adhesion (Roy, Singh, Luding, Weinhart, WCPT7 2014, eqs. 5-6;
// Singh, Magnanimo, Luding, Powder Technol. 2013).
//
// Header-only, no LIGGGHTS dependency: the LIGGGHTS model class and the unit tests call the
// same functions. Sign convention as LIGGGHTS' Fn: positive pushes the surfaces apart, so an
// adhesive force is negative. delta is the overlap (> 0 in contact, < 0 for a gap).
#ifndef WETGRAN_LAWS_LINEAR_IRREVERSIBLE_H
#define WETGRAN_LAWS_LINEAR_IRREVERSIBLE_H

namespace wetgran {
namespace laws {

// Adhesive force of a pair that has touched since it last separated (eq. 6 without f_n):
// -f0 in contact, -f0 - k_c*delta on the gap branch -f0/k_c < delta <= 0, zero beyond.
// No division: the branch test is done on the force itself, so the hot path needs no
// cached range.
inline double linearIrreversibleForce(double delta, double f0, double kc)
{
    if (delta > 0.0) return -f0;
    const double f = -f0 - kc * delta;
    return f < 0.0 ? f : 0.0;
}

// The two branches of the law as functions of the gap s = -delta, each continued beyond its
// ends, for the event correction (laws/event_correction.h): touching, and on the gap.
struct LinearIrreversibleTouching {
    double f0;
    double operator()(double) const { return -f0; }
};
struct LinearIrreversibleOnGap {
    double f0, kc;
    double operator()(double s) const { return -f0 + kc * s; }
};

// True while a pair that has touched is still held (delta above -f0/k_c).
inline bool linearIrreversibleHolds(double delta, double f0, double kc)
{
    return delta > 0.0 || -f0 - kc * delta < 0.0;
}

// Separation (-delta) at which the adhesion is gone: f0/k_c.
inline double linearIrreversibleRange(double f0, double kc)
{
    return f0 / kc;
}

// Work needed to pull a pair apart from delta = 0 to beyond the range:
// integral of (f0 + k_c*delta) over -f0/k_c..0 = f0^2 / (2 k_c).
inline double linearIrreversibleWork(double f0, double kc)
{
    return 0.5 * f0 * f0 / kc;
}

} // namespace laws
} // namespace wetgran

#endif
