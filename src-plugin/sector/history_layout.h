// Which entries of a contact history are Cartesian 3-vectors (tangential springs, rolling
// torques, stored elastic forces) and so must turn with a grain that is mapped across the seam;
// the others (bridge flags, cached constants, overlaps) are frame-free scalars.
//
// LIGGGHTS names history values per component: "shearx/sheary/shearz", "r_torquex_old/...",
// "elastic_force_normal_0/_1/_2". Three consecutive names that differ only in one character,
// the first of which is 'x' or '0', form a vector. (rolling luding registers its torsion torque
// as x, y, y: the position decides, as LIGGGHTS' own code reads the three by offset.)
#ifndef WETGRAN_SECTOR_HISTORY_LAYOUT_H
#define WETGRAN_SECTOR_HISTORY_LAYOUT_H

#include <string>
#include <vector>

namespace Wetgran {

inline bool componentsOfOneVector(const std::string &a, const std::string &b, const std::string &c)
{
    if (a.size() != b.size() || a.size() != c.size()) return false;
    int differing = -1;
    for (std::size_t k = 0; k < a.size(); ++k) {
        if (a[k] == b[k] && a[k] == c[k]) continue;
        if (differing >= 0) return false;
        differing = static_cast<int>(k);
    }
    if (differing < 0) return false;
    const char first = a[differing];
    return (first == 'x' && b[differing] == 'y') || (first == '0' && b[differing] == '1' && c[differing] == '2');
}

// Offsets of the first component of every 3-vector in a history of the given value names.
inline std::vector<int> vectorOffsets(const std::vector<std::string> &names)
{
    std::vector<int> offsets;
    std::size_t k = 0;
    while (k + 2 < names.size()) {
        if (componentsOfOneVector(names[k], names[k + 1], names[k + 2])) {
            offsets.push_back(static_cast<int>(k));
            k += 3;
        } else {
            ++k;
        }
    }
    return offsets;
}

} // namespace Wetgran

#endif
