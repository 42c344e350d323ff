// Adds a force along the contact normal to both grains of a pair, or to the grain at a wall
// (scaled by LIGGGHTS' area_ratio, as its own cohesion models do): positive fn pushes apart.
#ifndef WETGRAN_NORMAL_FORCE_H
#define WETGRAN_NORMAL_FORCE_H

#include "contact_interface.h"

namespace wetgran {

inline void addNormalForce(double fn, const double *en, bool isWall, double areaRatio,
                           LIGGGHTS::ContactModels::ForceData &i_forces,
                           LIGGGHTS::ContactModels::ForceData &j_forces)
{
    if (isWall) fn *= areaRatio;
    const double fx = fn * en[0], fy = fn * en[1], fz = fn * en[2];
    i_forces.delta_F[0] += fx;
    i_forces.delta_F[1] += fy;
    i_forces.delta_F[2] += fz;
    if (isWall) return;
    j_forces.delta_F[0] -= fx;
    j_forces.delta_F[1] -= fy;
    j_forces.delta_F[2] -= fz;
}

} // namespace wetgran

#endif
