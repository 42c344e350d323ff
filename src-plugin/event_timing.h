// The law of a bond over a step in which its gap may have crossed a branch point (contact, the
// bond's range): laws/event_correction.h with the separation vector, velocities and radius sum
// that LIGGGHTS hands a cohesion model for a pair or for a particle and a wall.
#ifndef WETGRAN_EVENT_TIMING_H
#define WETGRAN_EVENT_TIMING_H

#include "contact_interface.h"
#include "laws/event_correction.h"

namespace wetgran {

// after(gapNow), or, if the gap crossed `threshold` during the last step, the impulse-exact
// force of that step from the branches before and after the crossing.
template <typename Before, typename After>
inline double lawOverStep(const LIGGGHTS::ContactModels::SurfacesCloseData &data, double gapNow, double threshold,
                          double dt, Before before, After after)
{
    double gapBefore;
    if (!laws::previousGapNear(data.delta, data.v_i, data.v_j, dt, data.radsum, gapNow, threshold, gapBefore))
        return after(gapNow);
    const double phi = laws::eventFraction(gapBefore, gapNow, threshold);
    return phi < 0.0 ? after(gapNow) : laws::crossingForce(gapBefore, gapNow, phi, before, after);
}

// The same for a touching pair (threshold: contact). The surface model has already computed the
// normal relative velocity vn: a contact can have begun in the last step only if its overlap is
// below about |vn| dt (twice that covers the path's curvature), a cheaper test than the one
// above for the many contacts that persist from step to step.
template <typename Before, typename After>
inline double lawOverStepInContact(const LIGGGHTS::ContactModels::SurfacesIntersectData &data, double gapNow,
                                   double dt, Before before, After after)
{
    if (gapNow * gapNow > 4.0 * data.vn * data.vn * dt * dt) return after(gapNow);
    return lawOverStep(data, gapNow, 0.0, dt, before, after);
}

} // namespace wetgran

#endif
