#include "run_time_styles.h"

#include <map>
#include <string>

#include "lammps.h"
#include "modify.h"
#include "sector/library_access.h"

namespace {
typedef std::map<std::string, Wetgran::FixCreator> FixMap;
typedef std::map<std::string, Wetgran::ComputeCreator> ComputeMap;
} // namespace

// Modify keeps its styles in private maps filled from the compiled-in style_fix.h and
// style_compute.h (creators of the same signatures as ours).
namespace Wetgran {
namespace LibraryAccess {
WETGRAN_MEMBER_TAG(ModifyFixMap, LAMMPS_NS::Modify, FixMap *, fix_map)
WETGRAN_MEMBER_TAG(ModifyComputeMap, LAMMPS_NS::Modify, ComputeMap *, compute_map)
}

void addFixStyle(LAMMPS_NS::LAMMPS *lmp, const char *style, FixCreator create)
{
    FixMap *fixMap = lmp->modify->*member(LibraryAccess::ModifyFixMap());
    (*fixMap)[style] = create;
}

void addComputeStyle(LAMMPS_NS::LAMMPS *lmp, const char *style, ComputeCreator create)
{
    ComputeMap *computeMap = lmp->modify->*member(LibraryAccess::ModifyComputeMap());
    (*computeMap)[style] = create;
}
} // namespace Wetgran
