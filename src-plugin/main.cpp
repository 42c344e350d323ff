// The plugin-enabled `liggghts`: the stock LIGGGHTS driver (same command line, same output),
// linked with this package's models (their names registered during static initialization),
// the optimized contact variants compiled by this build (all of them, the library's own included,
// registered once LAMMPS exists: register_variants.h) and LIGGGHTS' generic contact model
// rebuilt to know our models.
//
// One difference on purpose: stdout is line-buffered. The stock binary's stdout is fully
// buffered when piped or redirected, and Error::one() calls MPI_Abort, which kills the process
// before the buffer (holding the ERROR line) is written.
#include <mpi.h>
#include <csignal>
#include <cstdio>
#include <cstring>
#include "lammps.h"
#include "input.h"
#include "signal_handling.h"
#include "register_generic.h"
#include "register_variants.h"
#include "sector/install_sector.h"
#include "integrate/fix_nve_sphere_gravity.h"
#include "liquid/compute_liquid_migration.h"
#include "liquid/fix_liquid_migration.h"
#include "neighlist/fix_neighlist_bonded.h"

int main(int argc, char **argv)
{
    std::setvbuf(stdout, NULL, _IOLBF, 0);
    std::setvbuf(stderr, NULL, _IONBF, 0);

    // As LIGGGHTS' own main(): SIGINT/SIGTERM ask for a clean stop, SIGUSR1 for a restart file.
    struct sigaction stop_action, usr1_action;
    std::memset(&stop_action, 0, sizeof(stop_action));
    std::memset(&usr1_action, 0, sizeof(usr1_action));
    stop_action.sa_handler = LAMMPS_NS::SignalHandler::int_handler;
    sigaction(SIGINT, &stop_action, NULL);
    sigaction(SIGTERM, &stop_action, NULL);
    usr1_action.sa_handler = LAMMPS_NS::SignalHandler::usr1_handler;
    sigaction(SIGUSR1, &usr1_action, NULL);

    MPI_Init(&argc, &argv);
    LAMMPS_NS::LAMMPS *lammps = new LAMMPS_NS::LAMMPS(argc, argv, MPI_COMM_WORLD);
    Wetgran::registerOptimizedVariants();
    Wetgran::installGenericContactModel();
    Wetgran::installSector(lammps);
    Wetgran::installLiquidMigration(lammps);
    Wetgran::installComputeLiquidMigration(lammps);
    Wetgran::installNeighlistBonded(lammps);
    Wetgran::installNveSphereGravity(lammps);
    lammps->input->file();
    delete lammps;
    MPI_Finalize();
    return 0;
}
