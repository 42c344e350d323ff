#include "sector/install_sector.h"

#include "lammps.h"
#include "run_time_styles.h"
#include "sector/comm_sector.h"
#include "sector/domain_sector.h"
#include "sector/fix_periodic_sector.h"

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
    Wetgran::addFixStyle(lmp, "periodic/sector", &createFixPeriodicSector);
}
