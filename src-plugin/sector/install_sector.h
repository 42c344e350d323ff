// Gives a freshly built LAMMPS object the sector-capable Domain and Comm and the fix style
// periodic/sector. Must run before any input is read: the box, the processor grid and every
// command see only the replacements (Pointers hold references to lmp->domain and lmp->comm).
#ifndef WETGRAN_INSTALL_SECTOR_H
#define WETGRAN_INSTALL_SECTOR_H

namespace LAMMPS_NS { class LAMMPS; }

namespace Wetgran {
void installSector(LAMMPS_NS::LAMMPS *lmp);
}

#endif
