// Contact range of the non-contact cohesion styles: which pairs LIGGGHTS must keep in its
// neighbour lists, and the check that a new bond stays within what was registered.
//
// LIGGGHTS calls surfacesClose() only while the gap is below (contactDistanceFactor - 1) times
// r_i + r_j (pairs) or r_i (walls, see fix_wall_gran.cpp). A bond that reaches beyond would be
// dropped silently, so each instance of a model registers the factor its own bonds need, and
// refuses, with an error, a bond that would not fit:
//  - the instance of the pair style: every pair of grain types, at the smallest radius of each;
//  - the instance of a fix wall/gran: every grain type against the atom types of that wall's
//    own meshes or primitive (a wall whose model lacks the style has no instance, so it adds
//    nothing).
// Atom types are not split into "grain" and "wall" types: a type is a grain type when grains of
// it exist or will be inserted (LIGGGHTS' tutorials give grains and walls the same type 1).
#ifndef WETGRAN_COHESION_RANGE_H
#define WETGRAN_COHESION_RANGE_H

#include "atom.h"
#include "comm.h"
#include "contact_interface.h"
#include "fix_mesh_surface.h"
#include "fix_wall_gran.h"
#include "modify.h"
#include "neighbor.h"
#include "error.h"
#include <mpi.h>
#include <cstdio>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace wetgran {

// Reserve beyond the largest range, so that a bond is still seen in the step in which its gap
// first exceeds the range (which the event correction needs, and which clears the bond): the
// range times the reserve must exceed the range plus one step of relative motion. 10% (as
// LIGGGHTS' capillary models add) for Willett bridges, whose rupture distance is some 20-40%
// of a radius; linear/irreversible's f0/k_c is only 1-3% of a radius, so doubling it costs
// little in the neighbour lists and covers steps of up to the whole range.
static const double kWillettReserve = 1.1;
static const double kLinearIrreversibleReserve = 2.0;

// Smallest radius per atom type (index 0 unused) among the grains present on any rank and those
// that fixes will insert (fix insert/* through its particle distribution), as LIGGGHTS'
// Properties::min_radius() does for all types at once. Infinity: no grain of that type.
inline std::vector<double> grainRadiusPerType(LAMMPS_NS::LAMMPS *lmp, int maxType)
{
    const double none = std::numeric_limits<double>::infinity();
    std::vector<double> local(maxType + 1, none), global(maxType + 1, none);
    LAMMPS_NS::Atom *atom = lmp->atom;
    for (int i = 0; i < atom->nlocal; ++i) {
        const int t = atom->type[i];
        if (t >= 1 && t <= maxType && atom->radius[i] > 0.0) local[t] = std::min(local[t], atom->radius[i]);
    }
    LAMMPS_NS::Modify *modify = lmp->modify;
    for (int f = 0; f < modify->nfix; ++f) {
        LAMMPS_NS::Fix *fix = modify->fix[f];
        if (!fix->use_rad_for_cut_neigh_and_ghost()) continue;
        for (int t = 1; t <= maxType; ++t) {
            // A distribution without templates of type t answers 1000 m: harmless, such a
            // "radius" needs no range.
            const double r = fix->min_rad(t);
            if (r > 0.0) local[t] = std::min(local[t], r);
        }
    }
    MPI_Allreduce(local.data(), global.data(), maxType + 1, MPI_DOUBLE, MPI_MIN, lmp->world);
    return global;
}

// The atom types of one wall: its primitive's type, or the types of the meshes it uses.
inline std::vector<int> wallAtomTypes(const LAMMPS_NS::FixWallGran *wall)
{
    std::vector<int> types;
    if (!wall->is_mesh_wall()) {
        types.push_back(wall->atom_type_wall());
        return types;
    }
    for (int m = 0; m < wall->n_meshes(); ++m) types.push_back(wall->mesh_list()[m]->atomTypeWall());
    return types;
}

// LIGGGHTS lists a particle for a primitive wall only while its gap is below the neighbour skin
// (FixWallGran::pre_force), whatever the contact distance factor: a longer bond would be
// dropped silently, so the run stops before it starts.
inline void checkPrimitiveWallRange(LAMMPS_NS::Neighbor *neighbor, LAMMPS_NS::Error *error,
                                    const char *style, const char *rangeName, double range, double reserve,
                                    const char *wallId, int wallType)
{
    if (reserve * range < neighbor->skin) return;
    char msg[512];
    std::snprintf(msg, sizeof(msg),
                  "cohesion %s: bonds to the primitive wall of fix %s (atom type %d) reach %s %g m, but "
                  "LIGGGHTS keeps particles in a primitive wall's list only within the neighbor "
                  "skin (%g m). Use 'neighbor %g bin' or larger, or a mesh wall",
                  style, wallId, wallType, rangeName, range, neighbor->skin,
                  reserve * range * 1.01);
    error->all(FLERR, msg);
}

// The contact distance factor that keeps a bond of range `range` [m], with its reserve, in view
// between surfaces whose radius sum is `radsum` (r_i + r_j for pairs, r_i for walls).
inline double contactDistanceFactorFor(double range, double reserve, double radsum)
{
    return 1.0 + reserve * range / radsum;
}

// Registers the contact distance factor that the bonds of one instance of a style need, and
// refuses primitive walls that could not follow them. `owner` is the IContactHistorySetup the
// instance was built with: the pair style, or its fix wall/gran (LIGGGHTS' Walls::Granular
// hands its FixWallGran to the contact model). rangeAt(i, j, ri, rj) is the
// bond range of type pair (i, j) between grains of radii ri and rj, or against a wall (rj = 0);
// <= 0 means no bond.
template <typename RangeAt>
void registerBondRange(LAMMPS_NS::LAMMPS *lmp, LIGGGHTS::IContactHistorySetup *owner,
                       const char *style, const char *rangeName, double reserve, int maxType, RangeAt rangeAt)
{
    const std::vector<double> radius = grainRadiusPerType(lmp, maxType);
    const double none = std::numeric_limits<double>::infinity();
    LAMMPS_NS::FixWallGran *wall = dynamic_cast<LAMMPS_NS::FixWallGran *>(owner);
    // The largest factor and what sets it: type pair, radius sum, range.
    double factor = 1.0, radsum = 0.0, range = 0.0;
    int typeI = 0, typeJ = 0;
    auto consider = [&](int i, int j, double rs, double r) {
        if (r <= 0.0 || contactDistanceFactorFor(r, reserve, rs) <= factor) return;
        factor = contactDistanceFactorFor(r, reserve, rs);
        typeI = i, typeJ = j, radsum = rs, range = r;
    };
    if (!wall) {
        for (int i = 1; i <= maxType; ++i)
            for (int j = i; j <= maxType; ++j)
                if (radius[i] != none && radius[j] != none)
                    consider(i, j, radius[i] + radius[j],
                             std::max(rangeAt(i, j, radius[i], radius[j]), rangeAt(j, i, radius[j], radius[i])));
    } else {
        for (int w : wallAtomTypes(wall)) {
            if (w < 1 || w > maxType) continue;
            for (int i = 1; i <= maxType; ++i) {
                if (radius[i] == none) continue;
                const double r = rangeAt(i, w, radius[i], 0.0);
                consider(i, w, radius[i], r);
                if (r > 0.0 && !wall->is_mesh_wall())
                    checkPrimitiveWallRange(lmp->neighbor, lmp->error, style, rangeName, r, reserve, wall->id, w);
            }
        }
    }
    // Say so when this instance widens the neighbour lists (it costs time in every pair loop).
    if (factor > lmp->neighbor->contactDistanceFactor && lmp->comm->me == 0) {
        char msg[512];
        if (wall)
            std::snprintf(msg, sizeof(msg),
                          "cohesion %s (fix %s): contact distance factor %.6g for %s %g m between a "
                          "grain of type %d, radius %g m, and the wall of type %d\n",
                          style, wall->id, factor, rangeName, range, typeI, radsum, typeJ);
        else
            std::snprintf(msg, sizeof(msg),
                          "cohesion %s (pair style): contact distance factor %.6g for %s %g m between "
                          "grains of types %d and %d, radius sum %g m\n",
                          style, factor, rangeName, range, typeI, typeJ, radsum);
        if (lmp->screen) std::fputs(msg, lmp->screen);
        if (lmp->logfile) std::fputs(msg, lmp->logfile);
    }
    lmp->neighbor->register_contact_dist_factor(factor);
}

// Stops the run when a new bond of range `range` cannot be followed by LIGGGHTS' neighbour
// lists, e.g. a particle smaller than any the run knew of at init time.
inline void checkBondRange(LAMMPS_NS::Neighbor *neighbor, LAMMPS_NS::Error *error,
                           const char *style, const char *rangeName, double range, double reserve,
                           double radi, double radj, bool isWall)
{
    const double radsum = isWall ? radi : radi + radj;
    const double reach = (neighbor->contactDistanceFactor - 1.0) * radsum;
    if (range < reach) return;
    char msg[512];
    std::snprintf(msg, sizeof(msg),
                  "cohesion %s: a new bond has %s %g m but LIGGGHTS only follows gaps up to %g m "
                  "for radii %g m and %g m (contact distance factor %g, registered at init from "
                  "the grains then present or to be inserted). Set 'neigh_modify "
                  "contact_distance_factor %g' or larger, or make the smallest particles known before the run",
                  style, rangeName, range, reach, radi, isWall ? 0.0 : radj,
                  neighbor->contactDistanceFactor, contactDistanceFactorFor(range, reserve, radsum));
    error->one(FLERR, msg);
}

// A bonded pair on the gap whose relative motion in one step exceeds how far LIGGGHTS' contact
// distance reaches beyond the bond's range can leave its view before the step past the range is
// evaluated: the rupture (and its event correction) is then missed and the bond stays set until
// the pair leaves the neighbour list. Checked while bonded on the gap; warns once per instance,
// on the rank that sees it (stderr where that rank has no screen).
class ReachGuard {
public:
    ReachGuard() : warned_(false) {}

    void check(LAMMPS_NS::LAMMPS *lmp, const char *style, const char *rangeName, double range,
               const LIGGGHTS::ContactModels::SurfacesCloseData &data, double dt)
    {
        if (warned_) return;
        double step2 = 0.0;
        for (int k = 0; k < 3; ++k) {
            const double d = (data.v_i[k] - (data.v_j ? data.v_j[k] : 0.0)) * dt;
            step2 += d * d;
        }
        const double margin = (lmp->neighbor->contactDistanceFactor - 1.0) * data.radsum - range;
        if (step2 <= margin * margin) return;
        warned_ = true;
        const double step = std::sqrt(step2);
        char msg[640];
        std::snprintf(msg, sizeof(msg),
                      "cohesion %s: a bonded pair moves %g m in one step, more than the %g m by which "
                      "LIGGGHTS' contact distance reaches beyond its %s (%g m): its rupture can fall "
                      "outside the contact distance and be missed (the bond then stays until the pair "
                      "leaves the neighbour list). Use a smaller time step, or 'neigh_modify "
                      "contact_distance_factor %g' or larger",
                      style, step, margin, rangeName, range, 1.0 + 1.1 * (range + step) / data.radsum);
        if (lmp->screen) lmp->error->warning(FLERR, msg);
        else std::fprintf(stderr, "WARNING: %s\n", msg);
    }

private:
    bool warned_;
};

} // namespace wetgran

#endif
