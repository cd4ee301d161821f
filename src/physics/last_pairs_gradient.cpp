/** @file
 *  @brief The velocity gradient on the pairs of the last passes (sph.integrator = "central"): no support
 *  test and no kernel, the stored factors and pass 2's records. Per particle in two stages, as pass 1
 *  (gradient_pairs.cpp): the pairs' differences and weights gathered into a scratch (the indices unpacked
 *  from the keep bits as pass 2 unpacks them, by a permutation table at AVX2 and a compress at AVX-512;
 *  the records transposed four at a time at both), then the 9 sums in the 8 fixed lanes, each pair in the
 *  lane pass 1 summed it in, so every level gives pass 1's bits. */
#include "core/thread_block.hpp"
#include "physics/gather_avx2.hpp"
#include "physics/pair_indices.hpp"
#include "physics/pair_lanes.hpp"
#include "physics/sph_passes.hpp"

namespace fragsph {

namespace {

#if FRAGSPH_ISA_LEVELS
/// Stage 1 at AVX2, four pairs at a time: the first two quarters of four records (x y z vx | vy vz vol
/// mass) transposed into columns, the differences and weights formed by the scalar loop's operations in
/// its order. Returns the pairs done; the scalar loop takes the rest.
template <class FT>
[[gnu::target("arch=x86-64-v3")]] std::uint32_t gather_v3(const ForceNode* nodes, const ForceNode& me,
                                                          const std::uint32_t* pj, const FT* pf,
                                                          std::uint32_t m, double* const col[7]) {
    const __m256d x = _mm256_broadcast_sd(&me.x), y = _mm256_broadcast_sd(&me.y),
                  z = _mm256_broadcast_sd(&me.z), vx = _mm256_broadcast_sd(&me.vx),
                  vy = _mm256_broadcast_sd(&me.vy), vz = _mm256_broadcast_sd(&me.vz);
    std::uint32_t s = 0;
    for (; s + 4 <= m; s += 4) {
        const double* rec[4];
        for (int q = 0; q < 4; ++q) rec[q] = &nodes[pj[s + q]].x;
        __m256d c[4];
        avx2::quarter(rec, 0, c);
        _mm256_storeu_pd(col[0] + s, _mm256_sub_pd(x, c[0]));
        _mm256_storeu_pd(col[1] + s, _mm256_sub_pd(y, c[1]));
        _mm256_storeu_pd(col[2] + s, _mm256_sub_pd(z, c[2]));
        _mm256_storeu_pd(col[3] + s, _mm256_sub_pd(c[3], vx));
        avx2::quarter(rec, 1, c);
        _mm256_storeu_pd(col[4] + s, _mm256_sub_pd(c[0], vy));
        _mm256_storeu_pd(col[5] + s, _mm256_sub_pd(c[1], vz));
        _mm256_storeu_pd(col[6] + s, _mm256_mul_pd(c[2], avx2::load_factors(pf + s)));
    }
    return s;
}
#endif

struct Scratch {
    std::vector<std::uint32_t> j;
    std::vector<double> col;  // 7 columns of the padded pairs
};

template <int Level, bool Single>
[[gnu::always_inline]] inline void particle(const Particles& P, const SphParams& sp, const PassWorkspace& ws,
                                            MatField& L, std::size_t i, Scratch& scr) {
    const ForceNode* nodes = ws.records.force();
    const PairSpan span = ws.pairs(i);
    const std::uint32_t m = span.n, m_pad = lanes::padded(m);
    if (scr.j.size() < m + 16) scr.j.resize(m + 16);
    if (scr.col.size() < 7 * std::size_t{m_pad}) scr.col.resize(7 * std::size_t{m_pad});
    std::uint32_t* pj = scr.j.data();
    unpack_pair_indices<Level>(span, pj);
    double *X = scr.col.data(), *Y = X + m_pad, *Z = Y + m_pad, *U = Z + m_pad, *V = U + m_pad,
           *W = V + m_pad, *FV = W + m_pad;
    const ForceNode& me = nodes[i];
    std::uint32_t k = 0;
#if FRAGSPH_ISA_LEVELS
    if constexpr (Level >= 3) {  // AVX-512 has AVX2's instructions: the same loop, the same bits
        double* const col[7] = {X, Y, Z, U, V, W, FV};
        if constexpr (Single)
            k = gather_v3(nodes, me, pj, span.f32, m, col);
        else
            k = gather_v3(nodes, me, pj, span.f, m, col);
    }
#endif
    for (; k < m; ++k) {  // the pairs, or what the wide loop left of them
        const ForceNode& nb = nodes[pj[k]];
        X[k] = me.x - nb.x, Y[k] = me.y - nb.y, Z[k] = me.z - nb.z;
        U[k] = nb.vx - me.vx, V[k] = nb.vy - me.vy, W[k] = nb.vz - me.vz;
        if constexpr (Single)
            FV[k] = nb.vol * static_cast<double>(span.f32[k]);
        else
            FV[k] = nb.vol * span.f[k];
    }
    for (std::uint32_t k = m; k < m_pad; ++k) X[k] = Y[k] = Z[k] = U[k] = V[k] = W[k] = FV[k] = 0.0;
    alignas(64) double acc[9][lanes::kLanes] = {};
    for (std::size_t k0 = 0; k0 < m_pad; k0 += lanes::kLanes) {
        const double *x = X + k0, *y = Y + k0, *z = Z + k0, *u = U + k0, *v = V + k0, *w = W + k0;
        const double* fv = FV + k0;
#pragma omp simd
        for (std::size_t l = 0; l < lanes::kLanes; ++l) {
            const double gx = x[l] * fv[l], gy = y[l] * fv[l], gz = z[l] * fv[l];
            acc[0][l] += u[l] * gx, acc[1][l] += u[l] * gy, acc[2][l] += u[l] * gz;
            acc[3][l] += v[l] * gx, acc[4][l] += v[l] * gy, acc[5][l] += v[l] * gz;
            acc[6][l] += w[l] * gx, acc[7][l] += w[l] * gy, acc[8][l] += w[l] * gz;
        }
    }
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
    thread_local Scratch scr;  // per thread, kept: nothing is allocated once warm
    for (std::size_t i = i0; i < i1; ++i)
        sp.single_pairs ? particle<Level, true>(P, sp, ws, L, i, scr)
                        : particle<Level, false>(P, sp, ws, L, i, scr);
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
    for (std::size_t j = 0; j < P.size(); ++j) {  // the records' velocities: those of P, ghosts' included
        ForceNode& r = ws.records.force_mut(j);
        r.vx = P.v.x[j], r.vy = P.v.y[j], r.vz = P.v.z[j];
    }
    const std::size_t n = P.n_real;
#pragma omp parallel
    {
        const auto [i0, i1] = thread_block(n);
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
    }
    (void)isa;
}

void gradient_on_last_pairs(const Particles& P, const SphParams& sp, PassWorkspace& ws, MatField& L) {
    gradient_on_last_pairs(P, sp, ws, L, best_isa());
}

}  // namespace fragsph
