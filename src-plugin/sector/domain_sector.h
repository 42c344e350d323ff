// LIGGGHTS' Domain with an optional angular periodic sector: after the box's own periodic
// wrapping, grains that left the sector are mapped through the other face (the work is done by
// the attached fix periodic/sector). Without an attached sector it is LIGGGHTS' Domain.
#ifndef WETGRAN_DOMAIN_SECTOR_H
#define WETGRAN_DOMAIN_SECTOR_H

#include "domain.h"

namespace LAMMPS_NS {

class FixPeriodicSector;

class DomainSector : public Domain {
public:
    explicit DomainSector(LAMMPS *lmp) : Domain(lmp), sector_(0) {}

    void attach(FixPeriodicSector *sector) { sector_ = sector; }
    void detach(FixPeriodicSector *sector) { if (sector_ == sector) sector_ = 0; }
    FixPeriodicSector *sector() const { return sector_; }

    virtual void pbc();

private:
    FixPeriodicSector *sector_;
};

} // namespace LAMMPS_NS

#endif
