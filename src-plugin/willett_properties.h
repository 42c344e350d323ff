// Registry creator shared by the Willett styles (willett/capillary, willett/migration).
#ifndef WETGRAN_WILLETT_PROPERTIES_H
#define WETGRAN_WILLETT_PROPERTIES_H

#include "contact_models.h"
#include "global_properties.h"

namespace wetgran {
// contactAngle read in degrees without LIGGGHTS' own [0, 180] check: these styles allow
// [0, 90) and say so.
inline VectorProperty *createContactAngleDegrees(PropertyRegistry &registry, const char *caller, bool)
{
    return MODEL_PARAMS::createPerTypeProperty(registry, "contactAngle", caller);
}
} // namespace wetgran

#endif
