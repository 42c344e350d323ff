// Adds fix and compute styles to a LAMMPS object at run time: the packaged LIGGGHTS fills its
// style maps from compiled-in lists, and this package cannot rebuild it.
#ifndef WETGRAN_RUN_TIME_STYLES_H
#define WETGRAN_RUN_TIME_STYLES_H

namespace LAMMPS_NS {
class LAMMPS;
class Fix;
class Compute;
}

namespace Wetgran {
typedef LAMMPS_NS::Fix *(*FixCreator)(LAMMPS_NS::LAMMPS *, int, char **);
typedef LAMMPS_NS::Compute *(*ComputeCreator)(LAMMPS_NS::LAMMPS *, int, int, char **);
void addFixStyle(LAMMPS_NS::LAMMPS *lmp, const char *style, FixCreator create);
void addComputeStyle(LAMMPS_NS::LAMMPS *lmp, const char *style, ComputeCreator create);

// The creators that the style maps hold, for a fix or compute class of this package:
// addFixStyle(lmp, "style", &createFix<FixClass>).
template <class T>
LAMMPS_NS::Fix *createFix(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg)
{
    return new T(lmp, narg, arg);
}
template <class T>
LAMMPS_NS::Compute *createCompute(LAMMPS_NS::LAMMPS *lmp, int iarg, int narg, char **arg)
{
    return new T(lmp, iarg, narg, arg);
}
}

#endif
