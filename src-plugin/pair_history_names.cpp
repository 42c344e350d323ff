#include "pair_history_names.h"

#include "fix_contact_history.h"
#include "sector/library_access.h"

namespace Wetgran {
namespace LibraryAccess {
WETGRAN_MEMBER_TAG(ContactHistoryIds, LAMMPS_NS::FixContactHistory, char **, history_id_)
}

std::vector<std::string> pairHistoryNames(LAMMPS_NS::FixContactHistory *history)
{
    std::vector<std::string> names;
    char **ids = history->*member(LibraryAccess::ContactHistoryIds());
    for (int k = 0; k < history->get_dnum(); ++k) names.push_back(ids[k] ? ids[k] : "");
    return names;
}
} // namespace Wetgran
