#include "sector/install_sector.h"

#include <map>
#include <string>

#include "lammps.h"
#include "modify.h"
#include "sector/comm_sector.h"
#include "sector/domain_sector.h"
#include "sector/fix_periodic_sector.h"

namespace {

// Modify keeps its fix styles in a private map filled from the compiled-in style_fix.h. Naming a
// private member is allowed in an explicit template instantiation; the friend function below
// hands the member pointer out, so one style can be added without patching the library.
typedef LAMMPS_NS::Fix *(*FixCreator)(LAMMPS_NS::LAMMPS *, int, char **);
typedef std::map<std::string, FixCreator> *LAMMPS_NS::Modify::*FixMapMember;

struct FixMapTag {
    friend FixMapMember fixMapMember(FixMapTag);
};

template <FixMapMember Member> struct ExposeFixMap {
    friend FixMapMember fixMapMember(FixMapTag) { return Member; }
};
template struct ExposeFixMap<&LAMMPS_NS::Modify::fix_map>;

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
    std::map<std::string, FixCreator> *fixMap = lmp->modify->*fixMapMember(FixMapTag());
    (*fixMap)["periodic/sector"] = &createFixPeriodicSector;
}
