/** @file
 *  @brief Stage 1 of pass 1 (gradient_pairs.cpp) at the AVX2 level (x86-64-v3), in two sweeps over the
 *  list: the listed neighbours four at a time tested against the support from their positions (and h), the
 *  kept ones' indices packed to the front by a permutation from a 16-entry table (AVX2 having no compress);
 *  then the kept neighbours' 64-byte records loaded as two halves and transposed (4 x 4) into columns. The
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

/// Quarter k (four doubles from 4 k) of four records (32-byte aligned) as four columns.
[[gnu::target("arch=x86-64-v3"), gnu::always_inline]] inline void quarter(const double* const rec[4], int k,
                                                                          __m256d c[4]) {
    __m256d r[4];
    for (int q = 0; q < 4; ++q) r[q] = _mm256_load_pd(rec[q] + 4 * k);
    transpose4(r, c);
}

/// The broadcast fields of particle i that both sweeps of pass 1's stage 1 subtract from.
struct Own {
    __m256d x, y, z, h;
};

/// The support test of four listed neighbours from their positions (and h) alone: dx, dy, dz, r2 and, with
/// PairSupport, h_i + h_j, by the operations, in the order, of the scalar loop.
struct SupportTest {
    __m256d dx, dy, dz, r2, hs;
};
/// dx, dy, dz and r2 of four neighbours from their position columns c[0..2] (hs left 0): the one definition
/// both sweeps use, so the second forms the first's values to the bit.
[[gnu::target("arch=x86-64-v3"), gnu::always_inline]] inline SupportTest differences(const __m256d c[3],
                                                                                     const Own& me) {
    SupportTest t;
    t.dx = _mm256_sub_pd(me.x, c[0]), t.dy = _mm256_sub_pd(me.y, c[1]), t.dz = _mm256_sub_pd(me.z, c[2]);
    t.r2 = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(t.dx, t.dx), _mm256_mul_pd(t.dy, t.dy)),
                         _mm256_mul_pd(t.dz, t.dz));
    t.hs = _mm256_setzero_pd();
    return t;
}
template <bool PairSupport>
[[gnu::target("arch=x86-64-v3"), gnu::always_inline]] inline SupportTest support_test(
    const double* const rec[4], const Own& me) {
    __m256d r[4], c[4];
    for (int q = 0; q < 4; ++q) r[q] = _mm256_load_pd(rec[q]);
    transpose4(r, c);  // x y z (vx unused: its permute is dropped)
    SupportTest t = differences(c, me);
    if constexpr (PairSupport) {  // aux, each record's last double: the upper halves of the second quarters
        for (int q = 0; q < 4; ++q) r[q] = _mm256_load_pd(rec[q] + 4);
        const __m256d a01 = _mm256_unpackhi_pd(r[0], r[1]), a23 = _mm256_unpackhi_pd(r[2], r[3]);
        t.hs = _mm256_add_pd(me.h, _mm256_permute2f128_pd(a01, a23, 0x31));
    }
    return t;
}

/// As avx512::gather_pairs, for the first (count / 4) * 4 listed neighbours of particle i, in two sweeps.
/// The first tests each listed neighbour's support from its position (and h) and packs the kept ones'
/// indices to pj (one in-lane permutation of four indices); the second transposes the kept neighbours'
/// records straight into the columns, four pairs at a time, forming their differences again by the same
/// operations (the same bits). One sweep that packed the nine columns of every listed group (a
/// lane-crossing permutation each) was bound by the shuffle pipe (docs/performance.md). pj needs room for
/// count + 4 indices: the last group is padded with i's own record, whose columns the caller overwrites.
/// PairSupport (variable h without contact planes, where GradientNode::aux holds h): a pair is kept within
/// its own support, r2 <= (h_i + h_j)^2 (1 + 1e-9), as the scalar loop keeps it, not within skip_r2, and
/// its mean h 0.5 (h_i + h_j) goes to col.hh. The columns' addresses are held in locals: the unaligned
/// stores may alias anything, so GCC would reload them from col after each.
template <bool Contact, bool PairSupport>
[[gnu::target("arch=x86-64-v3")]] inline std::uint32_t gather_pairs(const GradientNode* nodes,
                                                                    std::uint32_t i, const std::uint32_t* idx,
                                                                    std::uint32_t count, double skip_r2,
                                                                    const avx512::PairColumns& col,
                                                                    std::uint32_t* pj, std::uint64_t* bits) {
    const GradientNode me = nodes[i];
    const Own own{_mm256_set1_pd(me.x), _mm256_set1_pd(me.y), _mm256_set1_pd(me.z), _mm256_set1_pd(me.aux)};
    const __m256d skip = _mm256_set1_pd(skip_r2), margin = _mm256_set1_pd(1.0 + 1e-9);
    std::size_t m = 0;
    const std::size_t whole = count / 4 * 4;
    for (std::size_t s = 0; s < whole; s += 4) {
        const std::uint32_t* js = idx + s;
        const double* rec[4];
        for (int q = 0; q < 4; ++q) rec[q] = &nodes[js[q]].x;
        const SupportTest t = support_test<PairSupport>(rec, own);
        const __m256d lim = PairSupport ? _mm256_mul_pd(_mm256_mul_pd(t.hs, t.hs), margin) : skip;
        const int keep = _mm256_movemask_pd(_mm256_cmp_pd(t.r2, lim, _CMP_NGT_UQ));  // !(r2 > lim)
        m += put_kept(pj + m, keep, _mm_loadu_si128(reinterpret_cast<const __m128i*>(js)));
        bits[s / 64] |= static_cast<std::uint64_t>(keep) << (s % 64);  // s is a multiple of 4
    }
    for (std::size_t q = 0; q < 4; ++q) pj[m + q] = i;
    double *X = col.x, *Y = col.y, *Z = col.z, *R2 = col.r2, *U = col.u, *V = col.v, *W = col.w;
    double *VOL = col.vol, *HH = col.hh, *CW = col.cw;
    const __m256d mvx = _mm256_set1_pd(me.vx), mvy = _mm256_set1_pd(me.vy), mvz = _mm256_set1_pd(me.vz);
    const __m256d two = _mm256_set1_pd(2.0), one = _mm256_set1_pd(1.0), mc2 = _mm256_set1_pd(me.aux - 2.0);
    const __m256d half = _mm256_set1_pd(0.5);
    for (std::size_t k = 0; k < m; k += 4) {
        const std::uint32_t* jk = pj + k;
        const double* rec[4];
        for (int q = 0; q < 4; ++q) rec[q] = &nodes[jk[q]].x;
        __m256d a[4], b[4];
        quarter(rec, 0, a);  // x y z vx
        quarter(rec, 1, b);  // vy vz vol aux
        const SupportTest t = differences(a, own);
        _mm256_storeu_pd(X + k, t.dx), _mm256_storeu_pd(Y + k, t.dy), _mm256_storeu_pd(Z + k, t.dz);
        _mm256_storeu_pd(R2 + k, t.r2), _mm256_storeu_pd(U + k, _mm256_sub_pd(a[3], mvx));
        _mm256_storeu_pd(V + k, _mm256_sub_pd(b[0], mvy)), _mm256_storeu_pd(W + k, _mm256_sub_pd(b[1], mvz));
        _mm256_storeu_pd(VOL + k, b[2]);
        if constexpr (PairSupport) _mm256_storeu_pd(HH + k, _mm256_mul_pd(half, _mm256_add_pd(own.h, b[3])));
        if constexpr (Contact) {
            const __m256d held = _mm256_cmp_pd(b[3], two, _CMP_GE_OQ);
            _mm256_storeu_pd(CW + k, _mm256_blendv_pd(_mm256_mul_pd(b[3], mc2), one, held));
        }
    }
    return static_cast<std::uint32_t>(m);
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

/// The pairs' neighbour indices from pass 1's keep bits (PairSpan::indices), eight list entries (one
/// byte of keep bits) at a time, for the first (listed / 8) * 8: writes them to out (a whole group of 8
/// past them; the caller's slack), sets done to the entries handled and returns how many.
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

/// Four lanes of pass 2's stress sums: sum u = V_j g and sum T_j u, x y z each.
struct ForceSums {
    __m256d ux, uy, uz, fx, fy, fz;
};

/// Lanes half .. half + 3 of the sums into su (x, y, z) and fs (x, y, z).
[[gnu::target("arch=x86-64-v3"), gnu::always_inline]] inline void store_sums(const ForceSums& a,
                                                                             double (*su)[8], double (*fs)[8],
                                                                             int half) {
    _mm256_storeu_pd(su[0] + half, a.ux), _mm256_storeu_pd(su[1] + half, a.uy);
    _mm256_storeu_pd(su[2] + half, a.uz), _mm256_storeu_pd(fs[0] + half, a.fx);
    _mm256_storeu_pd(fs[1] + half, a.fy), _mm256_storeu_pd(fs[2] + half, a.fz);
}

/// One group of four pairs from s of pass 2's stage 1, its sums added to a (su x y z, fs x y z). The
/// records are consumed quarter by quarter, each stored or folded into the sums before the next is loaded,
/// and the particle's own fields are broadcast from its record at their use: with the twelve sums of
/// the two lane halves live across the loop, holding all twenty transposed quarters and seven broadcasts
/// had GCC spill a third of the loop's instructions to the stack.
template <bool VarH, class FT>
[[gnu::target("arch=x86-64-v3"), gnu::always_inline]] inline void force_group(
    const ForceNode* nodes, const ForceNode& me, const std::uint32_t* pj, const FT* pf, std::uint32_t s,
    const avx512::ForceColumns& col, double* hh, ForceSums& a) {
    // Quarter k of the four records: x y z vx | vy vz vol mass | rho cs T0 T1 | T2 T3 T4 T5 | T6 T7 T8 h.
    const double* rec[4];
    for (int q = 0; q < 4; ++q) rec[q] = &nodes[pj[s + q]].x;
    __m256d c[4];
    quarter(rec, 0, c);
    const __m256d f = load_factors(pf + s);
    const __m256d dx = _mm256_sub_pd(_mm256_broadcast_sd(&me.x), c[0]),
                  dy = _mm256_sub_pd(_mm256_broadcast_sd(&me.y), c[1]),
                  dz = _mm256_sub_pd(_mm256_broadcast_sd(&me.z), c[2]);
    _mm256_storeu_pd(col.dx + s, dx), _mm256_storeu_pd(col.dy + s, dy), _mm256_storeu_pd(col.dz + s, dz);
    _mm256_storeu_pd(col.dvx + s, _mm256_sub_pd(_mm256_broadcast_sd(&me.vx), c[3]));
    _mm256_storeu_pd(col.f + s, f);
    const __m256d gx = _mm256_mul_pd(dx, f), gy = _mm256_mul_pd(dy, f), gz = _mm256_mul_pd(dz, f);
    quarter(rec, 1, c);
    _mm256_storeu_pd(col.dvy + s, _mm256_sub_pd(_mm256_broadcast_sd(&me.vy), c[0]));
    _mm256_storeu_pd(col.dvz + s, _mm256_sub_pd(_mm256_broadcast_sd(&me.vz), c[1]));
    _mm256_storeu_pd(col.mass + s, c[3]);
    const __m256d ux = _mm256_mul_pd(c[2], gx), uy = _mm256_mul_pd(c[2], gy), uz = _mm256_mul_pd(c[2], gz);
    a.ux = _mm256_add_pd(a.ux, ux), a.uy = _mm256_add_pd(a.uy, uy), a.uz = _mm256_add_pd(a.uz, uz);
    quarter(rec, 2, c);
    _mm256_storeu_pd(col.rho + s, c[0]), _mm256_storeu_pd(col.cs + s, c[1]);
    const __m256d t0 = c[2], t1 = c[3];
    quarter(rec, 3, c);
    a.fx = _mm256_add_pd(a.fx, stress_row(t0, t1, c[0], ux, uy, uz));
    a.fy = _mm256_add_pd(a.fy, stress_row(c[1], c[2], c[3], ux, uy, uz));
    quarter(rec, 4, c);
    a.fz = _mm256_add_pd(a.fz, stress_row(c[0], c[1], c[2], ux, uy, uz));
    if constexpr (VarH)
        _mm256_storeu_pd(hh + s,
                         _mm256_mul_pd(_mm256_set1_pd(0.5), _mm256_add_pd(_mm256_broadcast_sd(&me.h), c[3])));
}

template <bool VarH, class FT>
[[gnu::target("arch=x86-64-v3")]] inline std::uint32_t gather_force(
    const ForceNode* nodes, const ForceNode& me, const std::uint32_t* pj, const FT* pf, std::uint32_t count,
    const avx512::ForceColumns& col, double* hh, double (*su)[8], double (*fs)[8]) {
    static_assert(sizeof(ForceNode) == 160 && alignof(ForceNode) >= 32, "quarters of 32 aligned bytes");
    const __m256d z = _mm256_setzero_pd();  // the sums start at +0 here (the caller leaves them unset)
    ForceSums lo{z, z, z, z, z, z}, hi{z, z, z, z, z, z};
    std::uint32_t s = 0;
    for (; s + 8 <= count; s += 8)
        force_group<VarH>(nodes, me, pj, pf, s, col, hh, lo),
            force_group<VarH>(nodes, me, pj, pf, s + 4, col, hh, hi);
    if (s + 4 <= count) force_group<VarH>(nodes, me, pj, pf, s, col, hh, lo), s += 4;
    store_sums(lo, su, fs, 0), store_sums(hi, su, fs, 4);
    return s;
}

}  // namespace fragsph::avx2
#endif
