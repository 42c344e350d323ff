#include "register_variants.h"

#include "fused/register_fused_pairs.h"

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
    // Last: the fused loops replace the generated variants of the same hash.
    registerFusedPairLoops();
    std::cerr.rdbuf(cerr);
}
