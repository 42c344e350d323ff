// The optimized contact variants compiled by this package (generated register_variants_<group>.cpp,
// one translation unit a cohesion group, dry included) and when they enter LIGGGHTS' factories.
//
// LIGGGHTS registers its own variants in the LAMMPS constructor (RegisterGranularStyles), each
// overwriting an entry of the same key. Ours therefore go in after that constructor, so that the
// variants the library has too are replaced by ours: every variant a deck runs is compiled by
// this build, with its flags, and a cost ratio of two models compares like with like.
#ifndef WETGRAN_REGISTER_VARIANTS_H
#define WETGRAN_REGISTER_VARIANTS_H

namespace Wetgran {

typedef void (*VariantRegistrar)();

// Called during static initialization by each generated translation unit; returns true.
bool addVariantRegistrar(VariantRegistrar registrar);

// Adds every variant to the pair and wall factories; call after the LAMMPS object is built.
// The factory reports each replaced entry as a "Style collision" on std::cerr: expected here,
// and kept off the terminal.
void registerOptimizedVariants();

} // namespace Wetgran

#endif
