#include "liquid/fix_liquid_migration.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mpi.h>

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_property_atom.h"
#include "run_time_styles.h"
#include "lammps.h"
#include "laws/liquid_migration.h"
#include "modify.h"
#include "parse_number.h"

using namespace LAMMPS_NS;
using namespace LAMMPS_NS::FixConst;

namespace {

const char *const kStyle = "liquid/migration";
// The film of a grain the fix has not seen yet (the property's default value for new grains).
const double kUnsetFilm = -1e300;
const char *const kUnsetFilmText = "-1e300";

} // namespace

FixLiquidMigration::FixLiquidMigration(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg),
    filmFix_(NULL), scaleFix_(NULL), committedFix_(NULL),
    film_(NULL), scale_(NULL), committed_(NULL),
    passes_(0.0), rupturesTotal_(0.0), droppedTotal_(0.0)
{
    if (igroup != 0) error->all(FLERR, "fix liquid/migration: the group must be all (liquid moves between any grains in contact)");
    if (!atom->radius_flag) error->all(FLERR, "fix liquid/migration needs atom_style granular (per-grain radii)");
    const int ntypes = atom->ntypes;
    if (narg != 4 + ntypes || std::strcmp(arg[3], "film_fraction") != 0) {
        char msg[256];
        std::snprintf(msg, sizeof(msg),
                      "fix liquid/migration: expected 'film_fraction f_1 ... f_%d' (one value per atom "
                      "type: initial film volume over grain volume, >= 0)", ntypes);
        error->all(FLERR, msg);
    }
    filmFraction_.assign(ntypes + 1, 0.0);
    for (int t = 1; t <= ntypes; ++t) {
        double f = 0.0;
        if (!wetgran::parseFiniteNumber(arg[3 + t], f) || !(f >= 0.0)) {
            char msg[256];
            std::snprintf(msg, sizeof(msg),
                          "fix liquid/migration: film_fraction of atom type %d (film volume over grain "
                          "volume) must be a number >= 0; got '%s'", t, arg[3 + t]);
            error->all(FLERR, msg);
        }
        filmFraction_[t] = f;
    }

    nevery = 1;
    comm_forward = 2;  // film and share scale
    vector_flag = 1;
    size_vector = kTotals;
    global_freq = 1;
    extvector = 0;
    restart_global = 1;
}

int FixLiquidMigration::setmask()
{
    return PRE_FORCE | END_OF_STEP;
}

FixPropertyAtom *FixLiquidMigration::perAtom(const char *name, const char *restart, const char *value)
{
    Fix *found = modify->find_fix_property(name, "property/atom", "scalar", 0, 0, style, false);
    if (found) return static_cast<FixPropertyAtom *>(found);
    // Ghost values are sent by this fix (pack_comm), once per step, film and scale together.
    const char *args[9] = {name, "all", "property/atom", name, "scalar", restart, "no", "no", value};
    return modify->add_fix_property_atom(9, const_cast<char **>(args), style);
}

void FixLiquidMigration::post_create()
{
    for (int f = 0; f < modify->nfix; ++f)
        if (modify->fix[f] != this && std::strcmp(modify->fix[f]->style, kStyle) == 0)
            error->all(FLERR, "fix liquid/migration: only one may be defined (it owns the grains' films)");
    filmFix_ = perAtom("liquidFilm", "yes", kUnsetFilmText);
    scaleFix_ = perAtom("liquidScale", "yes", "1");
    committedFix_ = perAtom("liquidBridges", "yes", "0");
}

void FixLiquidMigration::init()
{
    filmFix_ = static_cast<FixPropertyAtom *>(modify->find_fix_property("liquidFilm", "property/atom", "scalar", 0, 0, style));
    scaleFix_ = static_cast<FixPropertyAtom *>(modify->find_fix_property("liquidScale", "property/atom", "scalar", 0, 0, style));
    committedFix_ = static_cast<FixPropertyAtom *>(modify->find_fix_property("liquidBridges", "property/atom", "scalar", 0, 0, style));
}

void FixLiquidMigration::fetchArrays()
{
    film_ = filmFix_->vector_atom;
    scale_ = scaleFix_->vector_atom;
    committed_ = committedFix_->vector_atom;
}

// Grains seen for the first time get the film of their type; a film set negative is an error.
void FixLiquidMigration::initialiseFilms()
{
    const int nlocal = atom->nlocal;
    for (int i = 0; i < nlocal; ++i) {
        if (film_[i] >= 0.0) continue;
        if (film_[i] == kUnsetFilm) {
            const double r = atom->radius[i];
            film_[i] = filmFraction_[atom->type[i]] * (4.0 / 3.0) * M_PI * r * r * r;
            continue;
        }
        char msg[256];
        std::snprintf(msg, sizeof(msg),
                      "fix liquid/migration: property liquidFilm (film volume, m^3) must be >= 0; grain "
                      "%d has %g", atom->tag[i], film_[i]);
        error->one(FLERR, msg);
    }
}

void FixLiquidMigration::prepareStep()
{
    fetchArrays();
    initialiseFilms();
    comm->forward_comm_fix(this);
    const GrainStepSums zero = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    step_.assign(atom->nmax, zero);
}

void FixLiquidMigration::setup_pre_force(int)
{
    prepareStep();
}

void FixLiquidMigration::pre_force(int)
{
    passes_ += 1.0;
    prepareStep();
}

void FixLiquidMigration::end_of_step()
{
    fetchArrays();
    const int nlocal = atom->nlocal;
    double ruptures = 0.0, dropped = 0.0;
    for (int i = 0; i < nlocal; ++i) {
        const wetgran::laws::GrainLiquid before = {film_[i], committed_[i], scale_[i]};
        const GrainStepSums &sums = step_[i];
        const wetgran::laws::GrainStep step = {sums.live, sums.transfer, sums.demand};
        const wetgran::laws::GrainLiquid after = wetgran::laws::settle(before, step);
        film_[i] = after.film;
        committed_[i] = after.committed;
        scale_[i] = after.scale;
        ruptures += sums.ruptures;
        dropped += (before.committed - step.live) - sums.ruptured;
    }
    rupturesTotal_ += ruptures;
    droppedTotal_ += dropped;
}

void FixLiquidMigration::totals(double out[kTotals])
{
    fetchArrays();
    const int nlocal = atom->nlocal;
    double local[5] = {0.0, 0.0, 0.0, rupturesTotal_, droppedTotal_};
    for (int i = 0; i < nlocal; ++i) {
        // A grain not yet seen by pre_force holds no liquid yet.
        if (film_[i] > 0.0) local[0] += film_[i];
        local[1] += committed_[i];
        if (static_cast<std::size_t>(i) < step_.size()) local[2] += step_[i].bridges;
    }
    double global[5];
    MPI_Allreduce(local, global, 5, MPI_DOUBLE, MPI_SUM, world);
    out[0] = global[0] + global[1];
    for (int k = 0; k < 5; ++k) out[k + 1] = global[k];
}

double FixLiquidMigration::compute_vector(int n)
{
    double out[kTotals];
    totals(out);
    return out[n];
}

void FixLiquidMigration::write_restart(FILE *fp)
{
    if (comm->me != 0) return;
    const int size = sizeof(double);
    std::fwrite(&size, sizeof(int), 1, fp);
    std::fwrite(&passes_, sizeof(double), 1, fp);
}

void FixLiquidMigration::restart(char *buf)
{
    std::memcpy(&passes_, buf, sizeof(double));
}

int FixLiquidMigration::pack_comm(int n, int *list, double *buf, int, int *)
{
    int m = 0;
    for (int k = 0; k < n; ++k) {
        buf[m++] = film_[list[k]];
        buf[m++] = scale_[list[k]];
    }
    return comm_forward;  // LIGGGHTS' Comm wants the values per atom
}

void FixLiquidMigration::unpack_comm(int n, int first, double *buf)
{
    fetchArrays();
    int m = 0;
    for (int i = first; i < first + n; ++i) {
        film_[i] = buf[m++];
        scale_[i] = buf[m++];
    }
}

namespace Wetgran {
void installLiquidMigration(LAMMPS *lmp)
{
    addFixStyle(lmp, kStyle, &createFix<FixLiquidMigration>);
}
} // namespace Wetgran
