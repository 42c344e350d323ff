// fix periodic/sector: an angular periodic boundary about an axis parallel to z.
//
//   fix ID all periodic/sector axis z center cx cy start A angle B inner R
//       [zbalance yes|no|work] [map_history yes|no]
//
// Grains leaving through one face re-enter through the other with position, velocity, angular
// velocity and the vector parts of their contact history (pair and primitive-wall tangential
// springs, rolling torques) rotated by the sector angle; contacts across the seam are computed
// with rotated ghost images (CommSector). Needs this package's `liggghts` (it installs
// DomainSector and CommSector at start-up). See doc/periodic_sector.md.
#ifdef FIX_CLASS
// Registered at run time in main.cpp (the packaged LIGGGHTS has no plugin fix list).
#else

#ifndef WETGRAN_FIX_PERIODIC_SECTOR_H
#define WETGRAN_FIX_PERIODIC_SECTOR_H

#include <vector>
#include "fix.h"
#include "sector/sector_geometry.h"

namespace LAMMPS_NS {

class FixPeriodicSector : public Fix {
public:
    FixPeriodicSector(class LAMMPS *lmp, int narg, char **arg);
    virtual ~FixPeriodicSector();

    virtual int setmask();
    virtual void init();
    virtual void setup_pre_exchange();
    virtual void pre_exchange();
    virtual double compute_scalar();
    virtual void write_restart(FILE *fp);
    virtual void restart(char *buf);

    // Called by DomainSector::pbc(): map owned grains that left the sector through the other face.
    void wrapOwnedGrains();
    // Called by CommSector::setup(): stop before any step when the ghost band is too wide.
    void checkGhostCutoff(double cutghost);

    const Wetgran::SectorGeometry &geometry() const { return *geometry_; }

private:
    struct WallHistory {
        class FixPropertyAtom *values;
        std::vector<int> vectorOffsets;
    };
    // fix move rotate about the sector's axis: its reference positions turn with the grains.
    struct RotatingGroup {
        class FixMove *fix;
        int groupbit;
    };

    void parse(int narg, char **arg);
    bool yesNo(const char *key, const char *value, const char *allowed = "yes or no");
    void setGeometry(double cx, double cy, double start, double angle, double rInner);
    void checkSetup();
    void collectHistoryLayouts();
    void collectPrescribedMotions();
    void rotateGrain(int i, int sign);
    void startMeasuring();

    Wetgran::SectorGeometry *geometry_;
    bool mapHistory_;
    bool zbalance_, zbalanceWork_;   // slabs at equal counts at each run start; and by measured work
    bool warned_, balanceReported_, workReported_;   // each note once per fix, not at every run
    // Re-cutting the slabs at equal measured work (pre_exchange): the step from which the next
    // re-neighbouring does it, and this rank's clocks (wall, pair, neighbour, comm, output) when
    // the measuring interval began.
    bigint nextBalance_;
    bool measuring_;
    double clock0_[5];
    double crossings_;   // seam crossings of grains owned here, since the fix was defined

    class FixContactHistory *pairHistory_;
    std::vector<int> pairVectorOffsets_;
    std::vector<WallHistory> wallHistories_;
    std::vector<RotatingGroup> rotatingGroups_;
};

} // namespace LAMMPS_NS

#endif
#endif
