// Puts the fused pair loop (fused_linear_pair.h) in the pair factory for the linear contact with
// tangential history and each cohesion model it has been checked with: none, willett/capillary,
// linear/irreversible. Called by registerOptimizedVariants() after the generated variants, whose
// entries of the same hash it replaces.
#ifndef WETGRAN_REGISTER_FUSED_PAIRS_H
#define WETGRAN_REGISTER_FUSED_PAIRS_H

namespace Wetgran {
void registerFusedPairLoops();
}

#endif
