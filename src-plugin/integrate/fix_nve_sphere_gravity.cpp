#include "integrate/fix_nve_sphere_gravity.h"

#include <cmath>
#include <cstring>
#include <string>

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "modify.h"
#include "parse_number.h"
#include "run_time_styles.h"
#include "update.h"

using namespace LAMMPS_NS;

namespace {

const char *const kStyle = "nve/sphere/gravity";
const char *const kUsage = "fix ID group nve/sphere/gravity MAGNITUDE vector X Y Z";

// nve/sphere's own arguments (the fix's ID, group and style): its keywords are not offered.
const int kNveArgs = 3;

} // namespace

FixNVESphereGravity::FixNVESphereGravity(LAMMPS *lmp, int narg, char **arg) :
    FixNVESphere(lmp, kNveArgs, arg)
{
    if (narg != 8 || std::strcmp(arg[4], "vector") != 0)
        error->all(FLERR, (std::string("fix nve/sphere/gravity: expected ") + kUsage).c_str());
    double magnitude, direction[3];
    if (!wetgran::parseFiniteNumber(arg[3], magnitude))
        error->all(FLERR, (std::string("fix nve/sphere/gravity: MAGNITUDE (the gravitational "
                                       "acceleration) must be a finite number (got ") + arg[3] + ")").c_str());
    for (int k = 0; k < 3; ++k)
        if (!wetgran::parseFiniteNumber(arg[5 + k], direction[k]))
            error->all(FLERR, (std::string("fix nve/sphere/gravity: the direction vector's components "
                                           "must be finite numbers (got ") + arg[5 + k] + ")").c_str());
    // As fix gravity's vector style (set_acceleration): the direction normalized, then scaled.
    const bool flat = domain->dimension == 2;
    const double length = flat ? std::sqrt(direction[0] * direction[0] + direction[1] * direction[1])
                               : std::sqrt(direction[0] * direction[0] + direction[1] * direction[1] +
                                           direction[2] * direction[2]);
    if (length == 0.0)
        error->all(FLERR, "fix nve/sphere/gravity: the direction vector X Y Z must not be zero"
                          " (in 2d: X Y)");
    acc_[0] = magnitude * (direction[0] / length);
    acc_[1] = magnitude * (direction[1] / length);
    acc_[2] = flat ? magnitude * 0.0 : magnitude * (direction[2] / length);
}

void FixNVESphereGravity::init()
{
    FixNVESphere::init();
    if (std::strstr(update->integrate_style, "respa"))
        error->all(FLERR, "fix nve/sphere/gravity does not support run_style respa "
                          "(use fix nve/sphere and fix gravity)");
    if (modify->n_fixes_style("multisphere") > 0 || modify->n_fixes_style("relax") > 0)
        error->all(FLERR, "fix nve/sphere/gravity does not support fix multisphere or fix relax "
                          "(use fix nve/sphere and fix gravity)");
}

// Fix gravity adds its force in setup too, after the forces of the setup and of the fixes
// defined before it: so does this fix (every fix's setup runs, in the order of definition).
void FixNVESphereGravity::setup(int)
{
    addGravity();
}

void FixNVESphereGravity::addGravity()
{
    double **f = atom->f;
    const double *rmass = atom->rmass;
    const int *mask = atom->mask;
    const int nlocal = igroup == atom->firstgroup ? atom->nfirst : atom->nlocal;
    for (int i = 0; i < nlocal; i++)
        if (mask[i] & groupbit) {
            const double massone = rmass[i];
            f[i][0] += massone * acc_[0];
            f[i][1] += massone * acc_[1];
            f[i][2] += massone * acc_[2];
        }
}

// fix gravity's post_force and nve/sphere's final_integrate in one sweep: every operation of
// both, in their order (gravity runs after all other post_force fixes when defined last).
void FixNVESphereGravity::final_integrate()
{
    double **v = atom->v;
    double **f = atom->f;
    double **omega = atom->omega;
    double **torque = atom->torque;
    const double *rmass = atom->rmass;
    const double *radius = atom->radius;
    const int *mask = atom->mask;
    const int nlocal = igroup == atom->firstgroup ? atom->nfirst : atom->nlocal;
    const double dtfrotate = domain->dimension == 2 ? dtf / 0.5 : dtf / 0.4;  // nve/sphere's INERTIA
    const double ax = acc_[0], ay = acc_[1], az = acc_[2];

    for (int i = 0; i < nlocal; i++)
        if (mask[i] & groupbit) {
            const double massone = rmass[i];
            f[i][0] += massone * ax;
            f[i][1] += massone * ay;
            f[i][2] += massone * az;
            const double dtfm = dtf / (rmass[i] * onePlusCAddRhoFluid_);
            v[i][0] += dtfm * f[i][0];
            v[i][1] += dtfm * f[i][1];
            v[i][2] += dtfm * f[i][2];
            const double dtirotate = dtfrotate / (radius[i] * radius[i] * rmass[i]);
            omega[i][0] += dtirotate * torque[i][0];
            omega[i][1] += dtirotate * torque[i][1];
            omega[i][2] += dtirotate * torque[i][2];
        }
}

namespace Wetgran {
void installNveSphereGravity(LAMMPS *lmp)
{
    addFixStyle(lmp, kStyle, &createFix<FixNVESphereGravity>);
}
} // namespace Wetgran
