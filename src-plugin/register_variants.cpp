#include "register_variants.h"

#include <iostream>
#include <sstream>
#include <vector>

namespace {

std::vector<Wetgran::VariantRegistrar> &registrars()
{
    static std::vector<Wetgran::VariantRegistrar> list;  // built on first use: no order fiasco
    return list;
}

} // namespace

bool Wetgran::addVariantRegistrar(VariantRegistrar registrar)
{
    registrars().push_back(registrar);
    return true;
}

void Wetgran::registerOptimizedVariants()
{
    std::ostringstream swallowed;
    std::streambuf *cerr = std::cerr.rdbuf(swallowed.rdbuf());
    for (VariantRegistrar registrar : registrars())
        registrar();
    std::cerr.rdbuf(cerr);
}
