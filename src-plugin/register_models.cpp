// Makes the names of this package's cohesion models known to LIGGGHTS' model factory, so that
// `pair_style gran ... cohesion linear/irreversible` and `fix wall/gran ... cohesion
// willett/capillary` parse. The list is generated from the COHESION_MODEL(...) lines of the
// headers in src-plugin/ (cmake/LiggghtsStyles.cmake).
#include "contact_models.h"

namespace {

struct RegisterModels {
    RegisterModels()
    {
        LIGGGHTS::ContactModels::Factory &factory = LIGGGHTS::ContactModels::Factory::instance();
#define COHESION_MODEL(CONSTANT, NAME, ID) \
        factory.addCohesionModel(#NAME, LIGGGHTS::ContactModels::CONSTANT);
#include "style_wetgran_cohesion_model.h"
#undef COHESION_MODEL
    }
};

const RegisterModels registerModels;

} // namespace
