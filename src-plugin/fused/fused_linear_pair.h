// pair_style gran model hooke/stiffness tangential history [cohesion C] with surface default and
// no rolling friction, in one loop written for it (doc/fused_pair_loop.md).
//
// LIGGGHTS' generic pair loop (pair_gran_base.h) fills a 60-field SurfacesIntersectData and two
// ForceData for every listed pair and calls five sub-models through it: in the paper cell's steady
// shear that is ~270 instructions per listed pair before any force is computed, and ~320 more per
// contact in the normal and tangential models (bench/notes/work_count.md). This loop reads the
// same coefficient tables and settings, keeps the same contact history (the sub-models are those
// of LIGGGHTS' own ContactModel, which it wraps), and does the same floating-point operations in
// the same order, so that trajectories are the same to the last bit (tests/decks/test_fused_loop.py);
// it only skips the bookkeeping. Cohesion models (ours) are called through the data LIGGGHTS would
// hand them. With cohesion, each pair's force is LIGGGHTS' to the bit but, unless
// `fused_list_order on`, a block's bridges on the gap are added to the grains before its contacts
// (flushBlock), so each grain's sum is rounded in another order.
//
// Everything it does not do itself runs LIGGGHTS' own loop, in the same step: the energy and
// heat-tracking settings, multicontact, rigid bodies, inserted streams, contact-force storage,
// and the extra pass of compute pair/gran/local. `fused_loop off` in the pair style always runs it.
#ifndef WETGRAN_FUSED_LINEAR_PAIR_H
#define WETGRAN_FUSED_LINEAR_PAIR_H

#include <cmath>
#include <string>
#include <vector>

#include "contact_models.h"
#include "fused/cohesion_lanes.h"
#include "fused/contact_block.h"
// The packaged fix_insert_stream_predefined.h (a premium stub that pair_gran_base.h includes)
// derives from FixInsertStream without including its header.
#include "fix_insert_stream.h"
#include "neighlist/fix_neighlist_bonded.h"
#include "pair_gran_base.h"
#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"

namespace Wetgran {

// The linear spring-dashpot and Coulomb slider's coefficients and switches, read from LIGGGHTS'
// NormalModel<HOOKE_STIFFNESS> and TangentialModel<TANGENTIAL_HISTORY> (register_fused_pairs.cpp).
struct LinearContactSetup {
    double **kn, **kt, **gamman, **gammat, **mu;
    bool tangentialDamping, absoluteDamping, limitForce;
    bool energyTracking;  // computeElasticPotential, computeDissipatedEnergy, heating_*: not fused
    int shearOffset;      // of shearx, sheary, shearz in the contact history
};

// Per type pair (index a * (ntypes + 1) + b), flat: what the models compute from the tables per
// contact, k / nktv2p, and the damping and friction coefficients.
struct LinearTypeTables {
    int ntypes;
    std::vector<double> knScaled, ktScaled, gamman, gammat, mu;
    void fill(const LinearContactSetup &setup, int ntypes, double nktv2p)
    {
        this->ntypes = ntypes;
        const int n = (ntypes + 1) * (ntypes + 1);
        knScaled.assign(n, 0.0); ktScaled.assign(n, 0.0);
        gamman.assign(n, 0.0); gammat.assign(n, 0.0); mu.assign(n, 0.0);
        for (int a = 1; a <= ntypes; ++a)
            for (int b = 1; b <= ntypes; ++b) {
                const int k = a * (ntypes + 1) + b;
                // The same division the normal model does per contact: the same quotient.
                knScaled[k] = setup.kn[a][b] / nktv2p;
                ktScaled[k] = setup.kt[a][b] / nktv2p;
                gamman[k] = setup.gamman[a][b];
                gammat[k] = setup.gammat[a][b];
                mu[k] = setup.mu[a][b];
            }
    }
};

// What the pairs of a pass read: the grains' arrays (x, v, omega as one block each, row j at
// 3 j: see FusedLinearPair::flatRows), the type tables and the run's switches.
struct PassData {
    const double *x, *v, *omega, *radius, *rmass, *mass;
    const int *type, *mask;
    const double *knTable, *ktTable, *gammanTable, *gammatTable, *muTable;
    int typeStride, freezeBit, shearOffset, dnum, nlocal, newtonPair;
    bool absoluteDamping, tangentialDamping, limitForce, updateHistory;
    double dt;
    double closeFactor;  // the generic loop's test, (factor^2 * radsum) * radsum, in its order
};

// Grain i of a pass: where it is, and its neighbours with their contact flags and history.
struct PassGrain {
    int i, itype, jnum;
    double x0, x1, x2, radi;
    const int *jlist;
    const int *places;  // the places in jlist to visit, ascending (an inner list); NULL: all
    int *flags;         // NULL before the first neighbour list, as in LIGGGHTS' loop
    double *history;
};

// Access: how to reach the sub-models of LIGGGHTS' generic style for one variant
// (register_fused_pairs.cpp). Access::Generic is PairStyles::Granular<ContactModel<Style> >, which
// owns the sub-models and is the fallback; Access::model(), ::cohesion() and ::setup() read it.
template <typename Access>
class FusedLinearPair : public LIGGGHTS::PairStyles::IGranularPairStyle, private LAMMPS_NS::Pointers {
public:
    typedef LIGGGHTS::ContactModels::SurfacesIntersectData SurfacesIntersectData;
    typedef LIGGGHTS::ContactModels::ForceData ForceData;
    typedef typename Access::Generic Generic;
    typedef typename Access::Cohesion CohesionModel;
    typedef typename Access::Lanes Lanes;
    static const bool HAS_COHESION = Access::HAS_COHESION;

    FusedLinearPair(LAMMPS_NS::LAMMPS *lmp, LAMMPS_NS::PairGran *parent, int64_t hash)
        : LAMMPS_NS::Pointers(lmp), generic_(lmp, parent, hash), forceRows_(NULL), torqueRows_(NULL), fused_(true),
          listOrder_(false), announced_(false), bondedList_(NULL), setup_(), maxType_(0)
    {
        block_.n = 0;
        gap_.n = 0;
        order_.n = 0;
    }

    // LIGGGHTS' own settings parse, with two keywords more: fused_loop on/off and
    // fused_list_order on/off.
    void settings(int nargs, char **args, LIGGGHTS::IContactHistorySetup *hsetup)
    {
        for (int k = 0; k + 1 < nargs; ++k) {
            const std::string key = args[k], value = args[k + 1];
            if ((key == "fused_loop" || key == "fused_list_order") && value != "on" && value != "off")
                error->all(FLERR, ("pair_style gran: " + key + " must be on or off (got '" + value + "')").c_str());
        }
        ::Settings parsed(lmp);
        Access::model(generic_).registerSettings(parsed);
        parsed.registerOnOff("fused_loop", fused_, true);
        parsed.registerOnOff("fused_list_order", listOrder_, false);
        const bool ok = parsed.parseArguments(nargs, args);
        Access::model(generic_).postSettings(hsetup);
        if (!ok) error->all(FLERR, parsed.error_message.c_str());
    }

    void init_granular()
    {
        generic_.init_granular();
        setup_ = Access::setup(generic_);
        // The registry's tables reach the largest type in use (PropertyRegistry::max_type, a
        // collective call: once per run), not ntypes.
        maxType_ = force->registry.max_type();
        lanes_.connect(Access::cohesion(generic_));
        // The inner list of fix neighlist/bonded inner_skin, if the deck has one (innerList()
        // says per pass whether it holds for this step's list).
        bondedList_ = dynamic_cast<LAMMPS_NS::FixNeighlistBonded *>(modify->find_fix_style("neighlist/bonded", 0));
        announce();
    }

    void write_restart_settings(FILE *fp) { generic_.write_restart_settings(fp); }
    void read_restart_settings(FILE *fp, int64_t hashcode) { generic_.read_restart_settings(fp, hashcode); }
    int get_history_offset(const std::string hname) { return generic_.get_history_offset(hname); }
    double stressStrainExponent() { return generic_.stressStrainExponent(); }
    int64_t hashcode() { return generic_.hashcode(); }
    bool contact_match(const std::string mtype, const std::string model) { return generic_.contact_match(mtype, model); }

    void compute_force(LAMMPS_NS::PairGran *pg, int eflag, int vflag, int addflag)
    {
        if (fusable(pg, addflag)) fusedPass(pg, eflag, vflag);
        else generic_.compute_force(pg, eflag, vflag, addflag);
    }

private:
    // Says once which loop runs, on rank 0's screen and log.
    void announce()
    {
        if (announced_ || comm->me != 0) return;
        announced_ = true;
        const char *loop = !fused_ ? "LIGGGHTS' own pair loop (fused_loop off)"
            : setup_.energyTracking ? "LIGGGHTS' own pair loop (energy or heat tracking is on)"
            : "the fused pair loop";
        const char *format = "pair_style gran model hooke/stiffness tangential history cohesion %s: %s "
                             "(doc/fused_pair_loop.md)\n";
        if (screen) fprintf(screen, format, Access::cohesionName(), loop);
        if (logfile) fprintf(logfile, format, Access::cohesionName(), loop);
    }

    // What the fused pass does not do itself goes to LIGGGHTS' loop (see the top of this file).
    bool fusable(LAMMPS_NS::PairGran *pg, int addflag)
    {
        return fused_ && !setup_.energyTracking && pg->computeflag() && !(addflag && pg->cpl())
            && pg->listgranhistory && !pg->storeSumDelta() && !pg->fr_pair()
            && !pg->store_sum_normal_force() && !pg->storeContactForces()
            && !pg->storeContactForcesStress() && atom->sphere_flag && !atom->shapetype_flag
            && modify->n_fixes_style("insert/stream/predefined") == 0;
    }

    // (torque NULL: the pair has none, and its zeros are not added.)
    static void addForces(double relax, double *f, double *torque, const ForceData &forces)
    {
        for (int k = 0; k < 3; ++k) f[k] += relax * forces.delta_F[k];
        if (torque)
            for (int k = 0; k < 3; ++k) torque[k] += relax * forces.delta_torque[k];
    }

    void applyPair(LAMMPS_NS::PairGran *pg, int i, int j, int nlocal, int newtonPair, const double *delta,
                   const ForceData &iForces, const ForceData &jForces, bool withTorque = true)
    {
        double *const f = forceRows_;
        double *const torque = torqueRows_;
        addForces(pg->relax(i), &f[3 * i], withTorque ? &torque[3 * i] : NULL, iForces);
        if (newtonPair || j < nlocal)
            addForces(pg->relax(j), &f[3 * j], withTorque ? &torque[3 * j] : NULL, jForces);
        if (pg->evflag)
            pg->ev_tally_xyz(i, j, nlocal, newtonPair, 0.0, 0.0, iForces.delta_F[0], iForces.delta_F[1],
                             iForces.delta_F[2], delta[0], delta[1], delta[2]);
    }

    void fusedPass(LAMMPS_NS::PairGran *pg, int eflag, int vflag);
    // A pair on the gap: a bridge pulls along the line of centres, without torque (Willett's
    // lanes and model), so only the forces are added unless the model gave a torque. Skipping the
    // zeros changes no sum (x + 0.0 is x) and saves two rows of the scattered torque array.
    void applyGapPair(LAMMPS_NS::PairGran *pg, int q, int nlocal, int newtonPair, ForceData &iForces,
                      ForceData &jForces)
    {
        const GapBlock &g = gap_;
        if (!g.hasForce[q]) return;
        const bool torque = (g.ti0[q] != 0.0) | (g.ti1[q] != 0.0) | (g.ti2[q] != 0.0) | (g.tj0[q] != 0.0)
            | (g.tj1[q] != 0.0) | (g.tj2[q] != 0.0);
        g.forcesOf(q, iForces, jForces);
        const double delta[3] = {g.d0[q], g.d1[q], g.d2[q]};
        applyPair(pg, g.i[q], g.j[q], nlocal, newtonPair, delta, iForces, jForces, torque);
    }
    void pairsOf(const PassGrain &grain, LAMMPS_NS::PairGran *pg, SurfacesIntersectData &sidata);
    void gatherContact(const PassGrain &grain, int jj, int j, const double *delta, double rsq, double radj,
                       double radsum);
    bool gatherGapPair(const PassGrain &grain, int jj, int j, const double *delta, double rsq, double radj,
                       double radsum);
    // (pass_'s switches handed to flushBlock as arguments: read from pass_ inside it, GCC
    // allocated the pass's registers otherwise and Willett ran 0.95-0.97x, demo quarter, 8 rounds.)
    void flushFull(LAMMPS_NS::PairGran *pg, SurfacesIntersectData &sidata)
    {
        flushBlock(pg, sidata, pass_.nlocal, pass_.newtonPair, pass_.dt, pass_.updateHistory, pass_.limitForce,
                   listOrder_);
    }

    // A per-grain vector array (x, v, f, ...) as one block, row j at 3 j (see fusedPass); an
    // error if LIGGGHTS did not store it so. NULL without grains.
    double *flatRows(double **rows, int nall, const char *name)
    {
        if (nall == 0 || !rows) return NULL;
        if (rows[nall - 1] != rows[0] + 3 * static_cast<long>(nall - 1))
            error->one(FLERR, (std::string("fused pair loop: atom->") + name
                               + " is not one block of rows (a LIGGGHTS build this loop does not know); "
                                 "use pair_style gran ... fused_loop off").c_str());
        return rows[0];
    }

    // The touching pairs of a pass go through a ContactBlock (contact_block.h): their surface,
    // normal and tangential models computed for the block at once (with a cohesion model's lanes
    // in the same loop, the pairs they cannot do redone with the model; or, without lanes, the
    // model pair by pair between the normal and the tangential lanes), then added to the grains,
    // with the gap pairs' cohesion forces: in the list's order (listOrder, and always without
    // cohesion), or first the gap's pairs and then the block's contacts.
    void flushBlock(LAMMPS_NS::PairGran *pg, SurfacesIntersectData &sidata, int nlocal, int newtonPair, double dt,
                    bool updateHistory, bool limitForce, bool listOrder)
    {
        ContactBlock &block = block_;
        if (!HAS_COHESION) {
            if (updateHistory) {
                if (limitForce) linearContacts<true, true>(block, dt);
                else linearContacts<true, false>(block, dt);
            } else {
                if (limitForce) linearContacts<false, true>(block, dt);
                else linearContacts<false, false>(block, dt);
            }
        } else if (Lanes::ENABLED) {
            if (updateHistory) {
                if (limitForce) lanes_.template contacts<true, true>(block, dt);
                else lanes_.template contacts<true, false>(block, dt);
            } else {
                if (limitForce) lanes_.template contacts<false, true>(block, dt);
                else lanes_.template contacts<false, false>(block, dt);
            }
            // (A pair the lanes did has its cohesion flag from gatherContact.)
            for (int p = 0; p < block.n; ++p)
                if (!block.byLane[p]) contactWithModel(sidata, p, dt, updateHistory, limitForce);
        } else {
            if (limitForce) normalContacts<true>(block);
            else normalContacts<false>(block);
            for (int p = 0; p < block.n; ++p) cohesionOfPair(sidata, p);
            if (updateHistory) tangentialContacts<true>(block, dt);
            else tangentialContacts<false>(block, dt);
        }
        if (HAS_COHESION) {
            GapBlock &gap = gap_;
            lanes_.gap(gap, dt, neighbor->contactDistanceFactor - 1.0);
            for (int q = 0; q < gap.n; ++q)  // (and on the gap, from gatherGapPair)
                if (!Lanes::ENABLED || !gap.byLane[q]) cohesionOfGapPair(sidata, q);
        }
        ForceData iForces, jForces;
        // The forces to the grains. In the list's order, each grain's sum is LIGGGHTS' loop's to
        // the last bit; grouped (the gap's pairs, then the contacts, each in the list's order),
        // every pair's force is the same and a grain's sum is of the same terms in another order,
        // without the branch per pair between the two blocks: Willett 1.05x (doc/performance.md,
        // study 37b). (Without cohesion there are no gap forces, and the order is the block's.)
        const bool inListOrder = HAS_COHESION && listOrder;
        if (HAS_COHESION && !inListOrder)
            for (int q = 0; q < gap_.n; ++q) applyGapPair(pg, q, nlocal, newtonPair, iForces, jForces);
        const int entries = inListOrder ? order_.n : block.n;
        for (int m = 0; m < entries; ++m) {
            const int p = inListOrder ? order_.entry[m] : m;
            if (p < 0) {
                applyGapPair(pg, ~p, nlocal, newtonPair, iForces, jForces);
                continue;
            }
            double *const shear = block.shear[p];
            shear[0] = block.sh0[p];
            shear[1] = block.sh1[p];
            shear[2] = block.sh2[p];
            block.forcesOf(p, iForces, jForces);
            const double delta[3] = {block.d0[p], block.d1[p], block.d2[p]};
            applyPair(pg, block.i[p], block.j[p], nlocal, newtonPair, delta, iForces, jForces);
        }
        block.n = 0;
        gap_.n = 0;
        order_.n = 0;
    }

    // The part of the record a cohesion model reads of every pair, touching or on the gap.
    void describePair(LIGGGHTS::ContactModels::SurfacesCloseData &data, int i, int j, double radi, double radj,
                      double radsum, double rsq, const double *delta, int *flags, double *history, int itype,
                      int jtype) const
    {
        data.i = i;
        data.j = j;
        data.radi = radi;
        data.radj = radj;
        data.radsum = radsum;
        data.rsq = rsq;
        data.delta[0] = delta[0];
        data.delta[1] = delta[1];
        data.delta[2] = delta[2];
        data.contact_flags = flags;
        data.contact_history = history;
        data.v_i = atom->v[i];
        data.v_j = atom->v[j];
        data.itype = itype;
        data.jtype = jtype;
    }

    // The cohesion model of the block's touching pair p, handed the record LIGGGHTS' loop fills
    // between its normal and tangential models. (The models fused here, register_fused_pairs.cpp,
    // do nothing in endSurfacesIntersect, which this loop does not call.)
    void cohesionOfPair(SurfacesIntersectData &sidata, int p)
    {
        ContactBlock &b = block_;
        const int i = b.i[p], j = b.j[p];
        const double delta[3] = {b.d0[p], b.d1[p], b.d2[p]};
        describePair(sidata, i, j, b.radi[p], b.radj[p], b.radsum[p], b.rsq[p], delta, b.flags[p], b.history[p],
                     b.itype[p], b.jtype[p]);
        sidata.r = b.r[p];
        sidata.rinv = b.rinv[p];
        sidata.en[0] = b.en0[p];
        sidata.en[1] = b.en1[p];
        sidata.en[2] = b.en2[p];
        sidata.omega_i = atom->omega[i];
        sidata.omega_j = atom->omega[j];
        sidata.vn = b.vn[p];
        sidata.deltan = b.deltan[p];
        sidata.cri = b.cri[p];
        sidata.crj = b.crj[p];
        sidata.wr1 = b.wr1[p];
        sidata.wr2 = b.wr2[p];
        sidata.wr3 = b.wr3[p];
        sidata.vtr1 = b.vtr1[p];
        sidata.vtr2 = b.vtr2[p];
        sidata.vtr3 = b.vtr3[p];
        sidata.P_diss = 0.0;
        sidata.Fn = b.Fn[p];
        sidata.kn = b.kn[p];
        sidata.kt = b.kt[p];
        sidata.gamman = b.gamman[p];
        sidata.gammat = b.gammat[p];
        ForceData iForces, jForces;
        b.forcesOf(p, iForces, jForces);
        Access::cohesion(generic_).surfacesIntersect(sidata, iForces, jForces);
        b.setForces(p, iForces, jForces);
        b.Fn[p] = sidata.Fn;  // a cohesion model may add to it (tangential_reduce)
    }

    // Touching pair p of the block that the lanes could not do: its normal lane, the cohesion
    // model and its tangential lane, from the spring's elongation in the history (the lanes
    // overwrote the block's copy), as the three loops of a model without lanes do it.
    void contactWithModel(SurfacesIntersectData &sidata, int p, double dt, bool updateHistory, bool limitForce)
    {
        ContactBlock &b = block_;
        b.sh0[p] = b.shear[p][0];
        b.sh1[p] = b.shear[p][1];
        b.sh2[p] = b.shear[p][2];
        if (limitForce) normalLane<true, true>(b, p);
        else normalLane<false, true>(b, p);
        cohesionOfPair(sidata, p);
        if (updateHistory) tangentialLane<true>(b, p, storedContact(b, p), dt);
        else tangentialLane<false>(b, p, storedContact(b, p), dt);
    }

    // The cohesion model's surfacesClose for the gap's pair q, handed the record LIGGGHTS' loop
    // fills for a pair on the gap.
    void cohesionOfGapPair(SurfacesIntersectData &sidata, int q)
    {
        GapBlock &g = gap_;
        const double delta[3] = {g.d0[q], g.d1[q], g.d2[q]};
        describePair(sidata, g.i[q], g.j[q], g.radi[q], g.radj[q], g.radsum[q], g.rsq[q], delta, g.flags[q],
                     g.history[q], g.itype[q], g.jtype[q]);
        ForceData iForces, jForces;
        sidata.has_force_update = false;
        Access::cohesion(generic_).surfacesClose(sidata, iForces, jForces);
        g.setForces(q, iForces, jForces);
        g.hasForce[q] = sidata.has_force_update;
    }

    Generic generic_;
    ContactBlock block_;
    Lanes lanes_;
    GapBlock gap_;
    PairOrder order_;
    std::vector<int> kept_;  // the dry pass's first sweep: the neighbours of grain i within reach
    PassData pass_;
    double *forceRows_, *torqueRows_;  // atom->f, atom->torque as one block each (flatRows)
    bool fused_;
    bool listOrder_;  // fused_list_order: the forces added in the list's order (LIGGGHTS' bits)
    bool announced_;
    LAMMPS_NS::FixNeighlistBonded *bondedList_;  // NULL: none in the deck
    LinearContactSetup setup_;
    int maxType_;
    LinearTypeTables tables_;
};

template <typename Access>
void FusedLinearPair<Access>::fusedPass(LAMMPS_NS::PairGran *pg, int eflag, int vflag)
{
    if (eflag || vflag) pg->ev_setup(eflag, vflag);
    else pg->evflag = pg->vflag_fdotr = 0;

    const int maxType = maxType_;
    tables_.fill(setup_, maxType, force->nktv2p);
    PassData &c = pass_;
    c.knTable = &tables_.knScaled[0];
    c.ktTable = &tables_.ktScaled[0];
    c.gammanTable = &tables_.gamman[0];
    c.gammatTable = &tables_.gammat[0];
    c.muTable = &tables_.mu[0];
    c.typeStride = maxType + 1;
    c.absoluteDamping = setup_.absoluteDamping;
    c.tangentialDamping = setup_.tangentialDamping;
    c.limitForce = setup_.limitForce;
    c.shearOffset = setup_.shearOffset;

    // LAMMPS keeps each per-grain vector in one block (Memory::create/grow: rows are pointers
    // into it), so grain j's row is base + 3 j: one dependent load less per neighbour than
    // through the row pointer. Checked per pass, as a change of LIGGGHTS' storage would be fatal.
    const int nall = atom->nlocal + atom->nghost;
    c.x = flatRows(atom->x, nall, "x");
    c.v = flatRows(atom->v, nall, "v");
    c.omega = flatRows(atom->omega, nall, "omega");
    forceRows_ = flatRows(atom->f, nall, "f");
    torqueRows_ = flatRows(atom->torque, nall, "torque");
    c.radius = atom->radius;
    c.rmass = atom->rmass;
    c.mass = atom->mass;
    c.type = atom->type;
    c.mask = atom->mask;
    c.nlocal = atom->nlocal;
    c.newtonPair = force->newton_pair;
    c.freezeBit = pg->freeze_group_bit();
    c.dt = update->dt;
    c.updateHistory = pg->shearupdate();  // computeflag is set (fusable)
    c.dnum = pg->dnum();
    c.closeFactor = neighbor->contactDistanceFactor * neighbor->contactDistanceFactor;

    const int inum = pg->list->inum;
    const int *ilist = pg->list->ilist;
    const int *numneigh = pg->list->numneigh;
    int **firstneigh = pg->list->firstneigh;
    int **firstFlags = pg->listgranhistory->firstneigh;
    double **firstHistory = pg->listgranhistory->firstdouble;
    // (The fix takes only cohesion models with bonds: a dry list has no inner list.)
    const LAMMPS_NS::InnerList *inner = HAS_COHESION && bondedList_ ? bondedList_->innerList(pg->list) : NULL;

    // What a cohesion model is handed, as the generic loop fills it.
    SurfacesIntersectData sidata;
    ForceData iForces, jForces;
    sidata.area_ratio = 1.0;
    sidata.is_wall = false;
    sidata.computeflag = pg->computeflag();
    sidata.shearupdate = pg->shearupdate();
    sidata.is_non_spherical = false;
    sidata.mesh = NULL;
    sidata.fix_mesh = NULL;
    CohesionModel &cohesion = Access::cohesion(generic_);
    if (HAS_COHESION) cohesion.beginPass(sidata, iForces, jForces);

    for (int ii = 0; ii < inum; ++ii) {
        PassGrain grain;
        grain.i = ilist[ii];
        grain.x0 = c.x[3 * grain.i];
        grain.x1 = c.x[3 * grain.i + 1];
        grain.x2 = c.x[3 * grain.i + 2];
        grain.radi = c.radius[grain.i];
        grain.itype = c.type[grain.i];
        // (No history arrays before the first neighbour list: LIGGGHTS' loop copes, so must this.)
        grain.flags = firstFlags ? firstFlags[grain.i] : NULL;
        grain.history = firstHistory ? firstHistory[grain.i] : NULL;
        grain.jlist = firstneigh[grain.i];
        grain.places = inner ? inner->places.data() + inner->start[grain.i] : NULL;
        grain.jnum = inner ? inner->count[grain.i] : numneigh[grain.i];
        pairsOf(grain, pg, sidata);
    }

    flushFull(pg, sidata);
    if (HAS_COHESION) cohesion.endPass(sidata, iForces, jForces);
}

// The pairs of grain i, in the list's order: touching pairs into the block, the others within
// LIGGGHTS' contact distance to gatherGapPair.
//
// Dry: a first sweep without branches finds the neighbours within that distance (in the list's
// order). A third of a dry list is out of reach, in no pattern a branch predictor can learn; in
// the sweep the loads overlap instead of waiting on each prediction. (A cohesive list is cut to
// what its bridges reach, fix neighlist/bonded: nine in ten of its pairs interact, and a sweep
// costs more than it saves: doc/performance.md 31.)
template <typename Access>
void FusedLinearPair<Access>::pairsOf(const PassGrain &grain, LAMMPS_NS::PairGran *pg, SurfacesIntersectData &sidata)
{
    const PassData &c = pass_;
    const double *const x = c.x;
    const int *const jlist = grain.jlist;
    const int jnum = grain.jnum;
    const bool sweep = !HAS_COHESION;
    int nKept = 0;
    int *kept = NULL;
    if (sweep) {
        if (static_cast<int>(kept_.size()) < jnum) kept_.resize(jnum);
        kept = &kept_[0];
        for (int jj = 0; jj < jnum; ++jj) {
            const int j = jlist[jj] & NEIGHMASK;
            const double d0 = grain.x0 - x[3 * j], d1 = grain.x1 - x[3 * j + 1], d2 = grain.x2 - x[3 * j + 2];
            const double rsq = d0 * d0 + d1 * d1 + d2 * d2;
            const double radsum = grain.radi + c.radius[j];
            kept[nKept] = jj;
            nKept += (rsq < radsum * radsum) | (rsq < c.closeFactor * radsum * radsum);
        }
    }
    const int nPairs = sweep ? nKept : jnum;

    for (int k = 0; k < nPairs; ++k) {
        const int jj = sweep ? kept[k] : grain.places ? grain.places[k] : k;
        const int j = jlist[jj] & NEIGHMASK;
        const double delta[3] = {grain.x0 - x[3 * j], grain.x1 - x[3 * j + 1], grain.x2 - x[3 * j + 2]};
        const double rsq = delta[0] * delta[0] + delta[1] * delta[1] + delta[2] * delta[2];
        const double radj = c.radius[j];
        const double radsum = grain.radi + radj;
        const bool touching = rsq < radsum * radsum;
        if (!sweep && !touching && !(rsq < c.closeFactor * radsum * radsum)) continue;
        if (touching) {
            gatherContact(grain, jj, j, delta, rsq, radj, radsum);
            if (block_.n == ContactBlock::kSize) flushFull(pg, sidata);
        } else if (gatherGapPair(grain, jj, j, delta, rsq, radj, radsum) && gap_.n == GapBlock::kSize) {
            flushFull(pg, sidata);
        }
    }
}

// Touching pair jj of grain i into the block, with the damping coefficients of the normal
// model (the effective mass is per pair; the cohesion models fused here read no masses, so
// sidata.mi, mj, meff stay unset). The caller flushes a full block.
template <typename Access>
void FusedLinearPair<Access>::gatherContact(const PassGrain &grain, int jj, int j, const double *delta, double rsq,
                                            double radj, double radsum)
{
    const PassData &c = pass_;
    const int i = grain.i;
    const int jtype = c.type[j];
    int *const flags = grain.flags ? &grain.flags[jj] : NULL;
    double *const history = grain.history ? &grain.history[c.dnum * jj] : NULL;
    ContactBlock &b = block_;
    const int p = b.n;
    const int types = grain.itype * c.typeStride + jtype;
    double gamman = c.gammanTable[types];
    double gammat = c.gammatTable[types];
    if (!c.absoluteDamping) {
        const double mi = c.rmass ? c.rmass[i] : c.mass[grain.itype];
        const double mj = c.rmass ? c.rmass[j] : c.mass[jtype];
        double meff = mi * mj / (mi + mj);
        if (c.mask[i] & c.freezeBit) meff = mj;
        if (c.mask[j] & c.freezeBit) meff = mi;
        gamman = meff * gamman;
        gammat = meff * gammat;
    }
    if (!c.tangentialDamping) gammat = 0.0;
    b.putPair(p, i, j, delta, rsq, grain.radi, radj, radsum, &c.v[3 * i], &c.v[3 * j]);
    b.wi0[p] = c.omega[3 * i];
    b.wi1[p] = c.omega[3 * i + 1];
    b.wi2[p] = c.omega[3 * i + 2];
    b.wj0[p] = c.omega[3 * j];
    b.wj1[p] = c.omega[3 * j + 1];
    b.wj2[p] = c.omega[3 * j + 2];
    b.kn[p] = c.knTable[types];
    b.kt[p] = c.ktTable[types];
    b.gamman[p] = gamman;
    b.gammat[p] = gammat;
    b.mu[p] = c.muTable[types];
    double *const shear = &history[c.shearOffset];
    b.sh0[p] = shear[0];
    b.sh1[p] = shear[1];
    b.sh2[p] = shear[2];
    b.shear[p] = shear;
    b.flags[p] = flags;
    if (HAS_COHESION) {
        b.history[p] = history;
        lanes_.gather(b, p, history, grain.itype, jtype);
        b.itype[p] = grain.itype;
        b.jtype[p] = jtype;
        order_.entry[order_.n++] = p;
    }
    // The flags the normal and tangential models set, and (with lanes) the cohesion model's for
    // a bridged pair, which it sets whatever else it does (surfacesIntersect): one store, as the
    // bits only add up and no model reads them in between.
    using namespace LIGGGHTS::ContactModels;
    const bool bridged = Lanes::ENABLED && HAS_COHESION && b.bond[p] != 0.0;
    if (flags) *flags |= CONTACT_NORMAL_MODEL | CONTACT_TANGENTIAL_MODEL | (bridged ? CONTACT_COHESION_MODEL : 0);
    ++b.n;
}

// Pair jj of grain i on the gap within the contact distance: the normal and tangential models'
// surfacesClose here; a cohesion model's (the only one with a force here) with the block, the
// pair's force applied in the list's order. Whether the pair went into the gap block (the
// caller flushes a full one).
template <typename Access>
bool FusedLinearPair<Access>::gatherGapPair(const PassGrain &grain, int jj, int j, const double *delta, double rsq,
                                            double radj, double radsum)
{
    using namespace LIGGGHTS::ContactModels;
    const PassData &c = pass_;
    int *const flags = grain.flags ? &grain.flags[jj] : NULL;
    double *const history = grain.history ? &grain.history[c.dnum * jj] : NULL;
    if (history) {
        double *const shear = &history[c.shearOffset];
        shear[0] = 0.0;
        shear[1] = 0.0;
        shear[2] = 0.0;
    }
    // The normal model's flag set and the tangential model's cleared; with lanes, the cohesion
    // model's as its surfacesClose leaves it, unless it goes to the model (a rupture clears it).
    const int normalOnly = flags ? (*flags | CONTACT_NORMAL_MODEL) & ~CONTACT_TANGENTIAL_MODEL : 0;
    if (!HAS_COHESION) {
        if (flags) *flags = normalOnly;
        return false;
    }
    if (!lanes_.bonded(history)) {
        if (flags) *flags = normalOnly & ~CONTACT_COHESION_MODEL;  // all its surfacesClose would do
        return false;
    }
    if (flags) *flags = Lanes::ENABLED ? normalOnly | CONTACT_COHESION_MODEL : normalOnly;
    GapBlock &g = gap_;
    const int q = g.n;
    const int jtype = c.type[j];
    lanes_.gatherGap(g, q, grain.itype, jtype);
    g.putPair(q, grain.i, j, delta, rsq, grain.radi, radj, radsum, &c.v[3 * grain.i], &c.v[3 * j]);
    g.itype[q] = grain.itype;
    g.jtype[q] = jtype;
    g.flags[q] = flags;
    g.history[q] = history;
    order_.entry[order_.n++] = ~q;
    ++g.n;
    return true;
}

} // namespace Wetgran

#endif
