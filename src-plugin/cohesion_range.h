// Contact range of the non-contact cohesion styles: which pairs LIGGGHTS must keep in its
// neighbour lists, and the check that a new bond stays within what was registered.
//
// LIGGGHTS calls surfacesClose() only while the gap is below (contactDistanceFactor - 1) times
// r_i + r_j (pairs) or r_i (walls, see fix_wall_gran.cpp). A bond that reaches beyond would be
// dropped silently, so each model registers the factor its largest range needs at the
// smallest radius of the run, and refuses, with an error, a bond that would not fit.
#ifndef WETGRAN_COHESION_RANGE_H
#define WETGRAN_COHESION_RANGE_H

#include "fix_mesh_surface.h"
#include "fix_wall_gran.h"
#include "modify.h"
#include "neighbor.h"
#include "error.h"
#include <cstdio>
#include <algorithm>
#include <cstring>
#include <vector>

namespace wetgran {

// Reserve beyond the largest range, so that a bond is still seen in the step in which its gap
// first exceeds the range (the same 10% LIGGGHTS' capillary models add).
static const double kRangeReserve = 1.1;

// Atom types that walls use in this run: the `type` of each fix mesh/surface* and of each
// primitive fix wall/gran. Index 0 unused; all false when there is no wall.
struct WallTypes {
    std::vector<bool> any;        // mesh or primitive
    std::vector<bool> primitive;  // primitive walls whose contact model has cohesion `style`
};

inline WallTypes wallTypes(LAMMPS_NS::Modify *modify, int maxType, const char *style)
{
    WallTypes walls;
    walls.any.assign(maxType + 1, false);
    walls.primitive.assign(maxType + 1, false);
    for (int i = 0; i < modify->nfix; ++i) {
        LAMMPS_NS::Fix *fix = modify->fix[i];
        int type = 0;
        bool primitive = false;
        if (std::strncmp(fix->style, "mesh/surface", 12) == 0) {
            type = static_cast<LAMMPS_NS::FixMeshSurface *>(fix)->atomTypeWall();
        } else if (std::strncmp(fix->style, "wall/gran", 9) == 0 &&
                   !static_cast<LAMMPS_NS::FixWallGran *>(fix)->is_mesh_wall()) {
            LAMMPS_NS::FixWallGran *wall = static_cast<LAMMPS_NS::FixWallGran *>(fix);
            type = wall->atom_type_wall();
            // A dry primitive wall next to a cohesive pair style forms no bonds to check.
            primitive = wall->contact_match("cohesion", style);
        }
        if (type < 1 || type > maxType) continue;
        walls.any[type] = true;
        if (primitive) walls.primitive[type] = true;
    }
    return walls;
}

// LIGGGHTS lists a particle for a primitive wall only while its gap is below the neighbour skin
// (FixWallGran::pre_force), whatever the contact distance factor: a longer bond would be
// dropped silently, so the run stops before it starts.
inline void checkPrimitiveWallRange(LAMMPS_NS::Neighbor *neighbor, LAMMPS_NS::Error *error,
                                    const char *style, const char *rangeName, double range,
                                    int wallType)
{
    if (kRangeReserve * range < neighbor->skin) return;
    char msg[512];
    std::snprintf(msg, sizeof(msg),
                  "cohesion %s: bonds to the primitive wall of type %d reach %s %g m, but "
                  "LIGGGHTS keeps particles in a primitive wall's list only within the neighbor "
                  "skin (%g m). Use 'neighbor %g bin' or larger, or a mesh wall",
                  style, wallType, rangeName, range, neighbor->skin, kRangeReserve * range * 1.01);
    error->all(FLERR, msg);
}

// The contact distance factor that keeps a bond of range `range` [m] in view between surfaces
// whose radius sum is `radsum` (r_i + r_j for pairs, r_i for walls).
inline double contactDistanceFactorFor(double range, double radsum)
{
    return 1.0 + kRangeReserve * range / radsum;
}

// Registers the contact distance factor that the bonds of a style need, and refuses primitive
// walls that could not follow them. rangeAt(i, j, atWall) is the bond range of type pair (i, j)
// between grains of the smallest radius, or against a wall (atWall); <= 0 means no bond.
template <typename RangeAt>
void registerBondRange(LAMMPS_NS::Modify *modify, LAMMPS_NS::Neighbor *neighbor,
                       LAMMPS_NS::Error *error, const char *style, const char *rangeName,
                       int maxType, double minRadius, RangeAt rangeAt)
{
    const WallTypes walls = wallTypes(modify, maxType, style);
    double factor = 1.0;
    for (int i = 1; i <= maxType; ++i)
        for (int j = 1; j <= maxType; ++j) {
            if (walls.any[i] && walls.any[j]) continue;
            const bool atWall = walls.any[i] || walls.any[j];
            const double range = rangeAt(i, j, atWall);
            if (range <= 0.0) continue;
            factor = std::max(factor, contactDistanceFactorFor(range, atWall ? minRadius : 2.0 * minRadius));
            if (walls.primitive[j]) checkPrimitiveWallRange(neighbor, error, style, rangeName, range, j);
        }
    neighbor->register_contact_dist_factor(factor);
}

// Stops the run when a new bond of range `range` cannot be followed by LIGGGHTS' neighbour
// lists, e.g. a particle smaller than any the run knew of at init time.
inline void checkBondRange(LAMMPS_NS::Neighbor *neighbor, LAMMPS_NS::Error *error,
                           const char *style, const char *rangeName, double range,
                           double radi, double radj, bool isWall)
{
    const double radsum = isWall ? radi : radi + radj;
    const double reach = (neighbor->contactDistanceFactor - 1.0) * radsum;
    if (range < reach) return;
    char msg[512];
    std::snprintf(msg, sizeof(msg),
                  "cohesion %s: a new bond has %s %g m but LIGGGHTS only follows gaps up to %g m "
                  "for radii %g m and %g m (contact distance factor %g, registered at init from "
                  "the smallest radius then known). Set 'neigh_modify contact_distance_factor %g' "
                  "or larger, or make the smallest particles known before the run",
                  style, rangeName, range, reach, radi, isWall ? 0.0 : radj,
                  neighbor->contactDistanceFactor, contactDistanceFactorFor(range, radsum));
    error->one(FLERR, msg);
}

} // namespace wetgran

#endif
