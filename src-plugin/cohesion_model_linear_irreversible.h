// cohesion linear/irreversible: linear irreversible adhesion (WCPT7 2014, eqs. 5-6).
// Follows LIGGGHTS' cohesion_model_*.h convention, so this header also drops into a LIGGGHTS
// source tree (with laws/, cohesion_range.h, property_checks.h and normal_force.h beside it).
//
// Per type pair: maxAdhesiveForce f0 [N] > 0 and adhesionStiffness k_c [N/m] > 0.
// A pair bonds when it first touches: -f0 is added to the normal force while in contact, and
// -f0 - k_c*delta on the gap -f0/k_c < delta <= 0; beyond that the bond is gone until the pair
// touches again. The bond flag is one contact-history value, so LIGGGHTS carries it through
// re-neighbouring, processor migration and restart files.
#ifdef COHESION_MODEL
COHESION_MODEL(COHESION_LINEAR_IRREVERSIBLE,linear/irreversible,41)
#else

#ifndef COHESION_MODEL_LINEAR_IRREVERSIBLE_H_
#define COHESION_MODEL_LINEAR_IRREVERSIBLE_H_

#include "contact_models.h"
#include "cohesion_model_base.h"
#include "global_properties.h"
#include "laws/linear_irreversible.h"
#include "event_timing.h"
#include "cohesion_range.h"
#include "property_checks.h"
#include "normal_force.h"
#include "update.h"
#include <cmath>

namespace wetgran {
// Creators for the property registry; plain inline (not static) so that every translation
// unit hands the registry the same function and it sees one implementation.
inline MatrixProperty *createMaxAdhesiveForce(PropertyRegistry &registry, const char *caller, bool)
{
    return MODEL_PARAMS::createPerTypePairProperty(registry, "maxAdhesiveForce", caller);
}
inline MatrixProperty *createAdhesionStiffness(PropertyRegistry &registry, const char *caller, bool)
{
    return MODEL_PARAMS::createPerTypePairProperty(registry, "adhesionStiffness", caller);
}
} // namespace wetgran

namespace LIGGGHTS {
namespace ContactModels {

template<>
class CohesionModel<COHESION_LINEAR_IRREVERSIBLE> : public CohesionModelBase {
public:
    CohesionModel(LAMMPS *lmp, IContactHistorySetup *hsetup, class ContactModelBase *cmb) :
        CohesionModelBase(lmp, hsetup, cmb),
        f0_(NULL),
        kc_(NULL),
        bondOffset_(hsetup->add_history_value("linIrrBond", "0")),
        owner_(hsetup),
        tangentialReduce_(false),
        eventCorrection_(true)
    {}

    void registerSettings(Settings &settings)
    {
        settings.registerOnOff("tangential_reduce", tangentialReduce_, false);
        settings.registerOnOff("event_correction", eventCorrection_, true);
    }

    inline void postSettings(IContactHistorySetup *, ContactModelBase *) {}

    void connectToProperties(PropertyRegistry &registry)
    {
        registry.registerProperty("maxAdhesiveForce", &wetgran::createMaxAdhesiveForce);
        registry.registerProperty("adhesionStiffness", &wetgran::createAdhesionStiffness);
        registry.connect("maxAdhesiveForce", f0_, kCaller);
        registry.connect("adhesionStiffness", kc_, kCaller);

        const int maxType = registry.max_type();
        wetgran::checkPerTypePair(error, kStyle, "maxAdhesiveForce", "f0, N",
                                  wetgran::kPositive, f0_, maxType);
        wetgran::checkPerTypePair(error, kStyle, "adhesionStiffness", "k_c, N/m",
                                  wetgran::kPositive, kc_, maxType);

        if (force->cg_active()) error->cg(FLERR, kCaller);

        // f0/k_c does not depend on the radii; what LIGGGHTS follows does, so the smallest decide.
        double **f0 = f0_, **kc = kc_;
        wetgran::registerBondRange(lmp, owner_, kStyle, "range f0/k_c", wetgran::kLinearIrreversibleReserve, maxType,
                                   [f0, kc](int i, int j, double, double) {
                                       return wetgran::laws::linearIrreversibleRange(f0[i][j], kc[i][j]);
                                   });
    }

    // In contact: bond (if new) and add -f0 along the normal. With the event correction
    // (laws/event_correction.h) the step in which the pair touches applies the impulse of the
    // law's change of branch at the interpolated time of contact: from none to -f0 for a new
    // bond, from the gap branch back to -f0 for a bonded pair.
    void surfacesIntersect(SurfacesIntersectData &sidata, ForceData &i_forces, ForceData &j_forces)
    {
        const int itype = sidata.itype, jtype = sidata.jtype;
        const double f0 = f0_[itype][jtype], kc = kc_[itype][jtype];
        double *const bond = &sidata.contact_history[bondOffset_];
        double fn = -f0;
        const bool formed = bond[0] == 0.0;
        if (formed) {
            wetgran::checkBondRange(neighbor, error, kStyle, "range f0/k_c", wetgran::laws::linearIrreversibleRange(f0, kc),
                                    wetgran::kLinearIrreversibleReserve, sidata.radi, sidata.radj, sidata.is_wall);
            bond[0] = 1.0;
        }
        if (eventCorrection_) {
            using namespace wetgran::laws;
            const double gap = sidata.r - sidata.radsum;
            const LinearIrreversibleTouching touching = {f0};
            const LinearIrreversibleOnGap onGap = {f0, kc};
            fn = formed ? wetgran::lawOverStepInContact(sidata, gap, update->dt, NoBond(), touching)
                        : wetgran::lawOverStepInContact(sidata, gap, update->dt, onGap, touching);
        }
        if (sidata.contact_flags) *sidata.contact_flags |= CONTACT_COHESION_MODEL;

        if (tangentialReduce_) sidata.Fn += fn;
        wetgran::addNormalForce(fn, sidata.en, sidata.is_wall, sidata.area_ratio, i_forces, j_forces);
    }

    // Not touching: while bonded, -f0 - k_c*delta on the gap branch; past -f0/k_c the bond breaks.
    // With the event correction, the step that leaves contact or passes the range applies the
    // impulse of the change of branch (a kink of the law) at the interpolated time.
    void surfacesClose(SurfacesCloseData &scdata, ForceData &i_forces, ForceData &j_forces)
    {
        double *const bond = &scdata.contact_history[bondOffset_];
        if (bond[0] == 0.0) {
            if (scdata.contact_flags) *scdata.contact_flags &= ~CONTACT_COHESION_MODEL;
            return;
        }
        const int itype = scdata.itype, jtype = scdata.jtype;
        const double f0 = f0_[itype][jtype], kc = kc_[itype][jtype];
        const double r = std::sqrt(scdata.rsq);
        const double gap = r - scdata.radsum;
        double fn = wetgran::laws::linearIrreversibleForce(-gap, f0, kc);
        using namespace wetgran::laws;
        const LinearIrreversibleTouching touching = {f0};
        const LinearIrreversibleOnGap onGap = {f0, kc};
        if (fn == 0.0) {
            bond[0] = 0.0;
            if (scdata.contact_flags) *scdata.contact_flags &= ~CONTACT_COHESION_MODEL;
            if (!eventCorrection_) return;
            fn = wetgran::lawOverStep(scdata, gap, linearIrreversibleRange(f0, kc), update->dt, onGap, NoBond());
            if (fn == 0.0) return;
        } else {
            if (scdata.contact_flags) *scdata.contact_flags |= CONTACT_COHESION_MODEL;
            reachGuard_.check(lmp, kStyle, "range f0/k_c", linearIrreversibleRange(f0, kc), scdata, update->dt);
            if (eventCorrection_) fn = wetgran::lawOverStep(scdata, gap, 0.0, update->dt, touching, onGap);
        }
        scdata.has_force_update = true;
        const double rinv = 1.0 / r;
        const double en[3] = {scdata.delta[0] * rinv, scdata.delta[1] * rinv, scdata.delta[2] * rinv};
        wetgran::addNormalForce(fn, en, scdata.is_wall, scdata.area_ratio, i_forces, j_forces);
    }

    inline void endSurfacesIntersect(SurfacesIntersectData &, ForceData &, ForceData &) {}
    void beginPass(SurfacesIntersectData &, ForceData &, ForceData &) {}
    void endPass(SurfacesIntersectData &, ForceData &, ForceData &) {}

private:
    static constexpr const char *kStyle = "linear/irreversible";
    static constexpr const char *kCaller = "cohesion linear/irreversible";

    double **f0_;
    double **kc_;
    const int bondOffset_;
    IContactHistorySetup *const owner_;  // the pair style or the fix wall/gran of this instance
    bool tangentialReduce_;
    bool eventCorrection_;
    wetgran::ReachGuard reachGuard_;
};

} // namespace ContactModels
} // namespace LIGGGHTS

#endif // COHESION_MODEL_LINEAR_IRREVERSIBLE_H_
#endif
