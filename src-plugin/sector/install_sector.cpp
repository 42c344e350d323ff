#include "sector/install_sector.h"

#include "lammps.h"
#include "run_time_styles.h"
#include "sector/comm_sector.h"
#include "sector/domain_sector.h"
#include "sector/fix_periodic_sector.h"

void Wetgran::installSector(LAMMPS_NS::LAMMPS *lmp)
{
    delete lmp->domain;
    LAMMPS_NS::DomainSector *domain = new LAMMPS_NS::DomainSector(lmp);
    lmp->domain = domain;
    delete lmp->comm;
    lmp->comm = new LAMMPS_NS::CommSector(lmp, domain);
    Wetgran::addFixStyle(lmp, "periodic/sector", &Wetgran::createFix<LAMMPS_NS::FixPeriodicSector>);
}
