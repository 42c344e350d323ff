// cohesion willett/capillary: capillary liquid bridge of Willett et al. with a rupture distance
// (WCPT7 2014, eqs. 7-10). Follows LIGGGHTS' cohesion_model_*.h convention, so this header also
// drops into a LIGGGHTS source tree (with laws/, cohesion_range.h, property_checks.h and
// normal_force.h beside it).
//
// Properties: liquidBridgeVolume V_b [m^3] per type pair (>= 0; 0 = dry pair), surfaceTension
// gamma [N/m] (scalar, > 0), contactAngle theta [degrees] per type (0 <= theta < 90; a pair uses
// the mean of its two types). A bridge forms when a pair first touches and breaks for good when
// the gap exceeds s_crit. The contact history holds only its flag: its constants (f_max,
// 1/length, s_crit) follow from the radii and the type pair's constants (computed once per run,
// so the hot path needs no pow/cbrt/cos). Caching them in the history cost more than computing
// them: three more values per listed pair to load, copy and migrate (doc/performance.md, 40).
#ifdef COHESION_MODEL
COHESION_MODEL(COHESION_WILLETT_CAPILLARY,willett/capillary,42)
#else

#ifndef COHESION_MODEL_WILLETT_CAPILLARY_H_
#define COHESION_MODEL_WILLETT_CAPILLARY_H_

#include "contact_models.h"
#include "cohesion_model_base.h"
#include "global_properties.h"
#include "laws/willett.h"
#include "willett_bridge_force.h"
#include "willett_properties.h"
#include "cohesion_range.h"
#include "property_checks.h"
#include "normal_force.h"
#include "update.h"
#include <cmath>

namespace wetgran {
// Registry creators; plain inline so that all translation units share one implementation.
inline MatrixProperty *createLiquidBridgeVolume(PropertyRegistry &registry, const char *caller, bool)
{
    return MODEL_PARAMS::createPerTypePairProperty(registry, "liquidBridgeVolume", caller);
}
} // namespace wetgran

namespace LIGGGHTS {
namespace ContactModels {

template<>
class CohesionModel<COHESION_WILLETT_CAPILLARY> : public CohesionModelBase {
public:
    CohesionModel(LAMMPS *lmp, IContactHistorySetup *hsetup, class ContactModelBase *cmb) :
        CohesionModelBase(lmp, hsetup, cmb),
        vb_(NULL),
        thetaDeg_(NULL),
        typeStride_(0),
        gamma_(0.0),
        // The bridge's flag: 1 from its first contact until it ruptures.
        bridgeOffset_(hsetup->add_history_value("willettBridge", "0")),
        owner_(hsetup),
        tangentialReduce_(false),
        eventCorrection_(true)
    {
    }

    void registerSettings(Settings &settings)
    {
        settings.registerOnOff("tangential_reduce", tangentialReduce_, false);
        settings.registerOnOff("event_correction", eventCorrection_, true);
    }

    inline void postSettings(IContactHistorySetup *, ContactModelBase *) {}

    void connectToProperties(PropertyRegistry &registry)
    {
        registry.registerProperty("liquidBridgeVolume", &wetgran::createLiquidBridgeVolume);
        registry.registerProperty("surfaceTension", &MODEL_PARAMS::createSurfaceTension);
        registry.registerProperty("willett/contactAngleDegrees", &wetgran::createContactAngleDegrees);
        registry.connect("liquidBridgeVolume", vb_, kCaller);
        registry.connect("surfaceTension", gamma_, kCaller);
        registry.connect("willett/contactAngleDegrees", thetaDeg_, kCaller);

        const int maxType = registry.max_type();
        wetgran::checkPerTypePair(error, kStyle, "liquidBridgeVolume", "V_b, m^3",
                                  wetgran::kNonNegative, vb_, maxType);
        wetgran::checkScalar(error, kStyle, "surfaceTension", "gamma, N/m", wetgran::kPositive,
                             gamma_);
        static const wetgran::Range kAngle = {0.0, 90.0, false, true, "in [0, 90) degrees"};
        wetgran::checkPerType(error, kStyle, "contactAngle", "theta, degrees", kAngle, thetaDeg_,
                              maxType);
        theta_.assign(maxType + 1, 0.0);
        for (int i = 1; i <= maxType; ++i) theta_[i] = thetaDeg_[i] * M_PI / 180.0;
        typeStride_ = maxType + 1;
        const wetgran::laws::WillettPairConstants dry = {0.0, 0.0, 0.0, 0.0, 0.0};
        pairConstants_.assign(typeStride_ * typeStride_, dry);
        for (int i = 1; i <= maxType; ++i)
            for (int j = 1; j <= maxType; ++j)
                if (vb_[i][j] > 0.0)
                    pairConstants_[i * typeStride_ + j] =
                        wetgran::laws::willettPairConstants(vb_[i][j], gamma_, pairTheta(i, j));

        if (force->cg_active()) error->cg(FLERR, kCaller);

        // Rupture distance of each type pair at the smallest radii of its grains (s_crit falls
        // with r_eff); dry pairs form no bridge.
        wetgran::registerBondRange(lmp, owner_, kStyle, "rupture distance", wetgran::kWillettReserve, maxType,
                                   [this](int i, int j, double ri, double rj) {
                                       if (vb_[i][j] <= 0.0) return 0.0;
                                       const double rEff = rj == 0.0
                                           ? wetgran::laws::willettEffectiveRadiusWall(ri)
                                           : wetgran::laws::willettEffectiveRadius(ri, rj);
                                       return wetgran::laws::willettRuptureDistance(rEff, vb_[i][j], pairTheta(i, j));
                                   });
    }

    // In contact: form the bridge (if new and wet) and add -f_max along the normal. With the
    // event correction (laws/event_correction.h) the step in which the pair touches applies the
    // impulse of the law's change of branch at the interpolated time of contact: from none to
    // -f_max for a new bridge, from the gap branch back to -f_max for a bridged pair.
    void surfacesIntersect(SurfacesIntersectData &sidata, ForceData &i_forces, ForceData &j_forces)
    {
        double *const h = &sidata.contact_history[bridgeOffset_];
        const bool formed = h[0] == 0.0;
        if (vb_[sidata.itype][sidata.jtype] <= 0.0) {  // a dry pair: no bridge (one made dry since goes)
            h[0] = 0.0;
            return;
        }
        const wetgran::laws::WillettBridge bridge = bridgeOf(sidata);
        if (formed) formBridge(sidata, bridge, h);
        const double fn = wetgran::willettTouchingForce(sidata, bridge, formed, eventCorrection_, update->dt);
        if (sidata.contact_flags) *sidata.contact_flags |= CONTACT_COHESION_MODEL;

        if (tangentialReduce_) sidata.Fn += fn;
        wetgran::addNormalForce(fn, sidata.en, sidata.is_wall, sidata.area_ratio, i_forces, j_forces);
    }

    // Not touching: the bridge pulls with eq. 7 until the gap exceeds s_crit, then breaks. With
    // the event correction, the step that leaves contact (a kink of the law) or passes s_crit
    // (a jump) applies the impulse of the change of branch at the interpolated time.
    void surfacesClose(SurfacesCloseData &scdata, ForceData &i_forces, ForceData &j_forces)
    {
        double *const h = &scdata.contact_history[bridgeOffset_];
        if (h[0] == 0.0 || vb_[scdata.itype][scdata.jtype] <= 0.0) {  // (a type pair made dry since)
            h[0] = 0.0;
            if (scdata.contact_flags) *scdata.contact_flags &= ~CONTACT_COHESION_MODEL;
            return;
        }
        const wetgran::laws::WillettBridge bridge = bridgeOf(scdata);
        const double r = std::sqrt(scdata.rsq);
        const double s = r - scdata.radsum;
        bool ruptured;
        const double fn = wetgran::willettGapForce(scdata, bridge, s, eventCorrection_, update->dt, ruptured);
        if (ruptured) {
            h[0] = 0.0;
            if (scdata.contact_flags) *scdata.contact_flags &= ~CONTACT_COHESION_MODEL;
            if (fn == 0.0) return;
        } else {
            if (scdata.contact_flags) *scdata.contact_flags |= CONTACT_COHESION_MODEL;
            reachGuard_.check(lmp, kStyle, "rupture distance", bridge.sCrit, scdata, update->dt);
        }
        scdata.has_force_update = true;
        const double rinv = 1.0 / r;
        const double en[3] = {scdata.delta[0] * rinv, scdata.delta[1] * rinv, scdata.delta[2] * rinv};
        wetgran::addNormalForce(fn, en, scdata.is_wall, scdata.area_ratio, i_forces, j_forces);
    }

    // For the fused loop's lanes (src-plugin/fused/cohesion_lanes.h): where the bridge's flag
    // sits in the history, the type pairs' constants (index itype * typeStride + jtype) and the
    // switches that change its touching force.
    int bridgeHistoryOffset() const { return bridgeOffset_; }
    const wetgran::laws::WillettPairConstants *pairConstants() const { return &pairConstants_[0]; }
    int typeStride() const { return typeStride_; }
    bool eventCorrection() const { return eventCorrection_; }
    bool tangentialReduce() const { return tangentialReduce_; }

    inline void endSurfacesIntersect(SurfacesIntersectData &, ForceData &, ForceData &) {}
    void beginPass(SurfacesIntersectData &, ForceData &, ForceData &) {}
    void endPass(SurfacesIntersectData &, ForceData &, ForceData &) {}

private:
    static constexpr const char *kStyle = "willett/capillary";
    static constexpr const char *kCaller = "cohesion willett/capillary";

    double pairTheta(int itype, int jtype) const { return 0.5 * (theta_[itype] + theta_[jtype]); }

    // The constants of the pair's bridge (of a wet type pair: V_b > 0).
    wetgran::laws::WillettBridge bridgeOf(const SurfacesCloseData &data) const
    {
        const double rEff = data.is_wall ? wetgran::laws::willettEffectiveRadiusWall(data.radi)
                                         : wetgran::laws::willettEffectiveRadius(data.radi, data.radj);
        return wetgran::laws::willettBridge(rEff, pairConstants_[data.itype * typeStride_ + data.jtype]);
    }

    // A new bridge: its range checked against LIGGGHTS' contact distance, and its flag set.
    void formBridge(const SurfacesIntersectData &sidata, const wetgran::laws::WillettBridge &b, double *h)
    {
        wetgran::checkBondRange(neighbor, error, kStyle, "rupture distance", b.sCrit, wetgran::kWillettReserve, sidata.radi,
                                sidata.radj, sidata.is_wall);
        h[0] = 1.0;
    }

    double **vb_;
    double *thetaDeg_;
    std::vector<double> theta_;  // radians, per type
    std::vector<wetgran::laws::WillettPairConstants> pairConstants_;  // per type pair (zero: dry)
    int typeStride_;
    double gamma_;
    const int bridgeOffset_;
    IContactHistorySetup *const owner_;  // the pair style or the fix wall/gran of this instance
    bool tangentialReduce_;
    bool eventCorrection_;
    wetgran::ReachGuard reachGuard_;
};

} // namespace ContactModels
} // namespace LIGGGHTS

#endif // COHESION_MODEL_WILLETT_CAPILLARY_H_
#endif
