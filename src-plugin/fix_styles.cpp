#include "fix_styles.h"

#include <map>
#include <string>

#include "lammps.h"
#include "modify.h"
#include "sector/library_access.h"

namespace {
typedef std::map<std::string, Wetgran::FixCreator> FixMap;
} // namespace

// Modify keeps its fix styles in a private map filled from the compiled-in style_fix.h.
namespace Wetgran {
namespace LibraryAccess {
WETGRAN_MEMBER_TAG(ModifyFixMap, LAMMPS_NS::Modify, FixMap *, fix_map)
}

void addFixStyle(LAMMPS_NS::LAMMPS *lmp, const char *style, FixCreator create)
{
    FixMap *fixMap = lmp->modify->*member(LibraryAccess::ModifyFixMap());
    (*fixMap)[style] = create;
}
} // namespace Wetgran
