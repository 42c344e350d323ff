#include "neighlist/fix_neighlist_bonded.h"

#include <mpi.h>
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "atom.h"
#include "error.h"
#include "fix_contact_history.h"
#include "force.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "pair_gran.h"
#include "pair_history_names.h"
#include "run_time_styles.h"

using namespace LAMMPS_NS;
using namespace LAMMPS_NS::FixConst;

namespace {

const char *const kStyle = "neighlist/bonded";

// The bond flags of the cohesion styles whose gap forces need a bond formed at contact, and
// nothing else: a pair with no history gets no force on the gap. Styles that act on pairs apart
// without a bond (sjkr2's range, easo/capillary's bridges) or keep other state on the gap
// (willett/migration's liquid book-keeping) are refused.
const char *const kBondFlags[] = {"willettBridge", "linIrrBond"};

inline bool allZero(const double *values, int n)
{
    for (int k = 0; k < n; ++k)
        if (values[k] != 0.0) return false;
    return true;
}

} // namespace

FixNeighlistBonded::FixNeighlistBonded(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), listed_(0.0), kept_(0.0)
{
    if (narg != 3)
        error->all(FLERR, "fix neighlist/bonded takes no arguments: fix ID all neighlist/bonded");
    if (igroup != 0)
        error->all(FLERR, "fix neighlist/bonded: the group must be all (it cuts the pair style's one list)");
    vector_flag = 1;
    size_vector = 2;
    global_freq = 1;
    extvector = 0;
}

int FixNeighlistBonded::setmask()
{
    return PRE_FORCE;
}

void FixNeighlistBonded::init()
{
    PairGran *pair = force->pair ? dynamic_cast<PairGran *>(force->pair) : 0;
    if (!pair || !pair->get_fix_history())
        error->all(FLERR, "fix neighlist/bonded needs pair_style gran with a contact history "
                          "(cohesion willett/capillary or linear/irreversible)");
    const std::vector<std::string> names = Wetgran::pairHistoryNames(pair->get_fix_history());
    bool bonded = false;
    for (const char *flag : kBondFlags)
        bonded = bonded || std::find(names.begin(), names.end(), flag) != names.end();
    if (!bonded)
        error->all(FLERR, "fix neighlist/bonded: the pair style's cohesion model must be willett/capillary "
                          "or linear/irreversible (bonds formed at contact); with other models pairs apart "
                          "may interact without a bond, so the list must stay as LIGGGHTS builds it");
}

void FixNeighlistBonded::setup_pre_force(int)
{
    trim();
}

void FixNeighlistBonded::pre_force(int)
{
    trim();
}

// After each build (neighbor->ago == 0: the list is cut in place, and between builds LIGGGHTS
// reuses it): keeps a pair if it lies within the dry list's r_i + r_j + skin or if any of its
// history values is set (a bond, its cached constants, a tangential spring). Not the contact
// flag: LIGGGHTS' normal models set it for every pair they see on the gap, so it marks nearly
// every listed pair. A removed pair has an all-zero history, which is what LIGGGHTS restores
// for a pair that was not listed: when it is listed again nothing differs. Neighbour index,
// contact flag and the dnum history values move together. Not neighbor->ncalls to tell a
// build: the integrators reset it after their setup build. A setup without a build (run ...
// pre no) right after a run whose last step built the list cuts it again, at the build's
// positions (nothing has moved since): still safe.
void FixNeighlistBonded::trim()
{
    if (neighbor->ago != 0) return;
    NeighList *list = force->pair->list;
    NeighList *history = list ? list->listgranhistory : 0;
    if (!history)
        error->all(FLERR, "fix neighlist/bonded: the pair style's neighbour list has no contact history");

    double **x = atom->x;
    const double *radius = atom->radius;
    const double skin = neighbor->skin;
    const int dnum = history->dnum;
    long listed = 0, kept = 0;
    for (int ii = 0; ii < list->inum; ++ii) {
        const int i = list->ilist[ii];
        int *const neighbours = list->firstneigh[i];
        int *const flags = history->firstneigh[i];
        double *const values = history->firstdouble[i];
        const int n = list->numneigh[i];
        const double xi = x[i][0], yi = x[i][1], zi = x[i][2], ri = radius[i] + skin;
        int k = 0;
        for (int jj = 0; jj < n; ++jj) {
            const int j = neighbours[jj] & NEIGHMASK;
            const double dx = xi - x[j][0], dy = yi - x[j][1], dz = zi - x[j][2];
            const double reach = ri + radius[j];
            if (dx * dx + dy * dy + dz * dz > reach * reach && allZero(values + jj * dnum, dnum)) continue;
            if (k != jj) {
                neighbours[k] = neighbours[jj];
                flags[k] = flags[jj];
                std::copy(values + jj * dnum, values + (jj + 1) * dnum, values + k * dnum);
            }
            ++k;
        }
        list->numneigh[i] = k;
        listed += n;
        kept += k;
    }
    listed_ = static_cast<double>(listed);
    kept_ = static_cast<double>(kept);
}

double FixNeighlistBonded::compute_vector(int n)
{
    double local[2] = {listed_, kept_}, total[2];
    MPI_Allreduce(local, total, 2, MPI_DOUBLE, MPI_SUM, world);
    return total[n];
}

namespace Wetgran {
void installNeighlistBonded(LAMMPS *lmp)
{
    addFixStyle(lmp, kStyle, &createFix<FixNeighlistBonded>);
}
} // namespace Wetgran
