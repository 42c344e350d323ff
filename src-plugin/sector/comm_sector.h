// LIGGGHTS' Comm with two extra "seam swaps" for an angular periodic sector. After LIGGGHTS'
// own swaps (processor grid 1 x 1 x N: along the axis only), the grains within the ghost cutoff
// of one face, owned or ghosts from the z swaps, are copied on the same rank as ghosts beyond the
// other face, rotated by the sector angle. Forward communication re-copies and re-rotates them;
// reverse communication rotates their forces and torques back before adding them to the owners.
// Pair, fix, compute and dump communication include the seam swaps (their per-atom values are
// copied as they are: correct for scalars, see doc/periodic_sector.md).
// Without an attached sector it is LIGGGHTS' Comm.
#ifndef WETGRAN_COMM_SECTOR_H
#define WETGRAN_COMM_SECTOR_H

#include <vector>
#include "comm.h"

namespace LAMMPS_NS {

class DomainSector;

class CommSector : public Comm {
public:
    // The attached sector is looked up through the domain, which outlives every fix (LIGGGHTS
    // deletes comm before the fixes).
    CommSector(LAMMPS *lmp, DomainSector *sectorDomain);

    // Largest ghost cutoff of the current setup (valid after setup()).
    double ghostCutoff() const;
    int seamGhosts() const { return seam_[0].count + seam_[1].count; }

    virtual void setup();
    virtual void borders();
    virtual void forward_comm(int dummy = 0);
    virtual void reverse_comm();
    virtual void forward_comm_pair(class Pair *);
    virtual void reverse_comm_pair(class Pair *);
    virtual void forward_comm_fix(class Fix *);
    virtual void reverse_comm_fix(class Fix *);
    virtual void forward_comm_variable_fix(class Fix *);
    virtual void reverse_comm_variable_fix(class Fix *);
    virtual void forward_comm_compute(class Compute *);
    virtual void reverse_comm_compute(class Compute *);
    virtual void forward_comm_dump(class Dump *);
    virtual void reverse_comm_dump(class Dump *);

private:
    // One seam swap: the grains `send` are imaged, rotated by sign * angle, as the ghosts
    // first .. first + count - 1.
    struct SeamSwap {
        int sign;
        std::vector<int> send;
        int first;
        int count;
        SeamSwap() : sign(0), first(0), count(0) {}
    };

    bool active() const;
    class FixPeriodicSector *sector() const;
    void rotateGhosts(const SeamSwap &swap, double **vec, int sign) const;
    void rotateImages(const SeamSwap &swap) const;
    void ensureBuffer(int count);
    template <class Client> void forwardSeam(Client *client);
    template <class Client> void reverseSeam(Client *client);

    DomainSector *sectorDomain_;
    SeamSwap seam_[2];
    int noShift_[6];
};

} // namespace LAMMPS_NS

#endif
