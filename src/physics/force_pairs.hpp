/** @file
 *  @brief Pass 2 without artificial stress and hourglass penalty (the fragmentation runs) for a block of
 *  real particles, compiled for each instruction-set level (core/isa.hpp). Used by force_pass
 *  (sph_passes.hpp), whose contract it implements. */
#pragma once

#include <cstddef>
#include <vector>

#include "core/isa.hpp"
#include "core/particles.hpp"
#include "physics/pair_terms.hpp"
#include "physics/pass_types.hpp"

namespace fragsph {

/// Pass 2 for the real particles [i0, i1): P.acc, the viscous heating added to P.de, and mu_max. Reads
/// ws.records (pass 2's) and the compacted pairs of pass 1. Identical results at every isa.
void force_block(Isa isa, Particles& P, const SphParams& sp, const PassWorkspace& ws, Field& mu_max,
                 std::size_t i0, std::size_t i1);

}  // namespace fragsph
