#include "liquid/compute_liquid_migration.h"

#include "error.h"
#include "lammps.h"
#include "liquid/fix_liquid_migration.h"
#include "modify.h"
#include "run_time_styles.h"
#include "update.h"

using namespace LAMMPS_NS;

ComputeLiquidMigration::ComputeLiquidMigration(LAMMPS *lmp, int &iarg, int narg, char **arg) :
    Compute(lmp, iarg, narg, arg),
    liquid_(NULL)
{
    if (narg != 3) error->all(FLERR, "compute liquid/migration takes no arguments: 'compute ID all liquid/migration'");
    vector_flag = 1;
    size_vector = FixLiquidMigration::kTotals;
    extvector = 0;
    vector = new double[FixLiquidMigration::kTotals];
}

ComputeLiquidMigration::~ComputeLiquidMigration()
{
    delete[] vector;
}

void ComputeLiquidMigration::init()
{
    liquid_ = dynamic_cast<FixLiquidMigration *>(modify->find_fix_style("liquid/migration", 0));
    if (!liquid_)
        error->all(FLERR, "compute liquid/migration reports the liquid of fix liquid/migration: define that fix first");
}

void ComputeLiquidMigration::compute_vector()
{
    invoked_vector = update->ntimestep;
    liquid_->totals(vector);
}

void Wetgran::installComputeLiquidMigration(LAMMPS *lmp)
{
    addComputeStyle(lmp, "liquid/migration", &createCompute<ComputeLiquidMigration>);
}
