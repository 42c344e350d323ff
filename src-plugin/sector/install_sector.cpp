#include "sector/install_sector.h"

#include <map>
#include <string>

#include "lammps.h"
#include "modify.h"
#include "sector/comm_sector.h"
#include "sector/domain_sector.h"
#include "sector/fix_periodic_sector.h"
#include "sector/library_access.h"

namespace {
typedef LAMMPS_NS::Fix *(*FixCreator)(LAMMPS_NS::LAMMPS *, int, char **);
typedef std::map<std::string, FixCreator> FixMap;
} // namespace

// Modify keeps its fix styles in a private map filled from the compiled-in style_fix.h: the one
// way to add a style without rebuilding the library.
namespace Wetgran {
namespace LibraryAccess {
WETGRAN_MEMBER_TAG(ModifyFixMap, LAMMPS_NS::Modify, FixMap *, fix_map)
}
} // namespace Wetgran

namespace {

LAMMPS_NS::Fix *createFixPeriodicSector(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg)
{
    return new LAMMPS_NS::FixPeriodicSector(lmp, narg, arg);
}

} // namespace

void Wetgran::installSector(LAMMPS_NS::LAMMPS *lmp)
{
    delete lmp->domain;
    LAMMPS_NS::DomainSector *domain = new LAMMPS_NS::DomainSector(lmp);
    lmp->domain = domain;
    delete lmp->comm;
    lmp->comm = new LAMMPS_NS::CommSector(lmp, domain);
    FixMap *fixMap = lmp->modify->*member(LibraryAccess::ModifyFixMap());
    (*fixMap)["periodic/sector"] = &createFixPeriodicSector;
}
