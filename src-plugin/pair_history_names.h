// Names of the pair style's contact-history values, in storage order (FixContactHistory keeps
// them in a non-public member, read through sector/library_access.h).
#ifndef WETGRAN_PAIR_HISTORY_NAMES_H
#define WETGRAN_PAIR_HISTORY_NAMES_H

#include <string>
#include <vector>

namespace LAMMPS_NS { class FixContactHistory; }

namespace Wetgran {
std::vector<std::string> pairHistoryNames(LAMMPS_NS::FixContactHistory *history);
}

#endif
