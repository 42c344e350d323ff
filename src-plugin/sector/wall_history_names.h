// Names of the contact-history values of a granular wall fix, in storage order.
//
// fix wall/gran counts its history values but, unlike the pair style, does not keep their names.
// They are recovered here by building, once, the same generic contact model that LIGGGHTS builds
// for the wall (same submodels, found with the wall's contact_match) with a recorder in place of
// the wall, so that the sector knows which values are 3-vectors.
#ifndef WETGRAN_SECTOR_WALL_HISTORY_NAMES_H
#define WETGRAN_SECTOR_WALL_HISTORY_NAMES_H

#include <string>
#include <vector>

namespace LAMMPS_NS { class LAMMPS; class FixWallGran; }

namespace Wetgran {
std::vector<std::string> wallHistoryNames(LAMMPS_NS::LAMMPS *lmp, LAMMPS_NS::FixWallGran *wall);
}

#endif
