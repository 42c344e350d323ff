// The fallback for sub-model combinations without an optimized variant.
//
// LIGGGHTS' factories hand any combination they have no variant for to the generic contact
// model ContactModel<GranStyle<> >, which picks each sub-model at run time from the
// style_*_model.h lists it was compiled with. The library's copy knows only LIGGGHTS' models and
// stops with "Unknown cohesion model" for ours. This translation unit compiles the same generic
// model against the generated lists (LIGGGHTS' models and ours) and puts it in the factories'
// fallback slot, so every combination of normal, tangential, rolling and surface model runs with
// our cohesion styles: unoptimized (virtual calls per sub-model, LIGGGHTS' own warning says so)
// where no variant is registered, optimized where one is.
#include "register_generic.h"

#include <iostream>
#include <sstream>
#include <string>

#include "contact_models.h"
// The packaged fix_insert_stream_predefined.h (a premium stub that pair_gran_base.h includes)
// derives from FixInsertStream without including its header.
#include "fix_insert_stream.h"
#include "pair_gran_base.h"
#include "fix_wall_gran_base.h"
#include "comm.h"
#include "error.h"
#include "lammps.h"
#include "optimized_variants.h"

namespace {

using namespace LIGGGHTS;
using namespace LIGGGHTS::ContactModels;
typedef ContactModel<GranStyle<> > GenericModel;

int field(int64_t hash, int shift) { return static_cast<int>((hash >> shift) & ((1 << 6) - 1)); }

// The deck's words for the sub-models of a variant hash, from the same lists the model uses.
std::string describe(int64_t hash)
{
    std::ostringstream text;
    text << "model";
#define NORMAL_MODEL(C, NAME, ID) if (ID == field(hash, 0)) text << " " #NAME;
#include "style_normal_model.h"
#undef NORMAL_MODEL
    text << " tangential";
    if (field(hash, 6) == TANGENTIAL_OFF) text << " off";
#define TANGENTIAL_MODEL(C, NAME, ID) if (ID == field(hash, 6)) text << " " #NAME;
#include "style_tangential_model.h"
#undef TANGENTIAL_MODEL
    text << " cohesion";
    if (field(hash, 12) == COHESION_OFF) text << " off";
#define COHESION_MODEL(C, NAME, ID) if (ID == field(hash, 12)) text << " " #NAME;
#include "style_cohesion_model.h"
#undef COHESION_MODEL
    text << " rolling_friction";
    if (field(hash, 18) == ROLLING_OFF) text << " off";
#define ROLLING_MODEL(C, NAME, ID) if (ID == field(hash, 18)) text << " " #NAME;
#include "style_rolling_model.h"
#undef ROLLING_MODEL
    text << " surface";
#define SURFACE_MODEL(C, NAME, ID) if (ID == field(hash, 24)) text << " " #NAME;
#include "style_surface_model.h"
#undef SURFACE_MODEL
    return text.str();
}

void noteGeneric(LAMMPS_NS::LAMMPS *lmp, const std::string &what, int64_t hash)
{
    if (lmp->comm->me != 0) return;
    std::string note = what + " (" + describe(hash) + ") has no optimized variant in "
        "this build: it runs LIGGGHTS' generic contact model with this package's models, slower "
        "(LIGGGHTS puts it at up to 20%; rebuilding LIGGGHTS, as its warning says, is not needed). Optimized: " WETGRAN_OPTIMIZED_VARIANTS;
    lmp->error->warning(FLERR, note.c_str());
}

// Combinations that cannot run in this build stop here, before LIGGGHTS' own message, with
// the combination and what works instead.
void refuseUnsupported(LAMMPS_NS::LAMMPS *lmp, const std::string &what, int64_t hash)
{
#ifndef SUPERQUADRIC_ACTIVE_FLAG
    // Debian's LIGGGHTS is built without superquadric particles: its surface model is a stub.
    if (field(hash, 24) == SURFACE_SUPERQUADRIC) {
        std::string message = what + " (" + describe(hash) + "): this LIGGGHTS build has no "
            "superquadric particles, so 'surface superquadric' cannot run. Use surface default "
            "(any normal, tangential and rolling_friction model; optimized: " WETGRAN_OPTIMIZED_VARIANTS
            ") or surface multicontact (with fix multicontact/halfspace)";
        lmp->error->all(FLERR, message.c_str());
    }
#endif
}

PairStyles::IGranularPairStyle *createGenericPair(LAMMPS_NS::LAMMPS *lmp, LAMMPS_NS::PairGran *parent,
                                                  int64_t hash)
{
    refuseUnsupported(lmp, "pair_style gran", hash);
    PairStyles::IGranularPairStyle *style = new PairStyles::Granular<GenericModel>(lmp, parent, hash);
    noteGeneric(lmp, "pair_style gran", hash);
    return style;
}

Walls::IGranularWall *createGenericWall(LAMMPS_NS::LAMMPS *lmp, LAMMPS_NS::FixWallGran *parent,
                                        int64_t hash)
{
    refuseUnsupported(lmp, std::string("fix ") + parent->id + " wall/gran", hash);
    Walls::IGranularWall *wall = new Walls::Granular<GenericModel>(lmp, parent, hash);
    noteGeneric(lmp, std::string("fix ") + parent->id + " wall/gran", hash);
    return wall;
}

// Replaces a factory entry the library made; AbstractFactory::addStyle reports every
// replacement as a "Style collision" on std::cerr, which is expected here and kept off it.
template <typename Factory, typename Creator>
void replaceStyle(Factory &factory, int64_t hash, Creator creator)
{
    std::ostringstream swallowed;
    std::streambuf *cerr = std::cerr.rdbuf(swallowed.rdbuf());
    factory.addStyle("gran", static_cast<int>(hash), creator);
    std::cerr.rdbuf(cerr);
}

} // namespace

void Wetgran::installGenericContactModel()
{
    const int64_t fallback = GranStyle<>::HASHCODE;
    replaceStyle(PairStyles::Factory::instance(), fallback, &createGenericPair);
    replaceStyle(Walls::Factory::instance(), fallback, &createGenericWall);
}
