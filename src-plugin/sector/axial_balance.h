// Static load balance for a decomposition along z only (processor grid 1 x 1 x N), which is what
// fix periodic/sector supports: equal slabs of a tall box leave ranks empty (a settled bed fills
// its lower part), so the slabs are cut at equal grain counts. LIGGGHTS-PUBLIC 3.8 has no
// `balance` command; this sets Comm's split fractions and moves the grains with Irregular, as
// LAMMPS' balance does.
#ifndef WETGRAN_SECTOR_AXIAL_BALANCE_H
#define WETGRAN_SECTOR_AXIAL_BALANCE_H

#include <cstdio>
#include <vector>

namespace LAMMPS_NS { class LAMMPS; }

namespace Wetgran {
// Collective. Cuts the slabs at equal sums of the owned grains' `weights` (null: one each, i.e.
// equal grain counts). No slab is made thinner than the neighbour skin (LIGGGHTS moves a grain by
// one rank per re-neighbouring, and a grain moves at most half the skin in between). `report`:
// where to print the cuts (null: nowhere). Returns false when it left the slabs as they were
// (fewer grains than ranks, or a box too low for slabs of the skin's thickness).
// Between runs (setup_pre_exchange) LIGGGHTS' run setup then sets up communication and neighbour
// bins for the new slabs; during a run (`midRun`, from pre_exchange) this does it, as a change of
// the box would (Verlet: comm->setup(), neighbor->setup_bins()), so that the re-neighbouring that
// follows bins every grain of the new slab.
bool balanceSlabsAlongZ(LAMMPS_NS::LAMMPS *lmp, FILE *report, const double *weights = 0, bool midRun = false);

// The work of each owned grain in the pair style's current neighbour list, in units of one
// contact: 1 for the grain itself (integration, fixes, communication), 1 for each pair in
// contact, 0.1 for each listed pair out of contact (a distance test). Grains at the bottom of a
// bed carry more contacts than grains near its surface, so equal counts leave the lower slab
// the slowest. Empty when the pair style has no list yet (before the first run).
std::vector<double> grainWork(LAMMPS_NS::LAMMPS *lmp);
}

#endif
