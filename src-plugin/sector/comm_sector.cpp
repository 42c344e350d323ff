#include "sector/comm_sector.h"

#include <algorithm>
#include <cstdio>

#include "atom.h"
#include "atom_vec.h"
#include "compute.h"
#include "domain.h"
#include "dump.h"
#include "error.h"
#include "fix.h"
#include "pair.h"
#include "sector/domain_sector.h"
#include "sector/fix_periodic_sector.h"

using namespace LAMMPS_NS;

CommSector::CommSector(LAMMPS *lmp, DomainSector *sectorDomain) : Comm(lmp), sectorDomain_(sectorDomain)
{
    std::fill(noShift_, noShift_ + 6, 0);
    // Grains near face 1 appear beyond face 2 (rotated by +angle), and the other way round.
    seam_[0].sign = +1;
    seam_[1].sign = -1;
}

FixPeriodicSector *CommSector::sector() const { return sectorDomain_->sector(); }

bool CommSector::active() const { return sectorDomain_->sector() != 0; }

double CommSector::ghostCutoff() const
{
    return std::max(cutghost[0], std::max(cutghost[1], cutghost[2]));
}

void CommSector::setup()
{
    Comm::setup();
    if (active()) sector()->checkGhostCutoff(ghostCutoff());
}

void CommSector::ensureBuffer(int count)
{
    const int need = std::max(std::max(maxforward, maxreverse), size_border) * count;
    if (need > maxsend) grow_send(need, 0);
}

void CommSector::rotateGhosts(const SeamSwap &swap, double **vec, int sign) const
{
    const Wetgran::SectorGeometry &g = sector()->geometry();
    for (int k = 0; k < swap.count; ++k) g.rotateVector(vec[swap.first + k], sign);
}

void CommSector::rotateImages(const SeamSwap &swap) const
{
    const Wetgran::SectorGeometry &g = sector()->geometry();
    double **x = atom->x;
    for (int k = 0; k < swap.count; ++k) g.rotatePoint(x[swap.first + k], swap.sign);
    if (ghost_velocity) {
        rotateGhosts(swap, atom->v, swap.sign);
        if (atom->omega_flag) rotateGhosts(swap, atom->omega, swap.sign);
    }
}

void CommSector::borders()
{
    Comm::borders();
    if (!active()) {
        seam_[0].count = seam_[1].count = 0;
        return;
    }
    const Wetgran::SectorGeometry &g = sector()->geometry();
    const double cut = ghostCutoff();
    AtomVec *avec = atom->avec;
    // Candidates: owned grains and the ghosts of the z swaps (so seam pairs across a z boundary
    // are found too), never the images of the other seam swap.
    const int candidates = atom->nlocal + atom->nghost;
    for (int s = 0; s < 2; ++s) {
        SeamSwap &swap = seam_[s];
        swap.send.clear();
        double **x = atom->x;
        for (int i = 0; i < candidates; ++i) {
            const bool near = swap.sign > 0 ? g.nearFace1(x[i], cut) : g.nearFace2(x[i], cut);
            if (near) swap.send.push_back(i);
        }
        swap.count = static_cast<int>(swap.send.size());
        swap.first = atom->nlocal + atom->nghost;
        ensureBuffer(swap.count);
        int *list = swap.send.empty() ? 0 : &swap.send[0];
        if (ghost_velocity) {
            avec->pack_border_vel(swap.count, list, buf_send, 0, noShift_);
            avec->unpack_border_vel(swap.count, swap.first, buf_send);
        } else {
            avec->pack_border(swap.count, list, buf_send, 0, noShift_);
            avec->unpack_border(swap.count, swap.first, buf_send);
        }
        atom->nghost += swap.count;
        rotateImages(swap);
    }
    // Neighbor binning does not clamp: an image beyond the box by more than the ghost cutoff
    // would be binned out of range.
    double **x = atom->x;
    for (int s = 0; s < 2; ++s) {
        for (int k = 0; k < seam_[s].count; ++k) {
            const double *p = x[seam_[s].first + k];
            for (int d = 0; d < 2; ++d) {
                if (p[d] < domain->boxlo[d] - cut || p[d] > domain->boxhi[d] + cut) {
                    char msg[256];
                    snprintf(msg, sizeof(msg), "fix periodic/sector: a seam image lies at (%g, %g), beyond the box by "
                             "more than the ghost cutoff %g m: the box must contain the whole sector", p[0], p[1], cut);
                    error->one(FLERR, msg);
                }
            }
        }
    }
    if (map_style) atom->map_set();
}

void CommSector::forward_comm(int dummy)
{
    Comm::forward_comm(dummy);
    if (!active()) return;
    AtomVec *avec = atom->avec;
    for (int s = 0; s < 2; ++s) {
        SeamSwap &swap = seam_[s];
        if (!swap.count) continue;
        if (ghost_velocity) {
            avec->pack_comm_vel(swap.count, &swap.send[0], buf_send, 0, noShift_);
            avec->unpack_comm_vel(swap.count, swap.first, buf_send);
        } else {
            avec->pack_comm(swap.count, &swap.send[0], buf_send, 0, noShift_);
            avec->unpack_comm(swap.count, swap.first, buf_send);
        }
        rotateImages(swap);
    }
}

void CommSector::reverse_comm()
{
    if (active()) {
        AtomVec *avec = atom->avec;
        for (int s = 1; s >= 0; --s) {
            SeamSwap &swap = seam_[s];
            if (!swap.count) continue;
            // Forces and torques on an image act on its owner in the owner's frame.
            rotateGhosts(swap, atom->f, -swap.sign);
            if (atom->torque_flag) rotateGhosts(swap, atom->torque, -swap.sign);
            avec->pack_reverse(swap.count, swap.first, buf_send);
            avec->unpack_reverse(swap.count, &swap.send[0], buf_send);
        }
    }
    Comm::reverse_comm();
}

template <class Client> void CommSector::forwardSeam(Client *client)
{
    if (!active()) return;
    for (int s = 0; s < 2; ++s) {
        SeamSwap &swap = seam_[s];
        if (!swap.count) continue;
        client->pack_comm(swap.count, &swap.send[0], buf_send, 0, noShift_);
        client->unpack_comm(swap.count, swap.first, buf_send);
    }
}

template <class Client> void CommSector::reverseSeam(Client *client)
{
    if (!active()) return;
    for (int s = 1; s >= 0; --s) {
        SeamSwap &swap = seam_[s];
        if (!swap.count) continue;
        client->pack_reverse_comm(swap.count, swap.first, buf_send);
        client->unpack_reverse_comm(swap.count, &swap.send[0], buf_send);
    }
}

// The seam swaps come after LIGGGHTS' swaps: last forward, first reverse.
void CommSector::forward_comm_pair(Pair *pair) { Comm::forward_comm_pair(pair); forwardSeam(pair); }
void CommSector::reverse_comm_pair(Pair *pair) { reverseSeam(pair); Comm::reverse_comm_pair(pair); }
void CommSector::forward_comm_fix(Fix *fix) { Comm::forward_comm_fix(fix); forwardSeam(fix); }
void CommSector::reverse_comm_fix(Fix *fix) { reverseSeam(fix); Comm::reverse_comm_fix(fix); }
void CommSector::forward_comm_variable_fix(Fix *fix) { Comm::forward_comm_variable_fix(fix); forwardSeam(fix); }
void CommSector::reverse_comm_variable_fix(Fix *fix) { reverseSeam(fix); Comm::reverse_comm_variable_fix(fix); }
void CommSector::forward_comm_compute(Compute *compute) { Comm::forward_comm_compute(compute); forwardSeam(compute); }
void CommSector::reverse_comm_compute(Compute *compute) { reverseSeam(compute); Comm::reverse_comm_compute(compute); }
void CommSector::forward_comm_dump(Dump *dump) { Comm::forward_comm_dump(dump); forwardSeam(dump); }
void CommSector::reverse_comm_dump(Dump *dump) { reverseSeam(dump); Comm::reverse_comm_dump(dump); }
