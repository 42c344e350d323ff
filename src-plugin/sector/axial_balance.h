// Static load balance for a decomposition along z only (processor grid 1 x 1 x N), which is what
// fix periodic/sector supports: equal slabs of a tall box leave ranks empty (a settled bed fills
// its lower part), so the slabs are cut at equal grain counts. LIGGGHTS-PUBLIC 3.8 has no
// `balance` command; this sets Comm's split fractions and moves the grains with Irregular, as
// LAMMPS' balance does.
#ifndef WETGRAN_SECTOR_AXIAL_BALANCE_H
#define WETGRAN_SECTOR_AXIAL_BALANCE_H

#include <cstdio>

namespace LAMMPS_NS { class LAMMPS; }

namespace Wetgran {
// Collective. No slab is made thinner than the neighbour skin (LIGGGHTS moves a grain by one
// rank per re-neighbouring, and a grain moves at most half the skin in between). `report`:
// where to print the cuts (null: nowhere). Returns false when it left the slabs as they were
// (fewer grains than ranks, or a box too low for slabs of the skin's thickness).
bool balanceSlabsAlongZ(LAMMPS_NS::LAMMPS *lmp, FILE *report);
}

#endif
