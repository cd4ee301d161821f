/** @file
 *  @brief The scalar first stages of the two pair loops (gradient_pairs.cpp, force_pairs.cpp) at the
 *  AVX-512 level: the neighbours of a particle, eight at a time, loaded as whole 64-byte records and
 *  transposed into columns. Pass 1's loop then forms the differences in vectors and compacts the pairs
 *  within the support with a compress (~9 instructions per listed pair instead of ~30). Pass 2's forms its
 *  per-pair terms in vectors and adds them to the stress sums' fixed lanes. Both perform the
 *  same IEEE operations in the same order as the scalar loops, so every level gives the same bits (test
 *  IsaLevels). */
#pragma once

#include <bit>
#include <cstdint>

#include "physics/pass_types.hpp"

#if FRAGSPH_ISA_LEVELS
#include "core/intrinsics.hpp"

namespace fragsph::avx512 {

/// The columns stage 1 fills, each with room for the whole list plus one lane group.
struct PairColumns {
    double *x, *y, *z, *u, *v, *w, *vol, *r2, *cw, *hh;  ///< hh: the pair's mean h, with PairSupport
};

/// Eight records as eight columns: c[k] holds field k of records 0..7 (an 8 x 8 transpose in three
/// rounds of shuffles).
[[gnu::target("arch=x86-64-v4")]] inline void transpose8(const __m512d n[8], __m512d c[8]) {
    __m512d t[8], u[8];
    for (int p = 0; p < 4; ++p) {
        t[2 * p] = _mm512_unpacklo_pd(n[2 * p], n[2 * p + 1]);      // fields 0 2 4 6 of a record pair
        t[2 * p + 1] = _mm512_unpackhi_pd(n[2 * p], n[2 * p + 1]);  // fields 1 3 5 7
    }
    for (int q = 0; q < 2; ++q) {  // records 0-3, then 4-7
        __m512d* tq = t + 4 * q;
        u[4 * q + 0] = _mm512_shuffle_f64x2(tq[0], tq[2], 0x88);  // fields 0, 4
        u[4 * q + 1] = _mm512_shuffle_f64x2(tq[0], tq[2], 0xDD);  // fields 2, 6
        u[4 * q + 2] = _mm512_shuffle_f64x2(tq[1], tq[3], 0x88);  // fields 1, 5
        u[4 * q + 3] = _mm512_shuffle_f64x2(tq[1], tq[3], 0xDD);  // fields 3, 7
    }
    c[0] = _mm512_shuffle_f64x2(u[0], u[4], 0x88), c[4] = _mm512_shuffle_f64x2(u[0], u[4], 0xDD);
    c[2] = _mm512_shuffle_f64x2(u[1], u[5], 0x88), c[6] = _mm512_shuffle_f64x2(u[1], u[5], 0xDD);
    c[1] = _mm512_shuffle_f64x2(u[2], u[6], 0x88), c[5] = _mm512_shuffle_f64x2(u[2], u[6], 0xDD);
    c[3] = _mm512_shuffle_f64x2(u[3], u[7], 0x88), c[7] = _mm512_shuffle_f64x2(u[3], u[7], 0xDD);
}

/// The first four fields of eight records as four columns: c[k] holds field k of records 0..7. Each
/// register takes two half records (0 and 2, 1 and 3, 4 and 6, 5 and 7), so two rounds of shuffles put
/// them in order: 8 shuffles against transpose8's 24.
[[gnu::target("arch=x86-64-v4")]] inline void transpose8x4(const double* const r[8], __m512d c[4]) {
    __m512d w[4];
    for (int p = 0; p < 2; ++p)
        for (int q = 0; q < 2; ++q) {
            const int a = 4 * p + q;  // records a and a + 2
            w[2 * p + q] =
                _mm512_insertf64x4(_mm512_castpd256_pd512(_mm256_load_pd(r[a])), _mm256_load_pd(r[a + 2]), 1);
        }
    const __m512d lo01 = _mm512_unpacklo_pd(w[0], w[1]), hi01 = _mm512_unpackhi_pd(w[0], w[1]);
    const __m512d lo23 = _mm512_unpacklo_pd(w[2], w[3]), hi23 = _mm512_unpackhi_pd(w[2], w[3]);
    c[0] = _mm512_shuffle_f64x2(lo01, lo23, 0x88), c[2] = _mm512_shuffle_f64x2(lo01, lo23, 0xDD);
    c[1] = _mm512_shuffle_f64x2(hi01, hi23, 0x88), c[3] = _mm512_shuffle_f64x2(hi01, hi23, 0xDD);
}

/// The kept lanes of v, packed to the front, stored at dst (a whole lane group is written).
[[gnu::target("arch=x86-64-v4")]] inline void put_kept(double* dst, __mmask8 keep, __m512d v) {
    _mm512_storeu_pd(dst, _mm512_maskz_compress_pd(keep, v));
}

/// Appends the pairs within skip_r2 among the `count` listed neighbours idx[0 ..) of `me` to the columns
/// from index m on, their indices to pj[m ..), sets their keep bits (bit s of bits for list entry s; the
/// words are zero on entry), and returns the new m. Each compressed store writes a whole
/// lane group; the caller's slack of one group absorbs what lies past the kept pairs. The last, partial
/// group reads `me` in its idle lanes and keeps none of them.
/// PairSupport (variable h without contact planes, where GradientNode::aux holds h): a pair is kept within
/// its own support, r2 <= (h_i + h_j)^2 (1 + 1e-9), as the scalar loop keeps it, not within skip_r2, and
/// its mean h 0.5 (h_i + h_j) goes to col.hh.
/// Indices: the indices are written (variable h with contact planes reads them, for h_j); without it pj is
/// not touched.
template <bool Contact, bool PairSupport, bool Indices>
[[gnu::target("arch=x86-64-v4")]] inline std::uint32_t gather_pairs(
    const GradientNode* nodes, const GradientNode& me, const std::uint32_t* idx, std::uint32_t count,
    double skip_r2, const PairColumns& col, std::uint32_t* pj, std::uint32_t m, std::uint64_t* bits) {
    static_assert(sizeof(GradientNode) == 64, "one record per 64-byte load");
    const __m512d mx = _mm512_set1_pd(me.x), my = _mm512_set1_pd(me.y), mz = _mm512_set1_pd(me.z);
    const __m512d mvx = _mm512_set1_pd(me.vx), mvy = _mm512_set1_pd(me.vy), mvz = _mm512_set1_pd(me.vz);
    const __m512d skip = _mm512_set1_pd(skip_r2), two = _mm512_set1_pd(2.0), one = _mm512_set1_pd(1.0);
    const __m512d mc2 = _mm512_set1_pd(me.aux - 2.0);
    const __m512d mh = _mm512_set1_pd(me.aux), margin = _mm512_set1_pd(1.0 + 1e-9);
    const __m512d half = _mm512_set1_pd(0.5);
    for (std::uint32_t s = 0; s < count; s += 8) {
        const std::uint32_t rem = count - s;
        const __mmask8 live = rem >= 8 ? __mmask8(0xFF) : static_cast<__mmask8>((1u << rem) - 1u);
        __m512d n[8], c[8];
        if (rem >= 8)
            for (int q = 0; q < 8; ++q) n[q] = _mm512_loadu_pd(&nodes[idx[s + q]].x);
        else
            for (std::uint32_t q = 0; q < 8; ++q)
                n[q] = _mm512_loadu_pd(q < rem ? &nodes[idx[s + q]].x : &me.x);
        transpose8(n, c);
        const __m512d dx = _mm512_sub_pd(mx, c[0]), dy = _mm512_sub_pd(my, c[1]),
                      dz = _mm512_sub_pd(mz, c[2]);
        const __m512d r2 =
            _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy)), _mm512_mul_pd(dz, dz));
        __m512d lim = skip, hs = mh;
        if constexpr (PairSupport) {
            hs = _mm512_add_pd(mh, c[7]);
            lim = _mm512_mul_pd(_mm512_mul_pd(hs, hs), margin);
        }
        // The scalar loop's !(r2 > lim), among the live lanes.
        const __mmask8 keep = _mm512_mask_cmp_pd_mask(live, r2, lim, _CMP_NGT_UQ);
        if constexpr (PairSupport) put_kept(col.hh + m, keep, _mm512_mul_pd(half, hs));
        put_kept(col.x + m, keep, dx), put_kept(col.y + m, keep, dy), put_kept(col.z + m, keep, dz);
        put_kept(col.r2 + m, keep, r2), put_kept(col.u + m, keep, _mm512_sub_pd(c[3], mvx));
        put_kept(col.v + m, keep, _mm512_sub_pd(c[4], mvy)),
            put_kept(col.w + m, keep, _mm512_sub_pd(c[5], mvz));
        put_kept(col.vol + m, keep, c[6]);
        if constexpr (Contact) {
            const __mmask8 held = _mm512_cmp_pd_mask(c[7], two, _CMP_GE_OQ);
            put_kept(col.cw + m, keep, _mm512_mask_blend_pd(held, _mm512_mul_pd(c[7], mc2), one));
        }
        if constexpr (Indices) {
            const __m256i j = _mm256_maskz_loadu_epi32(live, idx + s);
            _mm256_storeu_si256(reinterpret_cast<__m256i*>(pj + m), _mm256_maskz_compress_epi32(keep, j));
        }
        m += static_cast<std::uint32_t>(std::popcount(static_cast<unsigned>(keep)));
        reinterpret_cast<unsigned char*>(bits)[s / 8] = keep;  // the group's bits are byte s / 8 (x86)
    }
    return m;
}

/// Pass 1's last step for the first (m / 8) * 8 pairs: those with a factor F != 0 (the scalar loop's test)
/// keep their factor, written to pf from 0 on (whole lane groups). Sets done to the pairs handled; returns
/// those kept.
[[gnu::target("arch=x86-64-v4")]] inline std::uint32_t compact_pairs(const double* F, std::uint32_t m,
                                                                     double* pf, std::uint32_t& done) {
    std::uint32_t k = 0, t = 0;
    for (; t + 8 <= m; t += 8) {
        const __m512d f = _mm512_loadu_pd(F + t);
        const __mmask8 keep = _mm512_cmp_pd_mask(f, _mm512_setzero_pd(), _CMP_NEQ_UQ);
        _mm512_storeu_pd(pf + k, _mm512_maskz_compress_pd(keep, f));
        k += static_cast<std::uint32_t>(std::popcount(static_cast<unsigned>(keep)));
    }
    done = t;
    return k;
}

/// The columns of pass 2's scratch that the stage fills (list order, no compaction).
struct ForceColumns {
    double *dx, *dy, *dz, *dvx, *dvy, *dvz, *f, *cs, *rho, *mass;
};

/// One row of T_j u: (T0 ux + T1 uy) + T2 uz, grouped as the scalar expression groups it.
[[gnu::target("arch=x86-64-v4")]] inline __m512d stress_row(__m512d t0, __m512d t1, __m512d t2, __m512d ux,
                                                            __m512d uy, __m512d uz) {
    return _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(t0, ux), _mm512_mul_pd(t1, uy)), _mm512_mul_pd(t2, uz));
}

/// Pass 2's stage 1 for the first (count / 8) * 8 pairs (pj, pf) of `me`: fills the columns, and writes to
/// the lanes of su the sums of the terms of sum_j V_j g_ij and to those of fs the sums of the terms of sum_j
/// V_j T_j g_ij, from +0, pair k in lane k mod 8 (pair_lanes.hpp) as the scalar loop adds them; with VarH
/// also each pair's mean smoothing length into hh. Returns the number of pairs done. The factors are doubles,
/// or floats (single-precision pairs) widened exactly on load.
[[gnu::target("arch=x86-64-v4")]] inline __m512d load_factors(const double* p) {
    return _mm512_loadu_pd(p);
}
[[gnu::target("arch=x86-64-v4")]] inline __m512d load_factors(const float* p) {
    return _mm512_cvtps_pd(_mm256_loadu_ps(p));
}

template <bool VarH, class FT>
[[gnu::target("arch=x86-64-v4")]] inline std::uint32_t gather_force(
    const ForceNode* nodes, const ForceNode& me, const std::uint32_t* pj, const FT* pf, std::uint32_t count,
    const ForceColumns& col, double* hh, double (*su)[8], double (*fs)[8]) {
    static_assert(sizeof(ForceNode) == 160 && alignof(ForceNode) == 32, "two 64-byte blocks and a quarter");
    const __m512d mx = _mm512_set1_pd(me.x), my = _mm512_set1_pd(me.y), mz = _mm512_set1_pd(me.z);
    const __m512d mvx = _mm512_set1_pd(me.vx), mvy = _mm512_set1_pd(me.vy), mvz = _mm512_set1_pd(me.vz);
    const __m512d mh = _mm512_set1_pd(me.h), half = _mm512_set1_pd(0.5);
    // The sums start at +0 here and are written whole at the end (the caller leaves them unset).
    __m512d sux = _mm512_setzero_pd(), suy = sux, suz = sux, fsx = sux, fsy = sux, fsz = sux;
    std::uint32_t s = 0;
    for (; s + 8 <= count; s += 8) {
        __m512d n[8], a[8], b[8], c[4];
        for (int q = 0; q < 8; ++q) n[q] = _mm512_loadu_pd(&nodes[pj[s + q]].x);
        transpose8(n, a);  // x y z vx vy vz vol mass
        for (int q = 0; q < 8; ++q) n[q] = _mm512_loadu_pd(&nodes[pj[s + q]].rho);
        transpose8(n, b);  // rho cs T0 .. T5
        const double* r[8];
        for (int q = 0; q < 8; ++q) r[q] = &nodes[pj[s + q]].T[6];
        transpose8x4(r, c);  // T6 T7 T8 h
        const __m512d f = load_factors(pf + s);
        const __m512d dx = _mm512_sub_pd(mx, a[0]), dy = _mm512_sub_pd(my, a[1]),
                      dz = _mm512_sub_pd(mz, a[2]);
        const __m512d gx = _mm512_mul_pd(dx, f), gy = _mm512_mul_pd(dy, f), gz = _mm512_mul_pd(dz, f);
        const __m512d ux = _mm512_mul_pd(a[6], gx), uy = _mm512_mul_pd(a[6], gy),
                      uz = _mm512_mul_pd(a[6], gz);
        sux = _mm512_add_pd(sux, ux), suy = _mm512_add_pd(suy, uy), suz = _mm512_add_pd(suz, uz);
        fsx = _mm512_add_pd(fsx, stress_row(b[2], b[3], b[4], ux, uy, uz));
        fsy = _mm512_add_pd(fsy, stress_row(b[5], b[6], b[7], ux, uy, uz));
        fsz = _mm512_add_pd(fsz, stress_row(c[0], c[1], c[2], ux, uy, uz));
        _mm512_storeu_pd(col.dx + s, dx), _mm512_storeu_pd(col.dy + s, dy), _mm512_storeu_pd(col.dz + s, dz);
        _mm512_storeu_pd(col.dvx + s, _mm512_sub_pd(mvx, a[3]));
        _mm512_storeu_pd(col.dvy + s, _mm512_sub_pd(mvy, a[4]));
        _mm512_storeu_pd(col.dvz + s, _mm512_sub_pd(mvz, a[5]));
        _mm512_storeu_pd(col.f + s, f), _mm512_storeu_pd(col.mass + s, a[7]);
        _mm512_storeu_pd(col.rho + s, b[0]), _mm512_storeu_pd(col.cs + s, b[1]);
        if constexpr (VarH) _mm512_storeu_pd(hh + s, _mm512_mul_pd(half, _mm512_add_pd(mh, c[3])));
    }
    _mm512_storeu_pd(su[0], sux), _mm512_storeu_pd(su[1], suy), _mm512_storeu_pd(su[2], suz);
    _mm512_storeu_pd(fs[0], fsx), _mm512_storeu_pd(fs[1], fsy), _mm512_storeu_pd(fs[2], fsz);
    return s;
}

}  // namespace fragsph::avx512
#endif
