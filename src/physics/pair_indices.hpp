/** @file
 *  @brief A particle's pair indices from the keep bits over its list, at an instruction-set level: what
 *  pass 2 and the central step's pass on the last pairs read the pairs of pass 1 through. */
#pragma once

#include <cstdint>

#include "physics/gather_avx2.hpp"
#include "physics/pass_types.hpp"

namespace fragsph {

/// Writes the neighbour indices of span's pairs, in list order, to pj (room for span.n + 16); returns
/// their number. At AVX2 and AVX-512 by a permutation table of eight entries: a 16-entry compress
/// (vpcompressd) made pass 2 4-9 % slower on the AVX-512 host (docs/performance.md, "How the pair passes
/// are made fast"). The scalar loop takes what the wide loop left. Inlined into the caller, whose level
/// it must have.
template <int Level>
[[gnu::always_inline]] inline std::uint32_t unpack_pair_indices(const PairSpan& span, std::uint32_t* pj) {
    std::uint32_t s = 0, k = 0;
#if FRAGSPH_ISA_LEVELS
    if constexpr (Level >= 3) k = avx2::pair_indices(span.keep, span.list, span.listed, pj, s);
#endif
    for (; s < span.listed; ++s) {  // the list, or what the wide loop left of it
        pj[k] = span.list[s];
        k += span.kept(s) ? 1u : 0u;
    }
    return k;
}

}  // namespace fragsph
