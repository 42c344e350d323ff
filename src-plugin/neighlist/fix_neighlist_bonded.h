// fix neighlist/bonded: the pair style's neighbour list cut to the pairs that can interact before
// the next rebuild, for cohesion styles whose forces beyond contact need a bond formed at contact
// (willett/capillary, linear/irreversible).
//
//   fix ID all neighlist/bonded [inner_skin S [inner_steps N]]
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
// inner_skin S (a length, 0 < S <= the neighbour skin): the same cut with skin S, kept as a list
// of places in LIGGGHTS' list (InnerList) that the fused pair loop walks instead of the whole
// list, made anew whenever a grain has moved S/2 since it was made (and at each rebuild). So
// LIGGGHTS' list can take a thick skin and be rebuilt rarely, while the pair loop sees what a
// thin one would hold. The same trajectory again, bit for bit.
//
// inner_steps N (>= 0, default 0): each grain's share b of the inner skin is what it travels in N
// steps at its speed when the list is made, if that is more than S/2 (at most half the
// neighbour skin); a pair is kept within a gap of b_i + b_j and the list is made anew once a
// grain has moved its own b. A few fast grains then no longer make the list anew for all.
//
// Global vector (thermo: f_ID[1] ... f_ID[4]), summed over the ranks:
//   [1] pairs LIGGGHTS listed at its last rebuild   [2] pairs kept
//   [3] pairs in the inner list at its last making  [4] inner lists made in this run
// See doc/fix_neighlist_bonded.md.
#ifndef WETGRAN_FIX_NEIGHLIST_BONDED_H
#define WETGRAN_FIX_NEIGHLIST_BONDED_H

#include <vector>

#include "fix.h"

namespace LAMMPS_NS {

class NeighList;

// For owned grain i: count[i] places jj in its row of LIGGGHTS' list, ascending, from
// places[start[i]].
struct InnerList {
    std::vector<int> start, count, places;
};

class FixNeighlistBonded : public Fix {
public:
    FixNeighlistBonded(class LAMMPS *lmp, int narg, char **arg);

    virtual int setmask();
    virtual void init();
    virtual void setup_pre_force(int);
    virtual void pre_force(int);
    virtual double compute_vector(int);

    // The inner list for `list` at this step; NULL without inner_skin, or if it was not checked
    // for this step (then the whole list is to be walked).
    const InnerList *innerList(const NeighList *list) const;

private:
    NeighList *historyOf(NeighList *list);
    void trim();
    void makeInner();
    bool movedItsShare() const;
    void setShares(int nall);

    double listed_, kept_;  // this rank's pairs at that build
    double innerSkin_;      // 0: no inner list
    double innerSteps_;     // inner_steps: a fast grain's share of the skin, in steps of its travel (0: S/2)
    bool touchingFirst_;    // touching_first yes: each grain's touching pairs first in its row (trim)
    std::vector<int> laterNeighbours_, laterFlags_;  // trim: a grain's pairs that go after its contacts
    std::vector<double> laterValues_;
    InnerList inner_;
    const NeighList *innerOf_;
    bigint innerStep_;              // the step the inner list was last made or checked for
    std::vector<double> innerX_;    // the positions of this rank's grains (owned, ghosts) when it was made
    std::vector<double> innerShare_, innerTrigger_;  // per grain: its share b of the skin, (b (1 - 1e-6))^2
    double innerPairs_, innerMade_;
};

} // namespace LAMMPS_NS

namespace Wetgran {
void installNeighlistBonded(LAMMPS_NS::LAMMPS *lmp);
}

#endif
