#include "sector/axial_balance.h"

#include <mpi.h>
#include <algorithm>
#include <vector>

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "irregular.h"
#include "lammps.h"
#include "force.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "pair.h"

namespace {
const int BINS = 4096; // resolution of the axial grain histogram
}

bool Wetgran::balanceSlabsAlongZ(LAMMPS_NS::LAMMPS *lmp, FILE *report, const double *weights, bool midRun)
{
    LAMMPS_NS::Comm *comm = lmp->comm;
    LAMMPS_NS::Domain *domain = lmp->domain;
    const int ranks = comm->procgrid[2];
    const double lo = domain->boxlo[2], height = domain->prd[2];
    std::vector<double> counts(BINS, 0.0), total(BINS, 0.0);
    double **x = lmp->atom->x;
    for (int i = 0; i < lmp->atom->nlocal; ++i) {
        const int bin = static_cast<int>((x[i][2] - lo) / height * BINS);
        counts[std::max(0, std::min(BINS - 1, bin))] += weights ? weights[i] : 1.0;
    }
    MPI_Allreduce(&counts[0], &total[0], BINS, MPI_DOUBLE, MPI_SUM, lmp->world);
    double work = 0.0;
    for (int b = 0; b < BINS; ++b) work += total[b];
    const double thinnest = lmp->neighbor->skin / height;
    const LAMMPS_NS::bigint grains = lmp->atom->natoms;
    if (grains < ranks || work <= 0.0 || ranks * thinnest >= 1.0) return false;

    // Ideal cuts at equal work, then no slab thinner than the skin.
    std::vector<double> cut(ranks + 1, 0.0);
    cut[ranks] = 1.0;
    double cumulative = 0.0;
    int next = 1;
    for (int b = 0; b < BINS && next < ranks; ++b) {
        cumulative += total[b];
        while (next < ranks && cumulative >= work * next / ranks) cut[next++] = static_cast<double>(b + 1) / BINS;
    }
    for (; next < ranks; ++next) cut[next] = 1.0;
    for (int k = 1; k < ranks; ++k) cut[k] = std::max(cut[k], cut[k - 1] + thinnest);
    for (int k = ranks - 1; k >= 1; --k) cut[k] = std::min(cut[k], cut[k + 1] - thinnest);

    std::copy(cut.begin(), cut.end(), comm->zsplit);
    comm->uniform = 0;
    domain->set_local_box();
    LAMMPS_NS::Irregular irregular(lmp);
    irregular.migrate_atoms();
    if (midRun) {
        comm->setup();
        lmp->neighbor->setup_bins();
    }
    if (report) {
        fprintf(report, "fix periodic/sector: slabs along z cut at equal %s, first:",
                weights ? "measured work (re-cut as the run goes)" : "grain counts (at run start)");
        for (int k = 1; k < ranks; ++k) fprintf(report, " %g", lo + cut[k] * height);
        fprintf(report, " m\n");
    }
    return true;
}

std::vector<double> Wetgran::grainWork(LAMMPS_NS::LAMMPS *lmp)
{
    std::vector<double> work;
    LAMMPS_NS::Pair *pair = lmp->force->pair;
    LAMMPS_NS::NeighList *list = pair ? pair->list : 0;
    if (!list || !list->ilist) return work;
    const int nlocal = lmp->atom->nlocal;
    double **x = lmp->atom->x;
    const double *radius = lmp->atom->radius;
    work.assign(nlocal, 1.0);
    for (int ii = 0; ii < list->inum; ++ii) {
        const int i = list->ilist[ii];
        if (i >= nlocal) continue;
        const int *jlist = list->firstneigh[i];
        for (int jj = 0; jj < list->numneigh[i]; ++jj) {
            const int j = jlist[jj] & NEIGHMASK;
            const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
            const double touch = radius[i] + radius[j];
            work[i] += dx * dx + dy * dy + dz * dz < touch * touch ? 1.0 : 0.1;
        }
    }
    return work;
}
