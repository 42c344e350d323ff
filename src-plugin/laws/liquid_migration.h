// Liquid migration between grain films and liquid bridges: the transfer rules of cohesion
// willett/migration and fix liquid/migration (doc/cohesion_willett_migration.md).
//
// The rules follow MercuryDPM's LiquidMigrationWillet (after Mani, Kadau, Or, Herrmann, PRL 108,
// 248001, 2012), with its distribution coefficient 0 (no passing of a ruptured bridge's liquid
// to the grains' other bridges):
//  - formation, at first contact: the bridge takes all the liquid of both films, at most
//    V_max, from each film in proportion to its volume; a wall gives none (the grain's film
//    alone). Films offering less than V_min form no bridge.
//  - rupture: half the bridge's liquid to each grain's film; all of it to the grain for a wall.
//
// Exact conservation under MPI comes from the bookkeeping around the rules (settle): each grain
// records what it has committed to its bridges; every step its owner counts what its live
// bridges hold of its own contribution, and whatever is no longer there (a ruptured bridge, or
// one LIGGGHTS dropped) goes back to its film, so no liquid can vanish with a contact history.
//
// Header-only, no LIGGGHTS dependency: the model, the fix and the unit tests share it.
#ifndef WETGRAN_LAWS_LIQUID_MIGRATION_H
#define WETGRAN_LAWS_LIQUID_MIGRATION_H

namespace wetgran {
namespace laws {

// What each grain is asked to give to a new bridge: shareA from grain A's film, shareB from B's.
struct BridgeOffer {
    double shareA, shareB;
    double volume() const { return shareA + shareB; }
};

// A bridge between two grains with films filmA, filmB (>= 0): all of both films up to vMax,
// in proportion to the films; nothing when the bridge would hold less than vMin (> 0 or 0) or
// no liquid at all.
inline BridgeOffer offerBridge(double filmA, double filmB, double vMax, double vMin)
{
    const BridgeOffer none = {0.0, 0.0};
    const double total = filmA + filmB;
    if (total <= 0.0) return none;
    if (total <= vMax) {
        if (total < vMin) return none;
        const BridgeOffer all = {filmA, filmB};
        return all;
    }
    if (vMax <= 0.0 || vMax < vMin) return none;
    const double f = vMax / total;
    const BridgeOffer capped = {filmA * f, filmB * f};
    return capped;
}

// A bridge between a grain with film `film` and a wall (which holds no liquid).
inline BridgeOffer offerWallBridge(double film, double vMax, double vMin)
{
    return offerBridge(film, 0.0, vMax, vMin);
}

// Rupture of a bridge of `volume` to which this grain gave `ownShare`: the grain's film gets
// half the volume back. The settle step returns the grain's own share by itself (its bridge is
// no longer live); this is the rest, which moves liquid between the two grains (its two
// halves, one per grain, sum to zero). A wall bridge returns its volume, all the grain's own.
inline double ruptureTransfer(double volume, double ownShare)
{
    return 0.5 * volume - ownShare;
}

// One grain's accounts at the end of a step.
struct GrainLiquid {
    double film;       // free liquid on the grain [m^3]
    double committed;  // the grain's contributions to its live and forming bridges [m^3]
    double scale;      // fraction of the asked shares that the forming bridges get, in [0, 1]
};

// What one step did to a grain (its owner's sums over its contacts):
struct GrainStep {
    double live;      // own contributions still in live bridges (counted this step)
    double transfer;  // ruptureTransfer() of the bridges that ruptured this step
    double demand;    // shares asked by the bridges that formed this step
};

// The end of a step for one grain: what left the live bridges (ruptured or dropped) and the
// rupture transfers go to the film; then the film pays the new bridges' shares, scaled down
// by the same factor for all when they ask for more than there is. Conserves
// film + committed + (the transfer's counterpart on the other grain) exactly up to round-off.
inline GrainLiquid settle(const GrainLiquid &before, const GrainStep &step)
{
    GrainLiquid after;
    double film = before.film + (before.committed - step.live) + step.transfer;
    if (film < 0.0) film = 0.0;  // round-off only: committed >= live and transfer >= -own share
    double paid = step.demand;
    after.scale = 1.0;
    if (step.demand > film) {
        after.scale = step.demand > 0.0 ? film / step.demand : 1.0;
        paid = film;
    }
    after.film = step.demand > film ? 0.0 : film - paid;
    after.committed = step.live + paid;
    return after;
}

} // namespace laws
} // namespace wetgran

#endif
