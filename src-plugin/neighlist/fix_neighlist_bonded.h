// fix neighlist/bonded: the pair style's neighbour list cut to the pairs that can interact before
// the next rebuild, for cohesion styles whose forces beyond contact need a bond formed at contact
// (willett/capillary, linear/irreversible).
//
//   fix ID all neighlist/bonded
//
// LIGGGHTS lists every pair out to (r_i + r_j) * contactDistanceFactor + skin: one factor for all
// pairs, set by the smallest pair's bond range (neigh_gran.cpp). A pair without a bond only
// interacts once it touches, and within one rebuild interval no pair closes by more than the
// skin, so it needs the dry list's r_i + r_j + skin only. After each rebuild this fix removes
// from the list (and from its contact history, in step) every pair beyond r_i + r_j + skin whose
// history values are all zero (no bond, no spring); the others stay. The removed pairs would
// have had no force, and LIGGGHTS gives a pair it lists again a zero history anyway, so the
// trajectory is the same to the last bit (tests/decks/test_neighlist_bonded.py), at the cost of
// the dry list plus the bonded pairs on the gap.
//
// Global vector (thermo: f_ID[1], f_ID[2]), summed over the ranks, for the last rebuild:
//   [1] pairs LIGGGHTS listed   [2] pairs kept
// See doc/fix_neighlist_bonded.md.
#ifndef WETGRAN_FIX_NEIGHLIST_BONDED_H
#define WETGRAN_FIX_NEIGHLIST_BONDED_H

#include "fix.h"

namespace LAMMPS_NS {

class FixNeighlistBonded : public Fix {
public:
    FixNeighlistBonded(class LAMMPS *lmp, int narg, char **arg);

    virtual int setmask();
    virtual void init();
    virtual void setup_pre_force(int);
    virtual void pre_force(int);
    virtual double compute_vector(int);

private:
    void trim();

    double listed_, kept_;  // this rank's pairs at that build
};

} // namespace LAMMPS_NS

namespace Wetgran {
void installNeighlistBonded(LAMMPS_NS::LAMMPS *lmp);
}

#endif
