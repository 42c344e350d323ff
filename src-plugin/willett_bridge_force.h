// The normal force of a live Willett bridge over one step, shared by cohesion willett/capillary
// and willett/migration: touching (-f_max), or on the gap (eq. 7) until the rupture distance.
// With the event correction (laws/event_correction.h) a step in which the gap crossed contact
// or s_crit applies the impulse of the change of branch at the interpolated time.
#ifndef WETGRAN_WILLETT_BRIDGE_FORCE_H
#define WETGRAN_WILLETT_BRIDGE_FORCE_H

#include "contact_interface.h"
#include "event_timing.h"
#include "laws/willett.h"

namespace wetgran {

// Touching. formedNow: the bridge formed in this step (from no bond to -f_max at contact).
inline double willettTouchingForce(const LIGGGHTS::ContactModels::SurfacesIntersectData &sidata,
                                   const laws::WillettBridge &bridge, bool formedNow,
                                   bool eventCorrection, double dt)
{
    if (!eventCorrection) return -bridge.fmax;
    const laws::WillettTouching touching = {bridge.fmax};
    const double gap = sidata.r - sidata.radsum;
    if (formedNow) return lawOverStepInContact(sidata, gap, dt, laws::NoBond(), touching);
    const laws::WillettOnGap onGap = {bridge};
    return lawOverStepInContact(sidata, gap, dt, onGap, touching);
}

// On the gap s > 0. Sets `ruptured` when s > s_crit (the caller clears the bridge); the force
// is then zero, or, with the event correction, the impulse of the part of the step before.
inline double willettGapForce(const LIGGGHTS::ContactModels::SurfacesCloseData &scdata,
                              const laws::WillettBridge &bridge, double s, bool eventCorrection,
                              double dt, bool &ruptured)
{
    const laws::WillettOnGap onGap = {bridge};
    ruptured = s > bridge.sCrit;
    if (ruptured) return eventCorrection ? lawOverStep(scdata, s, bridge.sCrit, dt, onGap, laws::NoBond()) : 0.0;
    const laws::WillettTouching touching = {bridge.fmax};
    return eventCorrection ? lawOverStep(scdata, s, 0.0, dt, touching, onGap) : laws::willettForce(bridge, s);
}

} // namespace wetgran

#endif
