// compute liquid/migration: the liquid of fix liquid/migration as a global vector, for thermo.
//
//   compute ID all liquid/migration
//
// c_ID[1] total liquid, films + bridges [m^3]   c_ID[2] in films [m^3]   c_ID[3] in bridges [m^3]
// c_ID[4] bridges   c_ID[5] ruptures since the fix was defined
// c_ID[6] liquid of bridges that ended without a rupture since the fix was defined [m^3]
// (the same numbers as f_<fix ID>[1..6]; doc/cohesion_willett_migration.md).
#ifndef WETGRAN_COMPUTE_LIQUID_MIGRATION_H
#define WETGRAN_COMPUTE_LIQUID_MIGRATION_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeLiquidMigration : public Compute {
public:
    ComputeLiquidMigration(class LAMMPS *lmp, int &iarg, int narg, char **arg);
    virtual ~ComputeLiquidMigration();
    virtual void init();
    virtual void compute_vector();

private:
    class FixLiquidMigration *liquid_;
};

} // namespace LAMMPS_NS

namespace Wetgran {
void installComputeLiquidMigration(LAMMPS_NS::LAMMPS *lmp);
}

#endif
