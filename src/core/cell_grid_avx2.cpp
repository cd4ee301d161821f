/** @file
 *  @brief The candidate scan of the neighbour build at the AVX2 level (x86-64-v3): four candidates share
 *  one distance test, and the kept indices are packed in order by a permutation from a 16-entry table
 *  (core/pack_avx2.hpp; AVX2 has no compress). The last few candidates of a column range take the scalar
 * loop. Same IEEE operations, same lists as the scalar scan. */
#include "core/cell_grid.hpp"

#if FRAGSPH_ISA_LEVELS
#include "core/pack_avx2.hpp"

namespace fragsph {

std::uint32_t CellGrid::append_within_v3(std::uint32_t i, double r2max, std::uint32_t* out) const {
    Range near[9];
    const std::uint32_t si = reach_ranges(i, r2max, near);
    const double xs = sx_[si], ys = sy_[si], zs = sz_[si];
    const __m256d xi = _mm256_set1_pd(xs), yi = _mm256_set1_pd(ys), zi = _mm256_set1_pd(zs);
    const __m256d r2 = _mm256_set1_pd(r2max);
    const __m128i self = _mm_set1_epi32(static_cast<int>(i));
    // The coordinates' and indices' addresses in locals: the stores to out go through the intrinsics'
    // may-alias types, after which the members would be reloaded every group.
    const double *X = sx_.data(), *Y = sy_.data(), *Z = sz_.data();
    const std::uint32_t* J = order_.data();
    std::uint32_t m = 0;
    for (const auto& [lo, hi] : near) {
        std::uint32_t s = lo;
        for (; s + 4 <= hi; s += 4) {
            const __m256d dx = _mm256_sub_pd(xi, _mm256_loadu_pd(X + s));
            const __m256d dy = _mm256_sub_pd(yi, _mm256_loadu_pd(Y + s));
            const __m256d dz = _mm256_sub_pd(zi, _mm256_loadu_pd(Z + s));
            const __m256d d2 = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy)),
                                             _mm256_mul_pd(dz, dz));
            const __m128i j = _mm_loadu_si128(reinterpret_cast<const __m128i*>(J + s));
            const int within = _mm256_movemask_pd(_mm256_cmp_pd(d2, r2, _CMP_LT_OQ));
            const int is_self = _mm_movemask_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(j, self)));
            m += avx2::put_kept(out + m, within & ~is_self, j);
        }
        for (; s < hi; ++s) {  // the scalar scan's arithmetic for the rest of the range
            const double dx = xs - X[s], dy = ys - Y[s], dz = zs - Z[s];
            const std::uint32_t j = J[s];
            out[m] = j;
            m += (dx * dx + dy * dy + dz * dz < r2max) & (j != i) ? 1u : 0u;
        }
    }
    return m;
}

}  // namespace fragsph
#endif
