#include "neighlist/fix_neighlist_bonded.h"

#include <mpi.h>
#include <algorithm>
#include <cmath>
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
#include "parse_number.h"
#include "update.h"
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
    Fix(lmp, narg, arg), listed_(0.0), kept_(0.0), innerSkin_(0.0), innerSteps_(0.0), touchingFirst_(false),
    innerOf_(0), innerStep_(-1),
    innerPairs_(0.0), innerMade_(0.0)
{
    const char *const usage = "fix ID all neighlist/bonded [inner_skin S [inner_steps N]] [touching_first yes|no]";
    const std::string expected = std::string("fix neighlist/bonded: expected ") + usage;
    bool withSkin = false, withSteps = false;
    for (int k = 3; k < narg; k += 2) {
        const std::string key = arg[k];
        if (k + 1 >= narg) error->all(FLERR, expected.c_str());
        const char *const value = arg[k + 1];
        if (key == "inner_skin" && !withSkin && k == 3) {
            withSkin = true;
            if (!wetgran::parseFiniteNumber(value, innerSkin_) || !(innerSkin_ > 0.0))
                error->all(FLERR, (std::string("fix neighlist/bonded: inner_skin must be a length > 0 and at most "
                                               "the neighbour skin (got '") + value + "')").c_str());
        } else if (key == "inner_steps" && withSkin && !withSteps && k == 5) {
            withSteps = true;
            if (!wetgran::parseFiniteNumber(value, innerSteps_) || !(innerSteps_ >= 0.0) || innerSteps_ > 1e9)
                error->all(FLERR, (std::string("fix neighlist/bonded: inner_steps must be a number of steps from "
                                               "0 to 1e9 (got '") + value + "')").c_str());
        } else if (key == "touching_first" && k + 2 == narg) {
            const std::string choice = value;
            if (choice != "yes" && choice != "no")
                error->all(FLERR, (std::string("fix neighlist/bonded: touching_first must be yes or no (got '")
                                   + value + "')").c_str());
            touchingFirst_ = choice == "yes";
        } else {
            error->all(FLERR, expected.c_str());
        }
    }
    if (igroup != 0)
        error->all(FLERR, "fix neighlist/bonded: the group must be all (it cuts the pair style's one list)");
    vector_flag = 1;
    size_vector = 4;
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
    if (innerSkin_ > neighbor->skin) {
        char message[256];
        std::snprintf(message, sizeof message,
                      "fix neighlist/bonded: inner_skin (%g) must be > 0 and at most the neighbour skin (%g)",
                      innerSkin_, neighbor->skin);
        error->all(FLERR, message);
    }
    innerStep_ = -1;
    innerMade_ = 0.0;
}

void FixNeighlistBonded::setup_pre_force(int)
{
    trim();
    if (innerSkin_ > 0.0) makeInner();
}

void FixNeighlistBonded::pre_force(int)
{
    if (neighbor->ago == 0) {
        trim();
        if (innerSkin_ > 0.0) makeInner();
        return;
    }
    if (innerSkin_ <= 0.0) return;
    if (movedItsShare()) makeInner();
    else innerStep_ = update->ntimestep;
}

const InnerList *FixNeighlistBonded::innerList(const NeighList *list) const
{
    if (innerSkin_ <= 0.0 || list != innerOf_ || innerStep_ != update->ntimestep) return 0;
    return &inner_;
}

// The contact history beside the pair style's list (flags and values per listed pair).
NeighList *FixNeighlistBonded::historyOf(NeighList *list)
{
    NeighList *history = list ? list->listgranhistory : 0;
    if (!history)
        error->all(FLERR, "fix neighlist/bonded: the pair style's neighbour list has no contact history");
    return history;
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
//
// touching_first yes: each grain's pairs in contact at the build first, then the others, each
// kind in LIGGGHTS' order. The pair loop then meets a grain's contacts in one run and its pairs
// on the gap in another, a branch it predicts, where in LIGGGHTS' order the two kinds alternate in
// no pattern (one pair in five is on the gap in the paper's shear). Contacts begin and end
// between builds, so the partition is a build's, not the step's; the forces are the same, a
// grain's sum is of the same terms in another order (doc/fix_neighlist_bonded.md).
void FixNeighlistBonded::trim()
{
    if (neighbor->ago != 0) return;
    NeighList *list = force->pair->list;
    NeighList *history = historyOf(list);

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
        // Pair jj's neighbour index, contact flag and history values into place k (k <= jj).
        const auto place = [&](int k, int neighbour, int flag, const double *from) {
            neighbours[k] = neighbour;
            flags[k] = flag;
            std::copy(from, from + dnum, values + k * dnum);
        };
        laterNeighbours_.clear();
        laterFlags_.clear();
        laterValues_.clear();
        int k = 0;
        for (int jj = 0; jj < n; ++jj) {
            const int j = neighbours[jj] & NEIGHMASK;
            const double dx = xi - x[j][0], dy = yi - x[j][1], dz = zi - x[j][2];
            const double rsq = dx * dx + dy * dy + dz * dz;
            const double reach = ri + radius[j], radsum = radius[i] + radius[j];
            const double *const pairValues = values + jj * dnum;
            if (rsq > reach * reach && allZero(pairValues, dnum)) continue;
            if (touchingFirst_ && !(rsq < radsum * radsum)) {  // after the grain's contacts
                laterNeighbours_.push_back(neighbours[jj]);
                laterFlags_.push_back(flags[jj]);
                laterValues_.insert(laterValues_.end(), pairValues, pairValues + dnum);
                continue;
            }
            if (k != jj) place(k, neighbours[jj], flags[jj], pairValues);
            ++k;
        }
        for (size_t m = 0; m < laterNeighbours_.size(); ++m, ++k)
            place(k, laterNeighbours_[m], laterFlags_[m], laterValues_.data() + m * dnum);
        list->numneigh[i] = k;
        listed += n;
        kept += k;
    }
    listed_ = static_cast<double>(listed);
    kept_ = static_cast<double>(kept);
}

// The inner list: the cut of trim() with inner_skin for a skin, as places in LIGGGHTS' list (which
// keeps its pairs). A pair of it left out has no history and lies beyond r_i + r_j + b_i + b_j,
// or lies beyond (r_i + r_j) * contactDistanceFactor + b_i + b_j (b: each grain's share of the
// skin, S/2 without inner_steps): until a grain has moved its b it can neither touch nor come
// within the contact distance, so the pair loop would do nothing to it but set the contact flag
// of a pair without history on the gap, which no force reads (trim()).
void FixNeighlistBonded::makeInner()
{
    NeighList *list = force->pair->list;
    NeighList *history = historyOf(list);
    double **x = atom->x;
    const double *radius = atom->radius;
    const double factor = neighbor->contactDistanceFactor;
    const int dnum = history->dnum;
    const int nlocal = atom->nlocal;
    const int nall = nlocal + atom->nghost;
    setShares(nall);
    const double *const share = &innerShare_[0];
    inner_.start.assign(nlocal, 0);
    inner_.count.assign(nlocal, 0);
    inner_.places.clear();
    for (int ii = 0; ii < list->inum; ++ii) {
        const int i = list->ilist[ii];
        const int *const neighbours = list->firstneigh[i];
        const double *const values = history->firstdouble[i];
        const double xi = x[i][0], yi = x[i][1], zi = x[i][2], ri = radius[i], bi = share[i];
        inner_.start[i] = static_cast<int>(inner_.places.size());
        for (int jj = 0; jj < list->numneigh[i]; ++jj) {
            const int j = neighbours[jj] & NEIGHMASK;
            const double dx = xi - x[j][0], dy = yi - x[j][1], dz = zi - x[j][2];
            const double radsum = ri + radius[j], margin = bi + share[j];
            const double reach = allZero(values + jj * dnum, dnum) ? radsum + margin : radsum * factor + margin;
            if (dx * dx + dy * dy + dz * dz < reach * reach) inner_.places.push_back(jj);
        }
        inner_.count[i] = static_cast<int>(inner_.places.size()) - inner_.start[i];
    }
    innerX_.resize(3 * static_cast<size_t>(nall));
    for (int i = 0; i < nall; ++i)
        for (int k = 0; k < 3; ++k) innerX_[3 * i + k] = x[i][k];
    innerOf_ = list;
    innerStep_ = update->ntimestep;
    innerPairs_ = static_cast<double>(inner_.places.size());
    innerMade_ += 1.0;
}

namespace {
// Whether grain i at row(i), of n, is farther than sqrt(trigger[i]) from x0[3 i ...].
template <typename Row>
bool anyMoved(int n, Row row, const double *x0, const double *trigger)
{
    int moved = 0;
    for (int i = 0; i < n; ++i) {
        const double *const xi = row(i);
        const double dx = xi[0] - x0[3 * i], dy = xi[1] - x0[3 * i + 1], dz = xi[2] - x0[3 * i + 2];
        moved |= dx * dx + dy * dy + dz * dz > trigger[i];
    }
    return moved != 0;
}
} // namespace

// Whether a grain of this rank's, owned or ghost, has moved its share of the inner skin since
// the inner list was made (setShares). Each rank decides for its own list, without a collective
// call (one more per step would make the ranks wait for each other once more per step). Between
// LIGGGHTS' rebuilds the ghosts keep their places in the arrays.
bool FixNeighlistBonded::movedItsShare() const
{
    const int nall = atom->nlocal + atom->nghost;
    if (static_cast<int>(innerX_.size()) != 3 * nall) return true;
    if (nall == 0) return false;
    double **x = atom->x;
    // LAMMPS keeps x in one block (Memory::create: rows are pointers into it); read so, the loop
    // has no dependent load per grain (study 41 in doc/performance.md).
    if (x[nall - 1] == x[0] + 3 * static_cast<long>(nall - 1)) {
        const double *const xs = x[0];
        return anyMoved(nall, [xs](int i) { return xs + 3 * i; }, &innerX_[0], &innerTrigger_[0]);
    }
    return anyMoved(nall, [x](int i) { return x[i]; }, &innerX_[0], &innerTrigger_[0]);
}

// Each grain's share of the inner skin, b: a pair is kept in the inner list within a gap of
// b_i + b_j (beyond contact, or beyond the contact distance for a bonded pair), and the list is
// made anew once a grain has moved its b (a millionth short, so that rounding cannot let a pair
// close by b_i + b_j). Without inner_steps every b is S/2. With inner_steps N, a grain gets what
// it would travel in N steps at its present speed, if that is more (at most half the
// neighbour skin, where LIGGGHTS' own rebuild takes over): the few fastest grains of a shear
// cell no longer set how often the list is made for all the others, so S can be thin. Any b
// keeps the trajectory: only how many pairs are walked and how often the list is made depend
// on it.
void FixNeighlistBonded::setShares(int nall)
{
    innerShare_.resize(nall);
    innerTrigger_.resize(nall);
    const double half = 0.5 * innerSkin_, cap = std::max(half, 0.5 * neighbor->skin);
    const double travel = innerSteps_ * update->dt;
    double **v = atom->v;
    for (int i = 0; i < nall; ++i) {
        double b = half;
        if (travel > 0.0) {
            const double speed = std::sqrt(v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2]);
            b = std::min(cap, std::max(half, speed * travel));
        }
        innerShare_[i] = b;
        const double shy = b * (1.0 - 1e-6);
        innerTrigger_[i] = shy * shy;
    }
}

double FixNeighlistBonded::compute_vector(int n)
{
    double local[4] = {listed_, kept_, innerPairs_, innerMade_}, total[4];
    MPI_Allreduce(local, total, 4, MPI_DOUBLE, MPI_SUM, world);
    return total[n];
}

namespace Wetgran {
void installNeighlistBonded(LAMMPS *lmp)
{
    addFixStyle(lmp, kStyle, &createFix<FixNeighlistBonded>);
}
} // namespace Wetgran
