// The fused pair loop's variants and how it reads LIGGGHTS' sub-models: their coefficient tables,
// switches and history offset are non-public members, read through sector/library_access.h (the
// sub-models parse the settings and connect the properties themselves, so the fused loop sees
// exactly what LIGGGHTS' own loop would).
#include "fused/register_fused_pairs.h"

#include "fused/fused_linear_pair.h"
#include "sector/library_access.h"
#include "style_wetgran_cohesion_model.h"

namespace {

using namespace LIGGGHTS::ContactModels;
typedef NormalModel<HOOKE_STIFFNESS> LinearNormal;
typedef TangentialModel<TANGENTIAL_HISTORY> HistoryTangential;

// The cohesion models whose touching force has vector lanes (fused/cohesion_lanes.h).
template <int COHESION>
struct LanesOf {
    typedef Wetgran::NoLanes type;
};
template <>
struct LanesOf<COHESION_WILLETT_CAPILLARY> {
    typedef Wetgran::WillettLanes type;
};

template <int COHESION>
struct Variant {
    static const char *cohesionName();
    typedef GranStyle<HOOKE_STIFFNESS, TANGENTIAL_HISTORY, COHESION, ROLLING_OFF, SURFACE_DEFAULT> Style;
    typedef ContactModel<Style> Model;
    typedef LIGGGHTS::PairStyles::Granular<Model> Generic;
    typedef CohesionModel<COHESION> Cohesion;
    typedef typename LanesOf<COHESION>::type Lanes;
};

typedef Variant<COHESION_OFF> Dry;
typedef Variant<COHESION_WILLETT_CAPILLARY> Willett;
typedef Variant<COHESION_LINEAR_IRREVERSIBLE> LinearIrreversible;
template <> const char *Dry::cohesionName() { return "off"; }
template <> const char *Willett::cohesionName() { return "willett/capillary"; }
template <> const char *LinearIrreversible::cohesionName() { return "linear/irreversible"; }

} // namespace

namespace Wetgran {
namespace LibraryAccess {

WETGRAN_MEMBER_TAG(NormalKn, LinearNormal, double **, k_n)
WETGRAN_MEMBER_TAG(NormalKt, LinearNormal, double **, k_t)
WETGRAN_MEMBER_TAG(NormalGamman, LinearNormal, double **, gamma_n)
WETGRAN_MEMBER_TAG(NormalGammat, LinearNormal, double **, gamma_t)
WETGRAN_MEMBER_TAG(NormalTangentialDamping, LinearNormal, bool, tangential_damping)
WETGRAN_MEMBER_TAG(NormalAbsoluteDamping, LinearNormal, bool, absolute_damping)
WETGRAN_MEMBER_TAG(NormalLimitForce, LinearNormal, bool, limitForce)
WETGRAN_MEMBER_TAG(NormalElasticPotential, LinearNormal, bool, elasticpotflag_)
WETGRAN_MEMBER_TAG(NormalDissipated, LinearNormal, bool, dissipatedflag_)
WETGRAN_MEMBER_TAG(TangentialFriction, HistoryTangential, double **, coeffFrict)
WETGRAN_MEMBER_TAG(TangentialOffset, HistoryTangential, int, history_offset)
WETGRAN_MEMBER_TAG(TangentialHeating, HistoryTangential, bool, heating)
WETGRAN_MEMBER_TAG(TangentialHeatingTrack, HistoryTangential, bool, heating_track)
WETGRAN_MEMBER_TAG(TangentialElasticPotential, HistoryTangential, bool, elasticpotflag_)
WETGRAN_MEMBER_TAG(TangentialDissipated, HistoryTangential, bool, dissipatedflag_)

// The generic style's contact model and its sub-models, one set of tags per variant.
#define WETGRAN_FUSED_ACCESS(V)                                                                       \
    typedef V::Generic V##Generic;                                                                    \
    typedef V::Model V##Model;                                                                        \
    WETGRAN_MEMBER_TAG(V##GenericModel, V##Generic, V##Model, cmodel)                                 \
    WETGRAN_MEMBER_TAG(V##ModelNormal, V##Model, LinearNormal, normalModel)                           \
    WETGRAN_MEMBER_TAG(V##ModelTangential, V##Model, HistoryTangential, tangentialModel)              \
    WETGRAN_MEMBER_TAG(V##ModelCohesion, V##Model, V::Cohesion, cohesionModel)

WETGRAN_FUSED_ACCESS(Dry)
WETGRAN_FUSED_ACCESS(Willett)
WETGRAN_FUSED_ACCESS(LinearIrreversible)
#undef WETGRAN_FUSED_ACCESS

} // namespace LibraryAccess
} // namespace Wetgran

namespace {

using namespace Wetgran::LibraryAccess;

// A variant's sub-models, reached with its tags above.
template <typename V, typename ModelTag, typename NormalTag, typename TangentialTag, typename CohesionTag>
struct Access {
    typedef typename V::Generic Generic;
    typedef typename V::Cohesion Cohesion;
    typedef typename V::Lanes Lanes;
    static const bool HAS_COHESION = V::Style::COHESION != COHESION_OFF;
    static const char *cohesionName() { return V::cohesionName(); }

    static typename V::Model &model(Generic &generic) { return generic.*member(ModelTag()); }
    static Cohesion &cohesion(Generic &generic) { return model(generic).*member(CohesionTag()); }

    static Wetgran::LinearContactSetup setup(Generic &generic)
    {
        LinearNormal &normal = model(generic).*member(NormalTag());
        HistoryTangential &tangential = model(generic).*member(TangentialTag());
        Wetgran::LinearContactSetup setup;
        setup.kn = normal.*member(NormalKn());
        setup.kt = normal.*member(NormalKt());
        setup.gamman = normal.*member(NormalGamman());
        setup.gammat = normal.*member(NormalGammat());
        setup.mu = tangential.*member(TangentialFriction());
        setup.tangentialDamping = normal.*member(NormalTangentialDamping());
        setup.absoluteDamping = normal.*member(NormalAbsoluteDamping());
        setup.limitForce = normal.*member(NormalLimitForce());
        setup.energyTracking = normal.*member(NormalElasticPotential()) || normal.*member(NormalDissipated())
            || tangential.*member(TangentialHeating()) || tangential.*member(TangentialHeatingTrack())
            || tangential.*member(TangentialElasticPotential()) || tangential.*member(TangentialDissipated());
        setup.shearOffset = tangential.*member(TangentialOffset());
        return setup;
    }

    static LIGGGHTS::PairStyles::IGranularPairStyle *create(LAMMPS_NS::LAMMPS *lmp, LAMMPS_NS::PairGran *parent,
                                                           int64_t hash)
    {
        return new Wetgran::FusedLinearPair<Access>(lmp, parent, hash);
    }

    static void registerIn(LIGGGHTS::PairStyles::Factory &factory)
    {
        factory.addStyle("gran", V::Style::HASHCODE, &create);
    }
};

#define WETGRAN_FUSED_VARIANT(V) Access<V, V##GenericModel, V##ModelNormal, V##ModelTangential, V##ModelCohesion>

} // namespace

void Wetgran::registerFusedPairLoops()
{
    LIGGGHTS::PairStyles::Factory &factory = LIGGGHTS::PairStyles::Factory::instance();
    WETGRAN_FUSED_VARIANT(Dry)::registerIn(factory);
    WETGRAN_FUSED_VARIANT(Willett)::registerIn(factory);
    WETGRAN_FUSED_VARIANT(LinearIrreversible)::registerIn(factory);
}
