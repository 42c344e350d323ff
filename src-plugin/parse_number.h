// A command argument read as a number: all of it, finite. The caller names the argument and
// its allowed range in its own error message.
#ifndef WETGRAN_PARSE_NUMBER_H
#define WETGRAN_PARSE_NUMBER_H

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace wetgran {

inline bool parseFiniteNumber(const char *text, double &value)
{
    char *end = NULL;
    errno = 0;
    value = std::strtod(text, &end);
    return end != text && *end == '\0' && errno == 0 && std::isfinite(value);
}

} // namespace wetgran

#endif
