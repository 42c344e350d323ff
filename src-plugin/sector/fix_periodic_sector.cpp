#include "sector/fix_periodic_sector.h"

#include <mpi.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_contact_history.h"
#include "fix_move.h"
#include "group.h"
#include "fix_property_atom.h"
#include "fix_wall_gran.h"
#include "force.h"
#include "modify.h"
#include "neighbor.h"
#include "pair_gran.h"
#include "pair_history_names.h"
#include "sector/axial_balance.h"
#include "sector/comm_sector.h"
#include "sector/domain_sector.h"
#include "sector/history_layout.h"
#include "sector/library_access.h"
#include "sector/wall_history_names.h"
#include "timer.h"
#include "update.h"

using namespace LAMMPS_NS;

// Non-public members read here (sector/library_access.h): fix move's style, axis and reference
// positions (grains that fix move rotates must keep rotating after they were mapped across the
// seam). The names of the pair history values (to tell vectors from scalars) come from
// pair_history_names.h.
namespace Wetgran {
namespace LibraryAccess {
typedef double Vector3[3];
WETGRAN_MEMBER_TAG(MoveStyle, FixMove, int, mstyle)
WETGRAN_MEMBER_TAG(MovePoint, FixMove, Vector3, point)
WETGRAN_MEMBER_TAG(MoveAxis, FixMove, Vector3, runit)
WETGRAN_MEMBER_TAG(MoveVx, FixMove, double, vx)
WETGRAN_MEMBER_TAG(MoveVy, FixMove, double, vy)
WETGRAN_MEMBER_TAG(MoveVz, FixMove, double, vz)
WETGRAN_MEMBER_TAG(MoveOriginal, FixMove, double **, xoriginal)
} // namespace LibraryAccess
} // namespace Wetgran

namespace {

namespace Access = Wetgran::LibraryAccess;
const int RESTART_VALUES = 5;      // cx, cy, start, angle, inner
const int MOVE_LINEAR = 0;         // fix move's styles (enum in fix_move.cpp)
const int MOVE_ROTATE = 2;

} // namespace

FixPeriodicSector::FixPeriodicSector(LAMMPS *lmp, int narg, char **arg)
    : Fix(lmp, narg, arg), geometry_(0), mapHistory_(true), zbalance_(true), zbalanceWork_(false), warned_(false), balanceReported_(false), workReported_(false), nextBalance_(0), measuring_(false), crossings_(0.0), pairHistory_(0)
{
    if (igroup != 0)
        error->all(FLERR, "fix periodic/sector: the group must be 'all' (the seam applies to every grain)");
    DomainSector *sectorDomain = dynamic_cast<DomainSector *>(domain);
    CommSector *sectorComm = dynamic_cast<CommSector *>(comm);
    if (!sectorDomain || !sectorComm)
        error->all(FLERR, "fix periodic/sector needs this package's liggghts executable "
                          "(build/liggghts), and no 'clear' command before it");
    if (sectorDomain->sector())
        error->all(FLERR, "fix periodic/sector: only one sector can be defined");

    scalar_flag = 1;
    global_freq = 1;
    extscalar = 1;
    restart_global = 1;

    parse(narg - 3, &arg[3]);
    sectorDomain->attach(this);
}

FixPeriodicSector::~FixPeriodicSector()
{
    // Only the domain: LIGGGHTS deletes comm before the fixes, the domain after them.
    DomainSector *sectorDomain = dynamic_cast<DomainSector *>(domain);
    if (sectorDomain) sectorDomain->detach(this);
    delete geometry_;
}

void FixPeriodicSector::parse(int narg, char **arg)
{
    double cx = 0.0, cy = 0.0, start = 0.0, angle = 0.0, rInner = 0.0;
    bool haveCenter = false, haveStart = false, haveAngle = false, haveInner = false;
    int iarg = 0;
    while (iarg < narg) {
        const char *key = arg[iarg];
        const int remaining = narg - iarg - 1;
        if (strcmp(key, "axis") == 0 && remaining >= 1) {
            if (strcmp(arg[iarg + 1], "z") != 0)
                error->all(FLERR, "fix periodic/sector: axis must be z (the sector turns about an axis parallel to z)");
            iarg += 2;
        } else if (strcmp(key, "center") == 0 && remaining >= 2) {
            cx = force->numeric(FLERR, arg[iarg + 1]);
            cy = force->numeric(FLERR, arg[iarg + 2]);
            haveCenter = true;
            iarg += 3;
        } else if (strcmp(key, "start") == 0 && remaining >= 1) {
            start = force->numeric(FLERR, arg[iarg + 1]);
            haveStart = true;
            iarg += 2;
        } else if (strcmp(key, "angle") == 0 && remaining >= 1) {
            angle = force->numeric(FLERR, arg[iarg + 1]);
            haveAngle = true;
            iarg += 2;
        } else if (strcmp(key, "inner") == 0 && remaining >= 1) {
            rInner = force->numeric(FLERR, arg[iarg + 1]);
            haveInner = true;
            iarg += 2;
        } else if (strcmp(key, "zbalance") == 0 && remaining >= 1) {
            zbalanceWork_ = strcmp(arg[iarg + 1], "work") == 0;
            zbalance_ = zbalanceWork_ || yesNo(key, arg[iarg + 1], "yes, no or work");
            iarg += 2;
        } else if (strcmp(key, "map_history") == 0 && remaining >= 1) {
            mapHistory_ = yesNo(key, arg[iarg + 1]);
            iarg += 2;
        } else {
            char msg[256];
            snprintf(msg, sizeof(msg), "fix periodic/sector: unknown keyword or missing value at '%s' "
                     "(expected axis z, center cx cy, start A, angle B, inner R, zbalance yes|no|work, map_history yes|no)", key);
            error->all(FLERR, msg);
        }
    }
    const int given = haveCenter + haveStart + haveAngle + haveInner;
    if (given == 0) return; // geometry comes from a restart file (restart())
    if (given < 4) {
        char msg[256];
        snprintf(msg, sizeof(msg), "fix periodic/sector: missing %s (center, start, angle and inner are all required)",
                 !haveCenter ? "center" : !haveStart ? "start" : !haveAngle ? "angle" : "inner");
        error->all(FLERR, msg);
    }
    setGeometry(cx, cy, start, angle, rInner);
}

bool FixPeriodicSector::yesNo(const char *key, const char *value, const char *allowed)
{
    if (strcmp(value, "yes") == 0) return true;
    if (strcmp(value, "no") == 0) return false;
    char msg[160];
    snprintf(msg, sizeof(msg), "fix periodic/sector: %s must be %s (got '%s')", key, allowed, value);
    error->all(FLERR, msg);
    return false;
}

void FixPeriodicSector::setGeometry(double cx, double cy, double start, double angle, double rInner)
{
    char msg[256];
    if (!(angle > 0.0 && angle <= 180.0)) {
        snprintf(msg, sizeof(msg), "fix periodic/sector: angle = %g deg is outside (0, 180]", angle);
        error->all(FLERR, msg);
    }
    if (!(rInner > 0.0) || !std::isfinite(rInner)) {
        snprintf(msg, sizeof(msg), "fix periodic/sector: inner = %g m must be > 0 (the grains must stay off the axis)", rInner);
        error->all(FLERR, msg);
    }
    if (!std::isfinite(cx) || !std::isfinite(cy) || !std::isfinite(start))
        error->all(FLERR, "fix periodic/sector: center and start must be finite numbers");
    delete geometry_;
    geometry_ = new Wetgran::SectorGeometry(cx, cy, start, angle, rInner);
}

int FixPeriodicSector::setmask()
{
    return FixConst::PRE_EXCHANGE;
}

void FixPeriodicSector::init()
{
    checkSetup();
    collectHistoryLayouts();
    collectPrescribedMotions();
}

void FixPeriodicSector::setup_pre_exchange()
{
    if (!zbalance_ || comm->procgrid[2] < 2) return;
    if (Wetgran::balanceSlabsAlongZ(lmp, comm->me == 0 && !balanceReported_ ? screen : 0)) balanceReported_ = true;
    measuring_ = false;  // LIGGGHTS resets its timers after the setup: measure from the first step on
}

// `zbalance work`: equal grain counts are only a start: the work per grain grows with depth and
// with sliding (the bottom of the shear band), and the lowest slab also holds the bottom walls.
// Not the default: measured +5% and +8% in the demo quarter, -12% in the paper quarter, whose
// start-up transient the first interval measures (doc/periodic_sector.md). So each rank
// measures its own work over an interval: its pair and neighbour-list time, which hold no
// waiting, plus, per grain, the least time any rank spent outside them and outside
// communication and output (the fixes: walls, integration; a rank that waits for another in a
// fix's collective shows more there, so the least is the work). That work is spread over the
// rank's grains in proportion to their contacts and listed pairs (grainWork), and the slabs are
// cut again at equal sums: first after kFirstInterval steps, then every kInterval steps, at a
// re-neighbouring.
void FixPeriodicSector::pre_exchange()
{
    static const bigint kFirstInterval = 2000, kInterval = 10000;
    if (!zbalanceWork_ || comm->procgrid[2] < 2) return;
    const double *clock = timer->array;
    if (!measuring_) {
        startMeasuring();
        measuring_ = true;
        nextBalance_ = update->ntimestep + kFirstInterval;
        return;
    }
    if (update->ntimestep < nextBalance_) return;
    const double wall = MPI_Wtime() - clock0_[0];
    const double computed = clock[TIME_PAIR] - clock0_[1] + clock[TIME_NEIGHBOR] - clock0_[2];
    const double rest = wall - computed - (clock[TIME_COMM] - clock0_[3]) - (clock[TIME_OUTPUT] - clock0_[4]);
    double restPerGrain = atom->nlocal > 0 ? std::max(0.0, rest) / atom->nlocal : 1e300, least = 0.0;
    MPI_Allreduce(&restPerGrain, &least, 1, MPI_DOUBLE, MPI_MIN, world);
    if (least > 1e299) least = 0.0;
    const double busy = computed + least * atom->nlocal;

    std::vector<double> work = Wetgran::grainWork(lmp);
    work.resize(atom->nlocal, 1.0);
    double local = 0.0;
    for (double w : work) local += w;
    for (double &w : work) w *= local > 0.0 ? busy / local : 0.0;
    if (Wetgran::balanceSlabsAlongZ(lmp, comm->me == 0 && !workReported_ ? screen : 0, work.data(), true))
        workReported_ = true;
    startMeasuring();
    nextBalance_ = update->ntimestep + kInterval;
}

void FixPeriodicSector::startMeasuring()
{
    const double *clock = timer->array;
    clock0_[0] = MPI_Wtime();
    clock0_[1] = clock[TIME_PAIR];
    clock0_[2] = clock[TIME_NEIGHBOR];
    clock0_[3] = clock[TIME_COMM];
    clock0_[4] = clock[TIME_OUTPUT];
}

void FixPeriodicSector::collectPrescribedMotions()
{
    char msg[512];
    rotatingGroups_.clear();
    for (int k = 0; k < modify->nfix; ++k) {
        if (strcmp(modify->fix[k]->style, "move") != 0) continue;
        FixMove *move = static_cast<FixMove *>(modify->fix[k]);
        const int style = move->*member(Access::MoveStyle());
        if (style == MOVE_LINEAR && move->*member(Access::MoveVx()) == 0.0 &&
            move->*member(Access::MoveVy()) == 0.0 && move->*member(Access::MoveVz()) == 0.0)
            continue; // held in place: never crosses the seam
        const double *point = move->*member(Access::MovePoint());
        const double *axis = move->*member(Access::MoveAxis());
        const bool aboutTheAxis = style == MOVE_ROTATE && std::fabs(axis[0]) < 1e-12 && std::fabs(axis[1]) < 1e-12 &&
                                  std::fabs(point[0] - geometry_->cx()) < 1e-12 * (1.0 + std::fabs(geometry_->cx())) &&
                                  std::fabs(point[1] - geometry_->cy()) < 1e-12 * (1.0 + std::fabs(geometry_->cy()));
        if (!aboutTheAxis) {
            snprintf(msg, sizeof(msg), "fix periodic/sector: fix move %s is not supported: only 'rotate' about the "
                     "sector's axis and 'linear 0 0 0' keep their grains consistent across the seam", move->id);
            error->all(FLERR, msg);
        }
        RotatingGroup rotating;
        rotating.fix = move;
        rotating.groupbit = group->bitmask[move->igroup];
        rotatingGroups_.push_back(rotating);
    }
}

void FixPeriodicSector::checkSetup()
{
    char msg[256];
    if (!geometry_)
        error->all(FLERR, "fix periodic/sector: no sector given (center, start, angle, inner), "
                          "and none was read from a restart file");
    if (domain->xperiodic || domain->yperiodic)
        error->all(FLERR, "fix periodic/sector: x and y must not be periodic (use boundary f f or m m); "
                          "the sector is the periodicity in the angle");
    if (domain->triclinic)
        error->all(FLERR, "fix periodic/sector: triclinic boxes are not supported");
    if (comm->procgrid[0] != 1 || comm->procgrid[1] != 1) {
        snprintf(msg, sizeof(msg), "fix periodic/sector: processor grid %d %d %d is not supported: decompose "
                 "along the axis only ('processors 1 1 *' before the box is created)",
                 comm->procgrid[0], comm->procgrid[1], comm->procgrid[2]);
        error->all(FLERR, msg);
    }
    if (force->newton_pair)
        error->all(FLERR, "fix periodic/sector: needs 'newton off' (each seam pair is then computed by both owners)");
    if (!atom->radius_flag || !atom->omega_flag || !atom->torque_flag || !atom->sphere_flag)
        error->all(FLERR, "fix periodic/sector: needs spherical grains (atom_style granular or sphere)");
    if (atom->superquadric_flag || atom->ellipsoid_flag || atom->body_flag || atom->line_flag || atom->tri_flag)
        error->all(FLERR, "fix periodic/sector: supports spherical grains only (no superquadric, ellipsoid, body, line, tri)");
    for (int k = 0; k < modify->nfix; ++k) {
        if (strncmp(modify->fix[k]->style, "multisphere", 11) == 0 || strncmp(modify->fix[k]->style, "rigid", 5) == 0) {
            snprintf(msg, sizeof(msg), "fix periodic/sector: fix %s (%s) is not supported: spherical grains only",
                     modify->fix[k]->id, modify->fix[k]->style);
            error->all(FLERR, msg);
        }
    }
}

void FixPeriodicSector::collectHistoryLayouts()
{
    char msg[512];
    pairHistory_ = 0;
    pairVectorOffsets_.clear();
    wallHistories_.clear();

    PairGran *pair = force->pair ? dynamic_cast<PairGran *>(force->pair) : 0;
    std::vector<std::string> pairNames;
    if (pair && pair->get_fix_history()) {
        pairHistory_ = pair->get_fix_history();
        pairNames = Wetgran::pairHistoryNames(pairHistory_);
        pairVectorOffsets_ = Wetgran::vectorOffsets(pairNames);
    }

    bool meshWallWithHistory = false;
    for (int k = 0; k < modify->nfix; ++k) {
        Fix *fix = modify->fix[k];
        if (strncmp(fix->style, "wall/gran", 9) != 0) continue;
        FixWallGran *wall = static_cast<FixWallGran *>(fix);
        if (wall->dnum() == 0) continue;
        if (wall->is_mesh_wall()) {
            meshWallWithHistory = true;
            continue;
        }
        const std::vector<std::string> names = Wetgran::wallHistoryNames(lmp, wall);
        if (static_cast<int>(names.size()) != wall->dnum()) {
            snprintf(msg, sizeof(msg), "fix periodic/sector: cannot map the contact history of primitive wall %s "
                     "across the seam: it stores %d values, its contact model names %d (a setting that adds "
                     "history values, such as an energy tally, is not supported)",
                     fix->id, wall->dnum(), static_cast<int>(names.size()));
            error->all(FLERR, msg);
        }
        std::string historyId = std::string("history_") + fix->id;
        const int index = modify->find_fix(historyId.c_str());
        if (index < 0) {
            snprintf(msg, sizeof(msg), "fix periodic/sector: history of primitive wall %s not found (%s)", fix->id, historyId.c_str());
            error->all(FLERR, msg);
        }
        WallHistory history;
        history.values = static_cast<FixPropertyAtom *>(modify->fix[index]);
        history.vectorOffsets = Wetgran::vectorOffsets(names);
        wallHistories_.push_back(history);
    }
    if (warned_) return;
    warned_ = true;
    if (meshWallWithHistory && comm->me == 0)
        error->warning(FLERR, "fix periodic/sector: contacts with mesh walls keep their history per triangle: "
                              "it restarts from zero when a grain crosses the seam");
    if (!mapHistory_ && comm->me == 0)
        error->warning(FLERR, "fix periodic/sector: map_history no: contact histories are NOT rotated at the seam "
                              "(a debugging switch; the physics is wrong)");
}

void FixPeriodicSector::checkGhostCutoff(double cutghost)
{
    const double halfWidth = geometry_->halfWidthAt(geometry_->rInner());
    if (halfWidth >= cutghost) return;
    const double ratio = cutghost / geometry_->rInner();
    const double minAngle = ratio < 1.0 ? 2.0 * std::asin(ratio) * 180.0 / M_PI : 180.0;
    char msg[512];
    snprintf(msg, sizeof(msg), "fix periodic/sector: sector too narrow for the ghost cutoff: at inner = %g m the "
             "sector reaches %g m from its bisector to a face, the ghost cutoff is %g m (angle must be >= %g deg, "
             "or inner >= %g m)", geometry_->rInner(), halfWidth, cutghost, minAngle,
             cutghost / std::sin(0.5 * geometry_->angleDeg() * M_PI / 180.0));
    error->all(FLERR, msg);
}

void FixPeriodicSector::wrapOwnedGrains()
{
    double **x = atom->x;
    const int nlocal = atom->nlocal;
    const double rInner2 = geometry_->rInner() * geometry_->rInner();
    for (int i = 0; i < nlocal; ++i) {
        const int face = geometry_->crossedFace(x[i]);
        if (face != 0) {
            rotateGrain(i, -face);
            crossings_ += 1.0;
        }
        if (geometry_->radiusSquared(x[i]) < rInner2) {
            char msg[256];
            snprintf(msg, sizeof(msg), "fix periodic/sector: grain %d is at r = %g m, inside inner = %g m "
                     "(the seam images near the axis would be incomplete)",
                     atom->tag[i], std::sqrt(geometry_->radiusSquared(x[i])), geometry_->rInner());
            error->one(FLERR, msg);
        }
    }
}

void FixPeriodicSector::rotateGrain(int i, int sign)
{
    const Wetgran::SectorGeometry &g = *geometry_;
    g.rotatePoint(atom->x[i], sign);
    g.rotateVector(atom->v[i], sign);
    g.rotateVector(atom->omega[i], sign);
    g.rotateVector(atom->f[i], sign);
    g.rotateVector(atom->torque[i], sign);
    for (std::size_t k = 0; k < rotatingGroups_.size(); ++k) {
        if (!(atom->mask[i] & rotatingGroups_[k].groupbit)) continue;
        double **original = rotatingGroups_[k].fix->*member(Access::MoveOriginal());
        g.rotatePoint(original[i], sign);
    }
    if (!mapHistory_) return;
    // Each grain keeps its contact history in its own frame: it turns with the grain. The copies
    // held by partners that stay put remain right in theirs (they now see this grain's image).
    if (pairHistory_) {
        const int partners = pairHistory_->n_partner(i);
        for (int k = 0; k < partners; ++k) {
            double *values = pairHistory_->contacthistory(i, k);
            for (std::size_t v = 0; v < pairVectorOffsets_.size(); ++v) g.rotateVector(values + pairVectorOffsets_[v], sign);
        }
    }
    for (std::size_t w = 0; w < wallHistories_.size(); ++w) {
        double *values = wallHistories_[w].values->array_atom[i];
        const std::vector<int> &offsets = wallHistories_[w].vectorOffsets;
        for (std::size_t v = 0; v < offsets.size(); ++v) g.rotateVector(values + offsets[v], sign);
    }
}

double FixPeriodicSector::compute_scalar()
{
    double total = 0.0;
    MPI_Allreduce(&crossings_, &total, 1, MPI_DOUBLE, MPI_SUM, world);
    return total;
}

void FixPeriodicSector::write_restart(FILE *fp)
{
    if (!geometry_)
        error->all(FLERR, "fix periodic/sector: no sector to write to the restart file (none given, none read)");
    if (comm->me != 0) return;
    double values[RESTART_VALUES] = {geometry_->cx(), geometry_->cy(), geometry_->startDeg(),
                                     geometry_->angleDeg(), geometry_->rInner()};
    int size = RESTART_VALUES * sizeof(double);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(values, sizeof(double), RESTART_VALUES, fp);
}

void FixPeriodicSector::restart(char *buf)
{
    const double *values = reinterpret_cast<const double *>(buf);
    if (!geometry_) {
        setGeometry(values[0], values[1], values[2], values[3], values[4]);
        return;
    }
    const double deck[5] = {geometry_->cx(), geometry_->cy(), geometry_->startDeg(), geometry_->angleDeg(), geometry_->rInner()};
    for (int k = 0; k < 5; ++k) {
        if (std::fabs(deck[k] - values[k]) > 1e-12 * (1.0 + std::fabs(values[k]))) {
            char msg[512];
            snprintf(msg, sizeof(msg), "fix periodic/sector: the sector of the deck (center %g %g start %g angle %g "
                     "inner %g) differs from the restart file's (center %g %g start %g angle %g inner %g)",
                     deck[0], deck[1], deck[2], deck[3], deck[4], values[0], values[1], values[2], values[3], values[4]);
            error->all(FLERR, msg);
        }
    }
}

