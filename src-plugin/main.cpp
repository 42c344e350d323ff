// The plugin-enabled `liggghts`: the stock LIGGGHTS driver (same command line, same output),
// linked with this package's models (their names registered during static initialization),
// the optimized contact variants compiled by this build (all of them, the library's own included,
// registered once LAMMPS exists: register_variants.h) and LIGGGHTS' generic contact model
// rebuilt to know our models.
//
// Two differences on purpose:
// - stdout is line-buffered. The stock binary's stdout is fully buffered when piped or
//   redirected, and Error::one() calls MPI_Abort, which kills the process before the buffer
//   (holding the ERROR line) is written.
// - LIGGGHTS' arrays are asked for transparent huge pages (startWithHugePages).
#include <mpi.h>
#include <unistd.h>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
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

// The pair loop reads the neighbours' rows in no order that 4 KiB pages serve well (the page
// table walks of the scattered loads, presumably: not measured); with transparent huge pages the
// same run is a percent or two faster (doc/performance.md, study 41a). The kernel gives them on
// request (its default, `madvise`), and glibc's malloc requests them only if GLIBC_TUNABLES
// holds glibc.malloc.hugetlb=1 when the process starts: so the launcher starts itself once more
// with it, unless it is set already (by the user or by that start), the kernel gives none, or
// WETGRAN_HUGEPAGES=0. If the exec fails, the run goes on without. (Before MPI_Init: mpirun's
// environment is kept; the process keeps its pid and its name.)
static void startWithHugePages(char **argv)
{
    const char *wanted = std::getenv("WETGRAN_HUGEPAGES");
    if (wanted && std::strcmp(wanted, "0") == 0) return;
    const char *tunables = std::getenv("GLIBC_TUNABLES");
    if (tunables && std::strstr(tunables, "glibc.malloc.hugetlb")) return;
    std::ifstream mode("/sys/kernel/mm/transparent_hugepage/enabled");
    std::string line;
    if (!std::getline(mode, line) || line.find("[never]") != std::string::npos) return;
    const std::string value =
        tunables && *tunables ? std::string(tunables) + ":glibc.malloc.hugetlb=1" : "glibc.malloc.hugetlb=1";
    if (setenv("GLIBC_TUNABLES", value.c_str(), 1) != 0) return;
    // The executable's own path, not /proc/self/exe: the kernel names the process after the file
    // exec'd, and ps, top, pkill and perf would see "exe" instead of "liggghts".
    char path[4096];
    const ssize_t length = readlink("/proc/self/exe", path, sizeof(path) - 1);
    if (length > 0) {
        path[length] = '\0';
        execv(path, argv);
    }
    execv("/proc/self/exe", argv);
}

int main(int argc, char **argv)
{
    startWithHugePages(argv);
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
