// fix liquid/migration: the grains' liquid, for cohesion willett/migration.
//
//   fix ID group liquid/migration film_fraction f_1 ... f_N
//
// f_t: initial film volume of a grain of atom type t as a fraction of the grain's own volume
// (>= 0; walls' types take 0). A grain gets it the first time the fix sees it (at the first run
// for the grains present, at insertion for the others), unless the deck set its film before
// (`set ... property/atom liquidFilm V`, m^3).
//
// Per grain (dumpable, restart files keep them): f_liquidFilm (free liquid, m^3),
// f_liquidBridges (the grain's contributions to its bridges, m^3). Global vector, for thermo:
//   [1] total liquid, films + bridges [m^3]   [2] in films [m^3]   [3] in bridges [m^3]
//   [4] bridges (pairs and walls)              [5] ruptures since the fix was defined
//   [6] liquid of bridges that ended without a rupture (LIGGGHTS dropped the contact; it went
//       back to the films) since the fix was defined [m^3]: 0 up to round-off when the
//       contact distance follows every bridge.
//
// Each step the contact models record per grain (owned grains only) what the grain's live
// bridges hold of its own liquid, what its ruptured bridges move between the two grains, and
// what its new bridges ask for; at the end of the step the fix settles every grain's account
// (laws/liquid_migration.h), then, before the next step's forces, sends films and share scales
// to the ghosts. See doc/cohesion_willett_migration.md.
#ifndef WETGRAN_FIX_LIQUID_MIGRATION_H
#define WETGRAN_FIX_LIQUID_MIGRATION_H

#include <vector>
#include "fix.h"

namespace LAMMPS_NS {

class FixLiquidMigration : public Fix {
public:
    FixLiquidMigration(class LAMMPS *lmp, int narg, char **arg);

    virtual int setmask();
    virtual void post_create();
    virtual void init();
    virtual void setup_pre_force(int);
    virtual void pre_force(int);
    virtual void end_of_step();
    virtual double compute_vector(int);
    // The global vector at once ([1]..[6] above), with one reduction over the ranks.
    static const int kTotals = 6;
    void totals(double out[kTotals]);
    virtual void write_restart(FILE *fp);
    virtual void restart(char *buf);
    virtual int pack_comm(int n, int *list, double *buf, int pbc_flag, int *pbc);
    virtual void unpack_comm(int n, int first, double *buf);

    // What one step's contacts record for one owned grain (one cache line per grain: a contact
    // touches one line per side).
    struct GrainStepSums {
        double live;      // own liquid in live bridges
        double transfer;  // rupture transfers (laws::ruptureTransfer)
        double demand;    // shares asked by new bridges
        double ruptured;  // own liquid of ruptured bridges
        double bridges;   // live bridges (1/2 per grain and copy of a pair, 1 at a wall)
        double ruptures;  // ruptures (likewise)
    };

    // For the contact models, valid between pre_force and end_of_step; indexed by local atom.
    const double *film() const { return film_; }    // owned and ghosts
    const double *scale() const { return scale_; }  // owned and ghosts
    GrainStepSums *step() { return &step_[0]; }     // owned
    // Steps run with this fix (setup excluded, restart files keep it): a bridge records the
    // pass in which its contact model last saw it, so that one LIGGGHTS stopped calling (its
    // liquid went back to the films) is not taken as live when it is seen again.
    double passes() const { return passes_; }

private:
    class FixPropertyAtom *perAtom(const char *name, const char *restart, const char *value);
    void fetchArrays();
    void prepareStep();
    void initialiseFilms();

    std::vector<double> filmFraction_;  // per atom type, index 0 unused
    class FixPropertyAtom *filmFix_, *scaleFix_, *committedFix_;
    double *film_, *scale_, *committed_;
    std::vector<GrainStepSums> step_;
    double passes_;
    double rupturesTotal_, droppedTotal_;  // this rank's sums since the fix was defined
};

} // namespace LAMMPS_NS

namespace Wetgran {
void installLiquidMigration(LAMMPS_NS::LAMMPS *lmp);
}

#endif
