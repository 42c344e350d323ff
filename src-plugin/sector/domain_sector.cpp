#include "sector/domain_sector.h"
#include "sector/fix_periodic_sector.h"

using namespace LAMMPS_NS;

void DomainSector::pbc()
{
    Domain::pbc();
    if (sector_) sector_->wrapOwnedGrains();
}
