#include "sector/wall_history_names.h"

#include <cstdio>

#include "contact_models.h"
#include "fix_wall_gran.h"
#include "lammps.h"

namespace {

struct ModelName {
    const char *name;
    int id;
};

// Every submodel name LIGGGHTS and this package know, from the same style lists that fill
// LIGGGHTS' model factory.
const ModelName surfaceNames[] = {
#define SURFACE_MODEL(IDENTIFIER, NAME, ID) {#NAME, ID},
#include "style_surface_model.h"
#undef SURFACE_MODEL
};
const ModelName normalNames[] = {
#define NORMAL_MODEL(IDENTIFIER, NAME, ID) {#NAME, ID},
#include "style_normal_model.h"
#undef NORMAL_MODEL
};
const ModelName tangentialNames[] = {
#define TANGENTIAL_MODEL(IDENTIFIER, NAME, ID) {#NAME, ID},
#include "style_tangential_model.h"
#undef TANGENTIAL_MODEL
};
const ModelName cohesionNames[] = {
#define COHESION_MODEL(IDENTIFIER, NAME, ID) {#NAME, ID},
#include "style_cohesion_model.h"
#undef COHESION_MODEL
};
const ModelName rollingNames[] = {
#define ROLLING_MODEL(IDENTIFIER, NAME, ID) {#NAME, ID},
#include "style_rolling_model.h"
#undef ROLLING_MODEL
};

template <std::size_t N>
int64_t idOf(LAMMPS_NS::FixWallGran *wall, const char *category, const ModelName (&names)[N])
{
    for (std::size_t k = 0; k < N; ++k)
        if (wall->contact_match(category, names[k].name)) return names[k].id;
    return 0; // "off" in every category
}

class NameRecorder : public LIGGGHTS::IContactHistorySetup {
public:
    std::vector<std::string> names;
    virtual int add_history_value(std::string name, std::string)
    {
        names.push_back(name);
        return static_cast<int>(names.size()) - 1;
    }
};

} // namespace

std::vector<std::string> Wetgran::wallHistoryNames(LAMMPS_NS::LAMMPS *lmp, LAMMPS_NS::FixWallGran *wall)
{
    // Bit layout decoded by ContactModel<GranStyle<> > (contact_models.h).
    const int64_t hash = idOf(wall, "normal", normalNames) | (idOf(wall, "tangential", tangentialNames) << 6) |
                         (idOf(wall, "cohesion", cohesionNames) << 12) |
                         (idOf(wall, "rolling_friction", rollingNames) << 18) |
                         (idOf(wall, "surface", surfaceNames) << 24);
    NameRecorder recorder;
    // The generic model warns that it is not whitelisted: true, and irrelevant for a probe that
    // never computes a force, so its output is held back.
    FILE *screen = lmp->screen, *logfile = lmp->logfile;
    lmp->screen = 0;
    lmp->logfile = 0;
    {
        LIGGGHTS::ContactModels::ContactModel<LIGGGHTS::ContactModels::GranStyle<> > probe(lmp, &recorder, true, hash);
    }
    lmp->screen = screen;
    lmp->logfile = logfile;
    return recorder.names;
}
