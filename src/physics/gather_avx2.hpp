/** @file
 *  @brief Stage 1 of pass 1 (gradient_pairs.cpp) at the AVX2 level (x86-64-v3): the listed neighbours four
 *  at a time, each 64-byte record loaded as two halves and transposed (4 x 4) into columns; the pairs within
 *  the support are packed to the front by permutations from a 16-entry table, AVX2 having no compress. The
 *  same IEEE operations in the same order as the scalar loop and the same pairs in the same order, so every
 *  level gives the same bits (test IsaLevels). Pass 2's stage 1 (gather_force) likewise: four records at a
 *  time in five quarters, the per-pair terms in vectors, added to lanes 0-3 or 4-7 of the stress sums.
 */
#pragma once

#include <cstdint>

#include "physics/gather_avx512.hpp"  // PairColumns
#include "physics/pass_types.hpp"

#if FRAGSPH_ISA_LEVELS
#include "core/pack_avx2.hpp"

namespace fragsph::avx2 {

/// Records r[0..3] (four doubles each) as four columns.
[[gnu::target("arch=x86-64-v3")]] inline void transpose4(const __m256d r[4], __m256d c[4]) {
    const __m256d t0 = _mm256_unpacklo_pd(r[0], r[1]), t1 = _mm256_unpackhi_pd(r[0], r[1]);
    const __m256d t2 = _mm256_unpacklo_pd(r[2], r[3]), t3 = _mm256_unpackhi_pd(r[2], r[3]);
    c[0] = _mm256_permute2f128_pd(t0, t2, 0x20), c[1] = _mm256_permute2f128_pd(t1, t3, 0x20);
    c[2] = _mm256_permute2f128_pd(t0, t2, 0x31), c[3] = _mm256_permute2f128_pd(t1, t3, 0x31);
}

/// As avx512::gather_pairs, for the first (count / 4) * 4 listed neighbours. PairSupport (variable h
/// without contact planes, where GradientNode::aux holds h): a pair is kept within its own support,
/// r2 <= (h_i + h_j)^2 (1 + 1e-9), as the scalar loop keeps it, not within skip_r2.
template <bool Contact, bool PairSupport, bool Indices>
[[gnu::target("arch=x86-64-v3")]] inline std::uint32_t gather_pairs(
    const GradientNode* nodes, const GradientNode& me, const std::uint32_t* idx, std::uint32_t count,
    double skip_r2, const avx512::PairColumns& col, std::uint32_t* pj, std::uint32_t m, std::uint64_t* bits) {
    const __m256d mx = _mm256_set1_pd(me.x), my = _mm256_set1_pd(me.y), mz = _mm256_set1_pd(me.z);
    const __m256d mvx = _mm256_set1_pd(me.vx), mvy = _mm256_set1_pd(me.vy), mvz = _mm256_set1_pd(me.vz);
    const __m256d skip = _mm256_set1_pd(skip_r2), two = _mm256_set1_pd(2.0), one = _mm256_set1_pd(1.0);
    const __m256d mc2 = _mm256_set1_pd(me.aux - 2.0);
    const __m256d mh = _mm256_set1_pd(me.aux), margin = _mm256_set1_pd(1.0 + 1e-9);
    for (std::uint32_t s = 0; s + 4 <= count; s += 4) {
        __m256d lo[4], hi[4], a[4], b[4];
        for (int q = 0; q < 4; ++q) {
            const GradientNode& nb = nodes[idx[s + q]];
            lo[q] = _mm256_load_pd(&nb.x), hi[q] = _mm256_load_pd(&nb.vy);
        }
        transpose4(lo, a);  // x y z vx
        transpose4(hi, b);  // vy vz vol aux
        const __m256d dx = _mm256_sub_pd(mx, a[0]), dy = _mm256_sub_pd(my, a[1]),
                      dz = _mm256_sub_pd(mz, a[2]);
        const __m256d r2 =
            _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy)), _mm256_mul_pd(dz, dz));
        __m256d lim = skip;
        if constexpr (PairSupport) {
            const __m256d hs = _mm256_add_pd(mh, b[3]);
            lim = _mm256_mul_pd(_mm256_mul_pd(hs, hs), margin);
        }
        const int keep = _mm256_movemask_pd(_mm256_cmp_pd(r2, lim, _CMP_NGT_UQ));  // !(r2 > lim)
        const __m256i order = double_order(keep);
        put_kept(col.x + m, order, dx), put_kept(col.y + m, order, dy), put_kept(col.z + m, order, dz);
        put_kept(col.r2 + m, order, r2), put_kept(col.u + m, order, _mm256_sub_pd(a[3], mvx));
        put_kept(col.v + m, order, _mm256_sub_pd(b[0], mvy)),
            put_kept(col.w + m, order, _mm256_sub_pd(b[1], mvz));
        put_kept(col.vol + m, order, b[2]);
        if constexpr (Contact) {
            const __m256d held = _mm256_cmp_pd(b[3], two, _CMP_GE_OQ);
            put_kept(col.cw + m, order, _mm256_blendv_pd(_mm256_mul_pd(b[3], mc2), one, held));
        }
        if constexpr (Indices)
            put_kept(pj + m, keep, _mm_loadu_si128(reinterpret_cast<const __m128i*>(idx + s)));
        m += static_cast<std::uint32_t>(std::popcount(static_cast<unsigned>(keep)));
        bits[s / 64] |= static_cast<std::uint64_t>(keep) << (s % 64);  // s is a multiple of 4
    }
    return m;
}

/// As avx512::compact_pairs, four pairs at a time: the factors F != 0 to pf, packed to the front.
[[gnu::target("arch=x86-64-v3")]] inline std::uint32_t compact_pairs(const double* F, std::uint32_t m,
                                                                     double* pf, std::uint32_t& done) {
    std::uint32_t k = 0, t = 0;
    for (; t + 4 <= m; t += 4) {
        const __m256d f = _mm256_loadu_pd(F + t);
        const int keep = _mm256_movemask_pd(_mm256_cmp_pd(f, _mm256_setzero_pd(), _CMP_NEQ_UQ));
        put_kept(pf + k, double_order(keep), f);
        k += static_cast<std::uint32_t>(std::popcount(static_cast<unsigned>(keep)));
    }
    done = t;
    return k;
}

/// As avx512::pair_indices, eight list entries (one byte of keep bits) at a time, for the first
/// (listed / 8) * 8; sets done to those handled.
[[gnu::target("arch=x86-64-v3")]] inline std::uint32_t pair_indices(const std::uint64_t* keep,
                                                                    const std::uint32_t* list,
                                                                    std::uint32_t listed, std::uint32_t* out,
                                                                    std::uint32_t& done) {
    const auto* bytes = reinterpret_cast<const unsigned char*>(keep);  // bits s .. s + 7 in byte s / 8 (x86)
    std::uint32_t k = 0, s = 0;
    for (; s + 8 <= listed; s += 8)
        k += put_kept8(out + k, bytes[s / 8], _mm256_loadu_si256(reinterpret_cast<const __m256i*>(list + s)));
    done = s;
    return k;
}

/// One row of T_j u: (T0 ux + T1 uy) + T2 uz, grouped as the scalar expression groups it.
[[gnu::target("arch=x86-64-v3")]] inline __m256d stress_row(__m256d t0, __m256d t1, __m256d t2, __m256d ux,
                                                            __m256d uy, __m256d uz) {
    return _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(t0, ux), _mm256_mul_pd(t1, uy)), _mm256_mul_pd(t2, uz));
}

/// Pass 2's stage 1 for the first (count / 4) * 4 pairs, as avx512::gather_force (the same columns, the
/// same sums in the same lanes: a group of four starting at s fills lanes s mod 8 to s mod 8 + 3); with VarH
/// also each pair's mean smoothing length into hh. The factors are doubles, or floats (single-precision
/// pairs) widened exactly on load.
[[gnu::target("arch=x86-64-v3")]] inline __m256d load_factors(const double* p) {
    return _mm256_loadu_pd(p);
}
[[gnu::target("arch=x86-64-v3")]] inline __m256d load_factors(const float* p) {
    return _mm256_cvtps_pd(_mm_loadu_ps(p));
}

/// One group of four pairs from s of pass 2's stage 1, its sums added to a (su x y z, fs x y z).
template <bool VarH, class FT>
[[gnu::target("arch=x86-64-v3"), gnu::always_inline]] inline void force_group(
    const ForceNode* nodes, const std::uint32_t* pj, const FT* pf, std::uint32_t s,
    const avx512::ForceColumns& col, double* hh, const __m256d m[7], __m256d a[6]) {
    const __m256d mx = m[0], my = m[1], mz = m[2], mvx = m[3], mvy = m[4], mvz = m[5], mh = m[6];
    const __m256d half = _mm256_set1_pd(0.5);
    // Quarter k of the four records: x y z vx | vy vz vol mass | rho cs T0 T1 | T2 T3 T4 T5 | T6 T7 T8 h.
    __m256d c[5][4];
    for (int k = 0; k < 5; ++k) {
        __m256d r[4];
        for (int q = 0; q < 4; ++q) r[q] = _mm256_load_pd(&nodes[pj[s + q]].x + 4 * k);
        transpose4(r, c[k]);
    }
    const __m256d f = load_factors(pf + s);
    const __m256d dx = _mm256_sub_pd(mx, c[0][0]), dy = _mm256_sub_pd(my, c[0][1]),
                  dz = _mm256_sub_pd(mz, c[0][2]);
    const __m256d gx = _mm256_mul_pd(dx, f), gy = _mm256_mul_pd(dy, f), gz = _mm256_mul_pd(dz, f);
    const __m256d vol = c[1][2];
    const __m256d ux = _mm256_mul_pd(vol, gx), uy = _mm256_mul_pd(vol, gy), uz = _mm256_mul_pd(vol, gz);
    a[0] = _mm256_add_pd(a[0], ux), a[1] = _mm256_add_pd(a[1], uy), a[2] = _mm256_add_pd(a[2], uz);
    a[3] = _mm256_add_pd(a[3], stress_row(c[2][2], c[2][3], c[3][0], ux, uy, uz));
    a[4] = _mm256_add_pd(a[4], stress_row(c[3][1], c[3][2], c[3][3], ux, uy, uz));
    a[5] = _mm256_add_pd(a[5], stress_row(c[4][0], c[4][1], c[4][2], ux, uy, uz));
    _mm256_storeu_pd(col.dx + s, dx), _mm256_storeu_pd(col.dy + s, dy), _mm256_storeu_pd(col.dz + s, dz);
    _mm256_storeu_pd(col.dvx + s, _mm256_sub_pd(mvx, c[0][3]));
    _mm256_storeu_pd(col.dvy + s, _mm256_sub_pd(mvy, c[1][0]));
    _mm256_storeu_pd(col.dvz + s, _mm256_sub_pd(mvz, c[1][1]));
    _mm256_storeu_pd(col.f + s, f), _mm256_storeu_pd(col.mass + s, c[1][3]);
    _mm256_storeu_pd(col.rho + s, c[2][0]), _mm256_storeu_pd(col.cs + s, c[2][1]);
    if constexpr (VarH) _mm256_storeu_pd(hh + s, _mm256_mul_pd(half, _mm256_add_pd(mh, c[4][3])));
}

template <bool VarH, class FT>
[[gnu::target("arch=x86-64-v3")]] inline std::uint32_t gather_force(
    const ForceNode* nodes, const ForceNode& me, const std::uint32_t* pj, const FT* pf, std::uint32_t count,
    const avx512::ForceColumns& col, double* hh, double (*su)[8], double (*fs)[8]) {
    static_assert(sizeof(ForceNode) == 160 && alignof(ForceNode) >= 32, "quarters of 32 aligned bytes");
    const __m256d m[7] = {_mm256_set1_pd(me.x),  _mm256_set1_pd(me.y),  _mm256_set1_pd(me.z),
                          _mm256_set1_pd(me.vx), _mm256_set1_pd(me.vy), _mm256_set1_pd(me.vz),
                          _mm256_set1_pd(me.h)};
    __m256d lo[6], hi[6];  // lanes 0-3 and 4-7 of su (x, y, z) and fs (x, y, z)
    for (int c = 0; c < 3; ++c) {
        lo[c] = _mm256_loadu_pd(su[c]), hi[c] = _mm256_loadu_pd(su[c] + 4);
        lo[3 + c] = _mm256_loadu_pd(fs[c]), hi[3 + c] = _mm256_loadu_pd(fs[c] + 4);
    }
    std::uint32_t s = 0;
    for (; s + 8 <= count; s += 8)
        force_group<VarH>(nodes, pj, pf, s, col, hh, m, lo),
            force_group<VarH>(nodes, pj, pf, s + 4, col, hh, m, hi);
    if (s + 4 <= count) force_group<VarH>(nodes, pj, pf, s, col, hh, m, lo), s += 4;
    for (int c = 0; c < 3; ++c) {
        _mm256_storeu_pd(su[c], lo[c]), _mm256_storeu_pd(su[c] + 4, hi[c]);
        _mm256_storeu_pd(fs[c], lo[3 + c]), _mm256_storeu_pd(fs[c] + 4, hi[3 + c]);
    }
    return s;
}

}  // namespace fragsph::avx2
#endif
