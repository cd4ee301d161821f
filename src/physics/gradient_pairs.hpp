/** @file
 *  @brief Pass 1 for a block of real particles, compiled for each instruction-set level (core/isa.hpp).
 *  Used by gradient_pass (sph_passes.hpp), whose contract it implements. */
#pragma once

#include <cstddef>

#include "core/isa.hpp"
#include "core/neighbor_list.hpp"
#include "core/particles.hpp"
#include "physics/pass_types.hpp"

namespace fragsph {

/// Pass 1 for the real particles [out.i0, out.i1): P.corr, P.L, and their pairs within the support, into
/// out (ws.pair_off and ws.pair_n say where). ws.records must hold pass 1's records of every particle.
/// Identical results at every isa.
void gradient_block(Isa isa, Particles& P, const NeighborList& nl, const SphParams& sp, PassWorkspace& ws,
                    PairBlock& out);

}  // namespace fragsph
