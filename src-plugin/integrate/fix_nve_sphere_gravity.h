// fix nve/sphere/gravity: LIGGGHTS' nve/sphere and gravity in one fix, the gravity added to each
// grain's force in the same sweep over the grains as the second half-step of the velocities.
//
//   fix ID group nve/sphere/gravity MAGNITUDE vector X Y Z
//
// The same as `fix ID group nve/sphere` with `fix ID2 group gravity MAGNITUDE vector X Y Z`
// defined after every other fix that adds forces (the mesh walls): the same operations in the
// same order, so the same trajectory to the last bit (tests/decks/test_nve_sphere_gravity.py).
// LIGGGHTS' gravity sweeps all grains once more every step, after the forces (about 2.5% of the
// paper quarter's dry shear stage, doc/performance.md study 8g); here it costs what adding three
// products to forces the integrator has just loaded costs.
// Not supported (refused): variable gravity, rRESPA, multisphere bodies, fix relax; gravity's
// potential energy (thermo_modify energy) is not computed.
// See doc/fix_nve_sphere_gravity.md.
#ifndef WETGRAN_FIX_NVE_SPHERE_GRAVITY_H
#define WETGRAN_FIX_NVE_SPHERE_GRAVITY_H

#include "fix_nve_sphere.h"

namespace LAMMPS_NS {

class FixNVESphereGravity : public FixNVESphere {
public:
    FixNVESphereGravity(class LAMMPS *lmp, int narg, char **arg);

    virtual void init();
    virtual void setup(int);
    virtual void final_integrate();

private:
    void addGravity();

    double acc_[3];  // magnitude times the unit direction, as fix gravity computes it
};

} // namespace LAMMPS_NS

namespace Wetgran {
void installNveSphereGravity(LAMMPS_NS::LAMMPS *lmp);
}

#endif
