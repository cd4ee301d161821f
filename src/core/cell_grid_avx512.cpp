/** @file
 *  @brief The candidate scan of the neighbour build at the AVX-512 level. The scalar scan spends ~8
 *  instructions per candidate, and only one candidate in seven is kept; here eight candidates share one
 *  distance test and the kept ones are packed in order by a compress. Same IEEE operations, same lists. */
#include "core/cell_grid.hpp"

#if FRAGSPH_ISA_LEVELS
#include <bit>

#include "core/intrinsics.hpp"

namespace fragsph {

std::uint32_t CellGrid::append_within_v4(std::uint32_t i, double r2max, std::uint32_t* out) const {
    Range near[9];
    const std::uint32_t si = reach_ranges(i, r2max, near);
    const __m512d xi = _mm512_set1_pd(sx_[si]), yi = _mm512_set1_pd(sy_[si]), zi = _mm512_set1_pd(sz_[si]);
    const __m512d r2 = _mm512_set1_pd(r2max);
    const __m256i self = _mm256_set1_epi32(static_cast<int>(i));
    // The coordinates' and indices' addresses in locals: the stores to out go through the intrinsics'
    // may-alias types, after which the members would be reloaded every group.
    const double *X = sx_.data(), *Y = sy_.data(), *Z = sz_.data();
    const std::uint32_t* J = order_.data();
    std::uint32_t m = 0;
    for (const auto& [lo, hi] : near) {
        for (std::uint32_t s = lo; s < hi; s += 8) {
            // The last group of a range loads only what is left (masked lanes are never read).
            const __mmask8 live = hi - s >= 8 ? 0xFF : static_cast<__mmask8>((1u << (hi - s)) - 1u);
            const __m512d dx = _mm512_sub_pd(xi, _mm512_maskz_loadu_pd(live, X + s));
            const __m512d dy = _mm512_sub_pd(yi, _mm512_maskz_loadu_pd(live, Y + s));
            const __m512d dz = _mm512_sub_pd(zi, _mm512_maskz_loadu_pd(live, Z + s));
            const __m512d d2 = _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy)),
                                             _mm512_mul_pd(dz, dz));
            const __m256i j = _mm256_maskz_loadu_epi32(live, J + s);
            const __mmask8 keep =
                _mm512_mask_cmp_pd_mask(live, d2, r2, _CMP_LT_OQ) & _mm256_cmpneq_epu32_mask(j, self);
            _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + m), _mm256_maskz_compress_epi32(keep, j));
            m += static_cast<std::uint32_t>(std::popcount(static_cast<unsigned>(keep)));
        }
    }
    return m;
}

}  // namespace fragsph
#endif
