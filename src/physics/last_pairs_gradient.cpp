/** @file
 *  @brief The velocity gradient on the pairs of the last passes (sph.integrator = "central"): no support
 *  test and no kernel, the stored factors and pass 2's records. Per particle: the pairs' indices unpacked
 *  from the keep bits as pass 2 unpacks them (a permutation table at AVX2 and AVX-512), then the
 *  9 sums in the 8 fixed lanes, each pair in the lane pass 1 summed it in and by pass 1's operations, so
 *  every level gives pass 1's bits: at AVX2 and AVX-512 the records transposed four at a time straight into
 *  register sums, and one scalar pair term (add_pair) for what that leaves and for the baseline. */
#include "physics/gather_avx2.hpp"
#include "physics/pair_indices.hpp"
#include "physics/pair_lanes.hpp"
#include "physics/sph_passes.hpp"

namespace fragsph {

namespace {

#if FRAGSPH_ISA_LEVELS
/// The 9 sums of lanes 4 half .. 4 half + 3 over the whole groups of four pairs that fall in them (group g
/// in lanes 4 (g mod 2)): each record's first two quarters (x y z vx | vy vz vol mass) transposed and
/// folded straight into nine register sums, so no column is stored and read back. The lane loop's
/// operations in its order (g = d (vol f), sum += du g) give the same bits here with d = x_j - x_i, its
/// negation, and the products subtracted: IEEE subtraction and products are exact under a sign change,
/// and the particle's fields then enter only as memory operands, which leaves the sixteen registers to the
/// nine sums and the transposes (GCC spilled the sums every iteration otherwise).
template <class FT>
[[gnu::target("arch=x86-64-v3"), gnu::always_inline]] inline void sum_half(const ForceNode* nodes,
                                                                           const ForceNode& me,
                                                                           const std::uint32_t* pj,
                                                                           const FT* pf, std::uint32_t full,
                                                                           int half, double (*acc)[8]) {
    const __m256d z0 = _mm256_setzero_pd();
    __m256d a0 = z0, a1 = z0, a2 = z0, a3 = z0, a4 = z0, a5 = z0, a6 = z0, a7 = z0, a8 = z0;
    const __m256d mx = _mm256_broadcast_sd(&me.x), my = _mm256_broadcast_sd(&me.y),
                  mz = _mm256_broadcast_sd(&me.z), mvx = _mm256_broadcast_sd(&me.vx),
                  mvy = _mm256_broadcast_sd(&me.vy), mvz = _mm256_broadcast_sd(&me.vz);
    for (std::uint32_t s = 4 * half; s + 4 <= full; s += 8) {
        const double* rec[4];
        for (int q = 0; q < 4; ++q) rec[q] = &nodes[pj[s + q]].x;
        __m256d c[4];
        avx2::quarter(rec, 1, c);
        const __m256d v = _mm256_sub_pd(c[0], mvy), w = _mm256_sub_pd(c[1], mvz),
                      fv = _mm256_mul_pd(c[2], avx2::load_factors(pf + s));
        avx2::quarter(rec, 0, c);
        const __m256d u = _mm256_sub_pd(c[3], mvx);
        const __m256d gx = _mm256_mul_pd(_mm256_sub_pd(c[0], mx), fv);  // -g_x
        a0 = _mm256_sub_pd(a0, _mm256_mul_pd(u, gx)), a3 = _mm256_sub_pd(a3, _mm256_mul_pd(v, gx));
        a6 = _mm256_sub_pd(a6, _mm256_mul_pd(w, gx));
        const __m256d gy = _mm256_mul_pd(_mm256_sub_pd(c[1], my), fv);
        a1 = _mm256_sub_pd(a1, _mm256_mul_pd(u, gy)), a4 = _mm256_sub_pd(a4, _mm256_mul_pd(v, gy));
        a7 = _mm256_sub_pd(a7, _mm256_mul_pd(w, gy));
        const __m256d gz = _mm256_mul_pd(_mm256_sub_pd(c[2], mz), fv);
        a2 = _mm256_sub_pd(a2, _mm256_mul_pd(u, gz)), a5 = _mm256_sub_pd(a5, _mm256_mul_pd(v, gz));
        a8 = _mm256_sub_pd(a8, _mm256_mul_pd(w, gz));
    }
    const __m256d out[9] = {a0, a1, a2, a3, a4, a5, a6, a7, a8};
    for (int c = 0; c < 9; ++c) _mm256_storeu_pd(acc[c] + 4 * half, out[c]);
}

/// The sums of the whole groups of four pairs into acc (every lane written). Returns the pairs done; the
/// scalar tail adds the rest in their lanes, after them, as the lane loop would.
template <class FT>
[[gnu::target("arch=x86-64-v3")]] std::uint32_t sums_v3(const ForceNode* nodes, const ForceNode& me,
                                                        const std::uint32_t* pj, const FT* pf,
                                                        std::uint32_t m, double (*acc)[8]) {
    const std::uint32_t full = m / 4 * 4;
    sum_half(nodes, me, pj, pf, full, 0, acc);
    sum_half(nodes, me, pj, pf, full, 1, acc);
    return full;
}
#endif

/// The stored kernel factor of pair k, in double whichever precision holds it.
template <bool Single>
[[gnu::always_inline]] inline double factor(const PairSpan& span, std::uint32_t k) {
    if constexpr (Single)
        return static_cast<double>(span.f32[k]);
    else
        return span.f[k];
}

/// Pair k's nine products added to lane k mod 8 of acc by the lane loop's operations in its order
/// (g = d (vol f), sum += du g): the scalar form of the pair term.
template <bool Single>
[[gnu::always_inline]] inline void add_pair(double (*acc)[lanes::kLanes], const ForceNode& me,
                                            const ForceNode& nb, const PairSpan& span, std::uint32_t k) {
    const double fv = nb.vol * factor<Single>(span, k);
    const double gx = (me.x - nb.x) * fv, gy = (me.y - nb.y) * fv, gz = (me.z - nb.z) * fv;
    const double u = nb.vx - me.vx, v = nb.vy - me.vy, w = nb.vz - me.vz;
    const std::uint32_t l = k % lanes::kLanes;
    acc[0][l] += u * gx, acc[1][l] += u * gy, acc[2][l] += u * gz;
    acc[3][l] += v * gx, acc[4][l] += v * gy, acc[5][l] += v * gz;
    acc[6][l] += w * gx, acc[7][l] += w * gy, acc[8][l] += w * gz;
}

template <int Level, bool Single>
[[gnu::always_inline]] inline void particle(const Particles& P, const SphParams& sp, const PassWorkspace& ws,
                                            MatField& L, std::size_t i, std::vector<std::uint32_t>& pj) {
    const ForceNode* nodes = ws.records.force();
    const PairSpan span = ws.pairs(i);
    const std::uint32_t m = span.n;
    if (pj.size() < m + 16) pj.resize(m + 16);
    unpack_pair_indices<Level>(span, pj.data());
    const ForceNode& me = nodes[i];
    alignas(64) double acc[9][lanes::kLanes] = {};
    std::uint32_t k = 0;
#if FRAGSPH_ISA_LEVELS
    if constexpr (Level >= 3) {  // AVX-512 has AVX2's instructions: the same loop, the same bits
        if constexpr (Single)
            k = sums_v3(nodes, me, pj.data(), span.f32, m, acc);
        else
            k = sums_v3(nodes, me, pj.data(), span.f, m, acc);
    }
#endif
    for (; k < m; ++k) add_pair<Single>(acc, me, nodes[pj[k]], span, k);  // after the groups before it
    Mat3 A;
    A << lanes::sum(acc[0]), lanes::sum(acc[1]), lanes::sum(acc[2]), lanes::sum(acc[3]), lanes::sum(acc[4]),
        lanes::sum(acc[5]), lanes::sum(acc[6]), lanes::sum(acc[7]), lanes::sum(acc[8]);
    // As pass 1 forms L from its sums (gradient_pairs.cpp): the density form's weights are the masses.
    if (sp.density_form)
        L.set(i, A * (1.0 / me.rho));
    else if (!P.corr.c[0].empty())
        L.set(i, A * P.corr.get(i).transpose());
    else
        L.set(i, A);
}

template <int Level>
[[gnu::always_inline]] inline void block(const Particles& P, const SphParams& sp, const PassWorkspace& ws,
                                         MatField& L, std::size_t i0, std::size_t i1) {
    thread_local std::vector<std::uint32_t> pj;  // per thread, kept: nothing is allocated once warm
    for (std::size_t i = i0; i < i1; ++i)
        sp.single_pairs ? particle<Level, true>(P, sp, ws, L, i, pj)
                        : particle<Level, false>(P, sp, ws, L, i, pj);
}

void block_baseline(const Particles& P, const SphParams& sp, const PassWorkspace& ws, MatField& L,
                    std::size_t i0, std::size_t i1) {
    block<0>(P, sp, ws, L, i0, i1);
}

#if FRAGSPH_ISA_LEVELS
[[gnu::target("arch=x86-64-v3")]] void block_v3(const Particles& P, const SphParams& sp,
                                                const PassWorkspace& ws, MatField& L, std::size_t i0,
                                                std::size_t i1) {
    block<3>(P, sp, ws, L, i0, i1);
}
[[gnu::target("arch=x86-64-v4")]] void block_v4(const Particles& P, const SphParams& sp,
                                                const PassWorkspace& ws, MatField& L, std::size_t i0,
                                                std::size_t i1) {
    block<4>(P, sp, ws, L, i0, i1);
}
#endif

}  // namespace

void gradient_on_last_pairs(const Particles& P, const SphParams& sp, PassWorkspace& ws, MatField& L,
                            Isa isa) {
#pragma omp parallel for schedule(static)
    for (std::size_t j = 0; j < P.size(); ++j) {  // the velocities of P, ghosts' included
        ForceNode& r = ws.records.force_mut(j);
        r.vx = P.v.x[j], r.vy = P.v.y[j], r.vz = P.v.z[j];
    }
    const std::size_t n = P.n_real;
#pragma omp parallel
    {
        ws.last_pairs_blocks.timed(n, [&](std::size_t i0, std::size_t i1) {
            if (i0 < i1) {
#if FRAGSPH_ISA_LEVELS
                if (isa == Isa::V4)
                    block_v4(P, sp, ws, L, i0, i1);
                else if (isa == Isa::V3)
                    block_v3(P, sp, ws, L, i0, i1);
                else
#endif
                    block_baseline(P, sp, ws, L, i0, i1);
            }
        });
    }
    ws.last_pairs_blocks.rebalance();
    (void)isa;
}

void gradient_on_last_pairs(const Particles& P, const SphParams& sp, PassWorkspace& ws, MatField& L) {
    gradient_on_last_pairs(P, sp, ws, L, best_isa());
}

}  // namespace fragsph
