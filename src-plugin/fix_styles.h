// Adds a fix style to a LAMMPS object at run time: the packaged LIGGGHTS fills its fix styles
// from a compiled-in list, and this package cannot rebuild it.
#ifndef WETGRAN_FIX_STYLES_H
#define WETGRAN_FIX_STYLES_H

namespace LAMMPS_NS {
class LAMMPS;
class Fix;
}

namespace Wetgran {
typedef LAMMPS_NS::Fix *(*FixCreator)(LAMMPS_NS::LAMMPS *, int, char **);
void addFixStyle(LAMMPS_NS::LAMMPS *lmp, const char *style, FixCreator create);
}

#endif
