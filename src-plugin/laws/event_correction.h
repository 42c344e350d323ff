// Event correction: the force of a step in which the gap of a bond crosses a point where its law
// changes branch (a bond forms at contact, a bonded pair leaves or regains contact, a bond
// ruptures), chosen so that the impulse, and so the work, is right to second order in dt.
//
// LIGGGHTS integrates with velocity Verlet, i.e. leapfrog: the force F_n evaluated at x_n kicks
// the velocity by F_n dt and stands for the interval [t_n - dt/2, t_n + dt/2], which the
// midpoint rule integrates to second order where the law is smooth. Where the law jumps (or
// kinks) at a time t_e inside the step (t_{n-1}, t_n], the scheme integrates the branch "before"
// up to t_n - dt/2 and "after" from there: an error of first order in dt for a jump (second, with
// a large constant, for a kink). With t_e = t_{n-1} + phi dt (phi from the gaps at t_{n-1} and
// t_n, linear in time), the step that first sees the new branch applies
//     F_n = (phi - 1/2) before(s_1) + (3/2 - phi) after(s_2),
// s_1, s_2 the gaps at the midpoints of [t_n - dt/2, t_e] and [t_e, t_n + dt/2]: the cumulative
// impulse up to t_n + dt/2 is then exact for branches linear in time, and it includes what step
// n-1 did not yet apply (phi > 1/2) or applied too long (phi < 1/2). For a jump between constant
// branches this is after + (before - after)(phi - 1/2).
//
// The gap at t_{n-1} needs no history: with velocity Verlet the velocities at force time are
// those the positions were advanced with, x_n = x_{n-1} + v dt, so the separation vector one
// step back is delta - (v_i - v_j) dt (for walls v_j is the wall's velocity).
#ifndef WETGRAN_LAWS_EVENT_CORRECTION_H
#define WETGRAN_LAWS_EVENT_CORRECTION_H

#include <cmath>

namespace wetgran {
namespace laws {

// Gap (surface distance, > 0 apart) one step back, from the present separation vector
// delta = x_i - x_j (or particle centre minus wall contact point), the velocities vi and vj
// (vj may be null: a resting wall), the time step and the radius sum (r_i for walls). False,
// without the square root, when the gap cannot have crossed `threshold` in the last step
// (its change is at most |v_i - v_j| dt).
inline bool previousGapNear(const double *delta, const double *vi, const double *vj, double dt, double radsum,
                            double gapNow, double threshold, double &gapBefore)
{
    double dv[3], dv2 = 0.0;
    for (int k = 0; k < 3; ++k) {
        dv[k] = (vi[k] - (vj ? vj[k] : 0.0)) * dt;
        dv2 += dv[k] * dv[k];
    }
    const double away = gapNow - threshold;
    if (away * away > dv2) return false;
    double d2 = 0.0;
    for (int k = 0; k < 3; ++k) d2 += (delta[k] - dv[k]) * (delta[k] - dv[k]);
    gapBefore = std::sqrt(d2) - radsum;
    return true;
}

// Fraction phi of the last step (t_{n-1}, t_n] that had passed when the gap crossed `threshold`
// (0: contact; the range of the bond), linear in time between the gaps; -1 when both gaps lie
// on the same side (no crossing in this step, e.g. a bond formed on a contact that was already
// there when the run started).
inline double eventFraction(double gapBefore, double gapNow, double threshold)
{
    const double a = gapBefore - threshold, b = gapNow - threshold;
    if ((a > 0.0) == (b > 0.0) || a == b) return -1.0;
    return a / (a - b);
}

// The branch of a pair without a bond.
struct NoBond {
    double operator()(double) const { return 0.0; }
};

// The force of the crossing step (see above); before(s) and after(s) are the two branches of
// the law as functions of the gap, each continued beyond the crossing point.
template <typename Before, typename After>
double crossingForce(double gapBefore, double gapNow, double phi, Before before, After after)
{
    const double perStep = gapNow - gapBefore;                // s(t_n + u dt) = gapNow + u perStep
    const double s1 = gapNow + 0.5 * (phi - 1.5) * perStep;  // u = (-1/2 + (phi - 1)) / 2
    const double s2 = gapNow + 0.5 * (phi - 0.5) * perStep;  // u = ((phi - 1) + 1/2) / 2
    return (phi - 0.5) * before(s1) + (1.5 - phi) * after(s2);
}

} // namespace laws
} // namespace wetgran

#endif
