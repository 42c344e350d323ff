// Range checks of material properties, done once in connectToProperties, with an error that
// names the style, the property, its unit, the allowed range and the offending value.
#ifndef WETGRAN_PROPERTY_CHECKS_H
#define WETGRAN_PROPERTY_CHECKS_H

#include "error.h"
#include <cstdio>

namespace wetgran {

struct Range {
    double lo, hi;
    bool loOpen, hiOpen;  // true: the bound itself is not allowed
    const char *text;     // e.g. "> 0", "[0, 90)"

    bool contains(double v) const
    {
        return (loOpen ? v > lo : v >= lo) && (hiOpen ? v < hi : v <= hi);
    }
};

static const Range kPositive = {0.0, 1e300, true, false, "> 0"};
static const Range kNonNegative = {0.0, 1e300, false, false, ">= 0"};

inline void propertyError(LAMMPS_NS::Error *error, const char *style, const char *name,
                          const char *unit, const Range &range, const char *where, double value)
{
    char msg[512];
    std::snprintf(msg, sizeof(msg),
                  "cohesion %s: property %s (%s) must be %s%s; got %g", style, name, unit,
                  range.text, where, value);
    error->all(FLERR, msg);
}

inline void checkScalar(LAMMPS_NS::Error *error, const char *style, const char *name,
                        const char *unit, const Range &range, double value)
{
    if (!range.contains(value)) propertyError(error, style, name, unit, range, "", value);
}

inline void checkPerType(LAMMPS_NS::Error *error, const char *style, const char *name,
                         const char *unit, const Range &range, const double *v, int maxType)
{
    for (int i = 1; i <= maxType; ++i) {
        if (range.contains(v[i])) continue;
        char where[64];
        std::snprintf(where, sizeof(where), " for every atom type (type %d)", i);
        propertyError(error, style, name, unit, range, where, v[i]);
    }
}

inline void checkPerTypePair(LAMMPS_NS::Error *error, const char *style, const char *name,
                             const char *unit, const Range &range, double *const *v, int maxType)
{
    for (int i = 1; i <= maxType; ++i)
        for (int j = 1; j <= maxType; ++j) {
            if (range.contains(v[i][j])) continue;
            char where[80];
            std::snprintf(where, sizeof(where), " for every type pair (types %d %d)", i, j);
            propertyError(error, style, name, unit, range, where, v[i][j]);
        }
}

} // namespace wetgran

#endif
