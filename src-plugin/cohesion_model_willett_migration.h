// cohesion willett/migration: Willett liquid bridges whose liquid comes from the grains' films
// and goes back to them (liquid migration; laws/liquid_migration.h for the rules and why).
// Needs fix liquid/migration (the films, and the end-of-step settling of each grain's liquid).
//
// Properties: liquidBridgeVolumeMax V_max [m^3] per type pair (>= 0; 0 = no bridges, e.g. dry
// walls), liquidBridgeVolumeMin V_min [m^3] per type pair (0 <= V_min <= V_max: films offering
// less form no bridge), surfaceTension gamma [N/m] (> 0), contactAngle theta [degrees] per type
// (0 <= theta < 90; a pair uses the mean). Force: eqs. 7-10 of WCPT7 2014 with the bridge's own
// volume, as willett/capillary.
//
// Life of a bridge (its contact history): at first contact of a pair without bridge the model
// asks both films for their shares (the grains' owners pay them at the end of the step, scaled
// down alike when a grain is asked for more than it has); in the next step the bridge takes the
// shares paid, then pulls; past s_crit it ruptures (half its liquid to each grain).
// The step of contact itself has no capillary force: one step (t_c/50) late.
#ifdef COHESION_MODEL
COHESION_MODEL(COHESION_WILLETT_MIGRATION,willett/migration,43)
#else

#ifndef COHESION_MODEL_WILLETT_MIGRATION_H_
#define COHESION_MODEL_WILLETT_MIGRATION_H_

#include "contact_models.h"
#include "cohesion_model_base.h"
#include "global_properties.h"
#include "atom.h"
#include "modify.h"
#include "update.h"
#include "laws/willett.h"
#include "laws/liquid_migration.h"
#include "willett_bridge_force.h"
#include "willett_properties.h"
#include "cohesion_range.h"
#include "property_checks.h"
#include "normal_force.h"
#include "liquid/fix_liquid_migration.h"
#include <cmath>
#include <cstdio>

namespace wetgran {
inline MatrixProperty *createLiquidBridgeVolumeMax(PropertyRegistry &registry, const char *caller, bool)
{
    return MODEL_PARAMS::createPerTypePairProperty(registry, "liquidBridgeVolumeMax", caller);
}
inline MatrixProperty *createLiquidBridgeVolumeMin(PropertyRegistry &registry, const char *caller, bool)
{
    return MODEL_PARAMS::createPerTypePairProperty(registry, "liquidBridgeVolumeMin", caller);
}
} // namespace wetgran

namespace LIGGGHTS {
namespace ContactModels {

template<>
class CohesionModel<COHESION_WILLETT_MIGRATION> : public CohesionModelBase {
public:
    CohesionModel(LAMMPS *lmp, IContactHistorySetup *hsetup, class ContactModelBase *cmb) :
        CohesionModelBase(lmp, hsetup, cmb),
        vmax_(NULL), vmin_(NULL), thetaDeg_(NULL), gamma_(0.0),
        // Names are scalars for fix periodic/sector (no x/y/z or 0/1/2 triples).
        offset_(hsetup->add_history_value("migrationState", "0")),
        owner_(hsetup),
        liquid_(NULL),
        tangentialReduce_(false),
        eventCorrection_(true)
    {
        hsetup->add_history_value("migrationFmax", "0");
        hsetup->add_history_value("migrationInvLength", "0");
        hsetup->add_history_value("migrationSCrit", "0");
        hsetup->add_history_value("migrationVolume", "0");
        hsetup->add_history_value("migrationShareLo", "0");
        hsetup->add_history_value("migrationShareHi", "0");
        hsetup->add_history_value("migrationPass", "0");
    }

    void registerSettings(Settings &settings)
    {
        settings.registerOnOff("tangential_reduce", tangentialReduce_, false);
        settings.registerOnOff("event_correction", eventCorrection_, true);
    }

    inline void postSettings(IContactHistorySetup *, ContactModelBase *) {}

    void connectToProperties(PropertyRegistry &registry)
    {
        registry.registerProperty("liquidBridgeVolumeMax", &wetgran::createLiquidBridgeVolumeMax);
        registry.registerProperty("liquidBridgeVolumeMin", &wetgran::createLiquidBridgeVolumeMin);
        registry.registerProperty("surfaceTension", &MODEL_PARAMS::createSurfaceTension);
        registry.registerProperty("willett/contactAngleDegrees", &wetgran::createContactAngleDegrees);
        registry.connect("liquidBridgeVolumeMax", vmax_, kCaller);
        registry.connect("liquidBridgeVolumeMin", vmin_, kCaller);
        registry.connect("surfaceTension", gamma_, kCaller);
        registry.connect("willett/contactAngleDegrees", thetaDeg_, kCaller);

        const int maxType = registry.max_type();
        wetgran::checkPerTypePair(error, kStyle, "liquidBridgeVolumeMax", "V_max, m^3", wetgran::kNonNegative, vmax_, maxType);
        wetgran::checkPerTypePair(error, kStyle, "liquidBridgeVolumeMin", "V_min, m^3", wetgran::kNonNegative, vmin_, maxType);
        checkMinBelowMax(maxType);
        wetgran::checkScalar(error, kStyle, "surfaceTension", "gamma, N/m", wetgran::kPositive, gamma_);
        static const wetgran::Range kAngle = {0.0, 90.0, false, true, "in [0, 90) degrees"};
        wetgran::checkPerType(error, kStyle, "contactAngle", "theta, degrees", kAngle, thetaDeg_, maxType);
        theta_.assign(maxType + 1, 0.0);
        for (int i = 1; i <= maxType; ++i) theta_[i] = thetaDeg_[i] * M_PI / 180.0;

        if (force->cg_active()) error->cg(FLERR, kCaller);
        liquid_ = dynamic_cast<LAMMPS_NS::FixLiquidMigration *>(modify->find_fix_style("liquid/migration", 0));
        if (!liquid_)
            error->all(FLERR, "cohesion willett/migration takes its bridges' liquid from the grains' films: "
                              "define them with 'fix ID all liquid/migration film_fraction f_1 ... f_N' "
                              "before the run");

        // The largest bridge (V_max) at the smallest radii of each type pair sets the range.
        wetgran::registerBondRange(lmp, owner_, kStyle, "rupture distance", wetgran::kWillettReserve, maxType,
                                   [this](int i, int j, double ri, double rj) {
                                       if (vmax_[i][j] <= 0.0) return 0.0;
                                       return wetgran::laws::willettRuptureDistance(effectiveRadius(ri, rj, rj == 0.0),
                                                                                    vmax_[i][j], pairTheta(i, j));
                                   });
    }

    // Touching: a pair without bridge asks the films for one; a forming bridge takes its
    // liquid; a live bridge pulls with -f_max.
    void surfacesIntersect(SurfacesIntersectData &sidata, ForceData &i_forces, ForceData &j_forces)
    {
        double *const h = &sidata.contact_history[offset_];
        const Pass pass = {sidata.computeflag != 0, sidata.shearupdate != 0};
        if (pass.book && !current(h, pass.update)) clear(h);
        if (h[kState] == kNone && !pass.update) return;
        const Pair pair = pairOf(sidata.i, sidata.j, sidata.is_wall);
        bool formedNow = false;
        if (h[kState] == kForming && pass.update)
            formedNow = takeLiquid(h, pair, sidata.itype, sidata.jtype, sidata.radi, sidata.radj);
        if (h[kState] == kNone && pass.update) ask(h, pair, sidata.itype, sidata.jtype);
        if (pass.book) stamp(h);
        if (h[kState] == kNone) return;
        if (sidata.contact_flags) *sidata.contact_flags |= CONTACT_COHESION_MODEL;
        if (h[kState] != kLive) return;
        if (pass.book) countLive(h, pair);
        const wetgran::laws::WillettBridge bridge = {h[kFmax], h[kInvLength], h[kSCrit]};
        const double fn = wetgran::willettTouchingForce(sidata, bridge, formedNow, eventCorrection_, update->dt);
        if (tangentialReduce_) sidata.Fn += fn;
        wetgran::addNormalForce(fn, sidata.en, sidata.is_wall, sidata.area_ratio, i_forces, j_forces);
    }

    // On the gap: a forming bridge takes its liquid; a live one pulls with eq. 7 until s_crit,
    // then ruptures and gives its liquid back.
    void surfacesClose(SurfacesCloseData &scdata, ForceData &i_forces, ForceData &j_forces)
    {
        double *const h = &scdata.contact_history[offset_];
        const Pass pass = {scdata.computeflag != 0, scdata.shearupdate != 0};
        if (pass.book && !current(h, pass.update)) clear(h);
        if (h[kState] == kNone) {
            if (scdata.contact_flags) *scdata.contact_flags &= ~CONTACT_COHESION_MODEL;
            return;
        }
        const Pair pair = pairOf(scdata.i, scdata.j, scdata.is_wall);
        if (h[kState] == kForming && pass.update)
            takeLiquid(h, pair, scdata.itype, scdata.jtype, scdata.radi, scdata.radj);
        if (h[kState] == kNone) {
            if (scdata.contact_flags) *scdata.contact_flags &= ~CONTACT_COHESION_MODEL;
            return;
        }
        if (pass.book) stamp(h);
        if (scdata.contact_flags) *scdata.contact_flags |= CONTACT_COHESION_MODEL;
        if (h[kState] != kLive) return;
        const wetgran::laws::WillettBridge bridge = {h[kFmax], h[kInvLength], h[kSCrit]};
        const double r = std::sqrt(scdata.rsq);
        const double s = r - scdata.radsum;
        bool ruptured;
        const double fn = wetgran::willettGapForce(scdata, bridge, s, eventCorrection_, update->dt, ruptured);
        if (ruptured && pass.update) {
            rupture(h, pair);
            if (scdata.contact_flags) *scdata.contact_flags &= ~CONTACT_COHESION_MODEL;
        } else if (pass.book) {
            countLive(h, pair);
            if (!ruptured) reachGuard_.check(lmp, kStyle, "rupture distance", bridge.sCrit, scdata, update->dt);
        }
        if (fn == 0.0) return;
        scdata.has_force_update = true;
        const double rinv = 1.0 / r;
        const double en[3] = {scdata.delta[0] * rinv, scdata.delta[1] * rinv, scdata.delta[2] * rinv};
        wetgran::addNormalForce(fn, en, scdata.is_wall, scdata.area_ratio, i_forces, j_forces);
    }

    inline void endSurfacesIntersect(SurfacesIntersectData &, ForceData &, ForceData &) {}
    void beginPass(SurfacesIntersectData &, ForceData &, ForceData &) {}
    void endPass(SurfacesIntersectData &, ForceData &, ForceData &) {}

private:
    static constexpr const char *kStyle = "willett/migration";
    static constexpr const char *kCaller = "cohesion willett/migration";
    // History layout from offset_: state, f_max, 1/length, s_crit, volume, share of the grain
    // with the lower tag ("lo"; the grain at a wall), share of the other, pass last seen.
    static constexpr double kNone = 0.0, kForming = 1.0, kLive = 2.0;
    enum { kState, kFmax, kInvLength, kSCrit, kVolume, kShareLo, kShareHi, kPass };

    // The two sides of a contact as local indices, j < 0 at a wall, and which of them has the
    // lower tag ("lo"; the grain at a wall). Each MPI rank sees its own copy of a pair across
    // ranks, and books only what belongs to the grains it owns.
    struct Pair {
        int i, j;
        bool isWall;
        int lo, hi;
    };
    Pair pairOf(int i, int j, bool isWall) const
    {
        Pair p = {i, isWall ? -1 : j, isWall, i, isWall ? -1 : j};
        if (!isWall && atom->tag[j] < atom->tag[i]) p.lo = j, p.hi = i;
        return p;
    }
    // What LIGGGHTS' pass over the contacts is for. book: a step's or a setup's own pass (the
    // liquid's accounts count it), not compute pair/gran/local's or wall/gran/local's pass for
    // their output (computeflag 0); update: a step's pass (not the setup: shearupdate 0), the
    // only one in which bridges form, take their liquid and rupture.
    struct Pass {
        bool book, update;
    };

    double pairTheta(int itype, int jtype) const { return 0.5 * (theta_[itype] + theta_[jtype]); }
    static double effectiveRadius(double ri, double rj, bool isWall)
    {
        return isWall ? wetgran::laws::willettEffectiveRadiusWall(ri) : wetgran::laws::willettEffectiveRadius(ri, rj);
    }

    void checkMinBelowMax(int maxType)
    {
        for (int i = 1; i <= maxType; ++i)
            for (int j = 1; j <= maxType; ++j) {
                if (vmax_[i][j] <= 0.0 || vmin_[i][j] <= vmax_[i][j]) continue;
                char msg[512];
                std::snprintf(msg, sizeof(msg),
                              "cohesion willett/migration: property liquidBridgeVolumeMin (V_min, m^3) must "
                              "be <= liquidBridgeVolumeMax (V_max, m^3) for every wet type pair: types %d %d "
                              "have V_min %g > V_max %g, so they could never form a bridge",
                              i, j, vmin_[i][j], vmax_[i][j]);
                error->all(FLERR, msg);
            }
    }

    bool owned(int k) const { return k >= 0 && k < atom->nlocal; }
    // This grain's share of the bridge.
    static double shareOf(const double *h, const Pair &p, int k) { return k == p.lo ? h[kShareLo] : h[kShareHi]; }
    double perGrain(const Pair &p) const { return p.isWall ? 1.0 : 0.5; }

    // A bridge LIGGGHTS did not show the model in the last pass is gone: the settling has given
    // its liquid back to the films since. (A run's setup, `update` false, comes after the last
    // pass: the bridge must have been seen in that pass itself.)
    bool current(const double *h, bool update) const
    {
        return h[kState] == kNone || h[kPass] >= liquid_->passes() - (update ? 1.0 : 0.0);
    }
    void stamp(double *h) const { h[kPass] = liquid_->passes(); }
    static void clear(double *h)
    {
        for (int k = kState; k <= kPass; ++k) h[k] = 0.0;
    }

    // First contact: ask both films (as seen at the start of the step on every rank) for shares.
    void ask(double *h, const Pair &p, int itype, int jtype)
    {
        const double vmax = vmax_[itype][jtype];
        if (vmax <= 0.0) return;
        const double *film = liquid_->film();
        const int a = p.lo, b = p.hi;
        const wetgran::laws::BridgeOffer offer = p.isWall
            ? wetgran::laws::offerWallBridge(film[a], vmax, vmin_[itype][jtype])
            : wetgran::laws::offerBridge(film[a], film[b], vmax, vmin_[itype][jtype]);
        if (offer.volume() <= 0.0) return;
        h[kState] = kForming;
        h[kShareLo] = offer.shareA;
        h[kShareHi] = offer.shareB;
        LAMMPS_NS::FixLiquidMigration::GrainStepSums *step = liquid_->step();
        if (owned(a)) step[a].demand += offer.shareA;
        if (!p.isWall && owned(b)) step[b].demand += offer.shareB;
    }

    // The step after: the bridge holds what the films paid (each grain's scale, sent to the
    // ghosts before this step); false if that is nothing.
    bool takeLiquid(double *h, const Pair &p, int itype, int jtype, double radi, double radj)
    {
        const double *scale = liquid_->scale();
        const double shareLo = h[kShareLo] * scale[p.lo];
        const double shareHi = p.isWall ? 0.0 : h[kShareHi] * scale[p.hi];
        const double volume = shareLo + shareHi;
        if (volume <= 0.0) {
            clear(h);
            return false;
        }
        const wetgran::laws::WillettBridge b = wetgran::laws::willettBridge(
            effectiveRadius(radi, radj, p.isWall), volume, gamma_, pairTheta(itype, jtype));
        wetgran::checkBondRange(neighbor, error, kStyle, "rupture distance", b.sCrit, wetgran::kWillettReserve,
                                radi, radj, p.isWall);
        h[kState] = kLive;
        h[kFmax] = b.fmax;
        h[kInvLength] = b.invLength;
        h[kSCrit] = b.sCrit;
        h[kVolume] = volume;
        h[kShareLo] = shareLo;
        h[kShareHi] = shareHi;
        return true;
    }

    void countLive(const double *h, const Pair &p)
    {
        LAMMPS_NS::FixLiquidMigration::GrainStepSums *step = liquid_->step();
        const int sides[2] = {p.i, p.j};
        for (int k : sides) {
            if (!owned(k)) continue;
            step[k].live += shareOf(h, p, k);
            step[k].bridges += perGrain(p);
        }
    }

    // Half the liquid to each grain (all to the grain at a wall); the settling returns each
    // grain's own share, the transfer moves the difference.
    void rupture(double *h, const Pair &p)
    {
        LAMMPS_NS::FixLiquidMigration::GrainStepSums *step = liquid_->step();
        const int sides[2] = {p.i, p.j};
        for (int k : sides) {
            if (!owned(k)) continue;
            const double own = shareOf(h, p, k);
            if (!p.isWall) step[k].transfer += wetgran::laws::ruptureTransfer(h[kVolume], own);
            step[k].ruptured += own;
            step[k].ruptures += perGrain(p);
        }
        clear(h);
    }

    double **vmax_, **vmin_;
    double *thetaDeg_;
    std::vector<double> theta_;  // radians, per type
    double gamma_;
    const int offset_;
    IContactHistorySetup *const owner_;
    LAMMPS_NS::FixLiquidMigration *liquid_;
    bool tangentialReduce_;
    bool eventCorrection_;
    wetgran::ReachGuard reachGuard_;
};

} // namespace ContactModels
} // namespace LIGGGHTS

#endif // COHESION_MODEL_WILLETT_MIGRATION_H_
#endif
