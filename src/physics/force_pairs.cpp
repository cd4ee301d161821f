/** @file
 *  @brief Pass 2 in two stages per particle, as pass 1 (gradient_pairs.cpp). Stage 1 reads the
 *  neighbours' records (scalar loads, or whole records transposed at the AVX2 and AVX-512 levels), sums the
 *  stress force and writes what the viscosity needs to a contiguous scratch; then one loop in
 *  8 fixed lanes (pair_lanes.hpp) evaluates the viscosity and its heating. The viscosity is evaluated for
 *  every pair and kept for approaching ones (v_ij . r_ij < 0) by a select, so the loop has no branch.
 *
 *  Stage 1 binds the pass (its arithmetic more than its loads: bench BM_ForcePassCachedRecords), so it
 *  does as little as it can: the stress force sum_j V_j (T_i + T_j) g_ij is summed as
 *  T_i sum_j V_j g_ij + sum_j V_j T_j g_ij (9 adds per pair fewer), in the 8 fixed lanes as the
 *  viscosity (so the vector levels add whole vectors, not one lane after the other), and the differences
 *  go to the scratch raw, for the lanes to form v_ij . r_ij, r_ij^2 and v_ij . g_ij. */
#include "physics/force_pairs.hpp"

#include "physics/gather_avx2.hpp"
#include "physics/gather_avx512.hpp"
#include "physics/pair_indices.hpp"
#include "physics/pair_lanes.hpp"

#include <algorithm>
#include <cstdint>

namespace fragsph {

namespace {

constexpr int kFields = 11;  // scratch arrays per pair

/// Level 4 (AVX-512): stage 1 by whole records (gather_avx512.hpp); level 3 (AVX2): by records in
/// quarters (gather_avx2.hpp); 0: the scalar loop. VarH: each pair's viscosity at
/// its mean smoothing length (SphParams::variable_h), from the records' h. Single: the pairs' factors in
/// single precision (SphParams::single_pairs), widened to double as they are read.
template <int Level, bool VarH, bool Single>
[[gnu::always_inline]] inline double force_particle(Particles& P, const SphParams& sp,
                                                    const PassWorkspace& ws, std::size_t i,
                                                    std::vector<double>& scratch,
                                                    std::vector<std::uint32_t>& pair_j) {
    const ForceNode* nodes = ws.records.force();
    const ForceNode& me = nodes[i];
    const double h = sp.kernel.h, eta2 = sp.av_eta * sp.av_eta * h * h;
    const double alpha = sp.av_alpha, beta = sp.av_beta;
    const PairSpan span = ws.pairs(i);
    const auto* pf = [&] {
        if constexpr (Single)
            return span.f32;
        else
            return span.f;
    }();
    const std::uint32_t m = span.n;
    // The pairs' neighbour indices from the keep bits over i's list (a group of 16 of slack).
    if (pair_j.size() < m + 16) pair_j.resize(m + 16);
    std::uint32_t* pj = pair_j.data();
    unpack_pair_indices<Level>(span, pj);
    const std::size_t cap = m + lanes::kLanes;
    if (scratch.size() < kFields * cap) scratch.resize(kFields * cap);
    double* col[kFields];
    for (int c = 0; c < kFields; ++c) col[c] = scratch.data() + c * cap;
    double *DX = col[0], *DY = col[1], *DZ = col[2], *DVX = col[3], *DVY = col[4], *DVZ = col[5];
    double *F = col[6], *CS = col[7], *RHO = col[8], *MASS = col[9], *HH = col[10];

    // Stage 1: the stress force (loads of the 9 T_j dominate, so it stays here), pair k in lane k mod 8 of
    // its sums, and the differences and neighbour fields the viscosity needs, into the scratch.
    const double* Ti = me.T;
    // The vector levels' stage 1 starts its sums at +0 and writes them whole, so only the scalar level zeroes
    // them here (as initialisers, GCC cleared the two arrays by `rep stos` for every particle: 12 % of the
    // force block's samples in a whole run, docs/performance.md).
    alignas(64) double su[3][lanes::kLanes], fs[3][lanes::kLanes];
    if constexpr (!(FRAGSPH_ISA_LEVELS && Level >= 3)) {
        std::fill_n(&su[0][0], 3 * lanes::kLanes, 0.0);
        std::fill_n(&fs[0][0], 3 * lanes::kLanes, 0.0);
    }
    std::uint32_t t = 0;
#if FRAGSPH_ISA_LEVELS
    if constexpr (Level >= 3) {
        const avx512::ForceColumns c{DX, DY, DZ, DVX, DVY, DVZ, F, CS, RHO, MASS};
        if constexpr (Level == 4)
            t = avx512::gather_force<VarH>(nodes, me, pj, pf, m, c, HH, su, fs);
        else
            t = avx2::gather_force<VarH>(nodes, me, pj, pf, m, c, HH, su, fs);
    }
#endif
    for (; t < m; ++t) {  // the pairs, or what the wide loop left of them
        const ForceNode& nb = nodes[pj[t]];
        const double f = static_cast<double>(pf[t]);
        const double dx = me.x - nb.x, dy = me.y - nb.y, dz = me.z - nb.z;
        const double gx = dx * f, gy = dy * f, gz = dz * f;
        const std::uint32_t l = t % lanes::kLanes;
        add_split_stress_pair(nb.T, nb.vol, gx, gy, gz, su[0][l], su[1][l], su[2][l], fs[0][l], fs[1][l],
                              fs[2][l]);
        const double dvx = me.vx - nb.vx, dvy = me.vy - nb.vy, dvz = me.vz - nb.vz;
        DX[t] = dx, DY[t] = dy, DZ[t] = dz, DVX[t] = dvx, DVY[t] = dvy, DVZ[t] = dvz, F[t] = f;
        CS[t] = nb.cs, RHO[t] = nb.rho, MASS[t] = nb.mass;
        if constexpr (VarH) HH[t] = 0.5 * (me.h + nb.h);
    }
    // Padding: zero velocity difference (separating), zero factor and mass: exact zeros, every lane finite.
    const std::uint32_t m_pad = lanes::padded(m);
    for (std::uint32_t t = m; t < m_pad; ++t) {
        for (int c = 0; c < kFields; ++c) col[c][t] = 0.0;
        DX[t] = h, RHO[t] = me.rho, HH[t] = me.h;
    }

    // Stage 2: the viscosity (two divisions per pair) in fixed lanes, kept for approaching pairs by a select.
    alignas(64) double acc[4][lanes::kLanes] = {};  // sum m_j Pi grad W (3), heating
    alignas(64) double mu_lane[lanes::kLanes] = {};
    // 64-bit indexes: with a 32-bit k0 + l the compiler cannot prove the lanes contiguous.
    for (std::size_t k0 = 0; k0 < m_pad; k0 += lanes::kLanes) {
#pragma omp simd
        for (std::size_t l = 0; l < lanes::kLanes; ++l) {
            const std::size_t k = k0 + l;
            const double dx = DX[k], dy = DY[k], dz = DZ[k], dvx = DVX[k], dvy = DVY[k], dvz = DVZ[k];
            const double gx = dx * F[k], gy = dy * F[k], gz = dz * F[k];
            const double vr = dvx * dx + dvy * dy + dvz * dz, r2 = dx * dx + dy * dy + dz * dz;
            double hk = h, eta2k = eta2;
            if constexpr (VarH) hk = HH[k], eta2k = sp.av_eta * sp.av_eta * hk * hk;
            const auto [mu, mPi_all] =
                monaghan_viscosity(hk, eta2k, alpha, beta, vr, r2, me.cs, CS[k], me.rho, RHO[k], MASS[k]);
            const double mPi = vr < 0.0 ? mPi_all : 0.0;
            acc[0][l] += mPi * gx, acc[1][l] += mPi * gy, acc[2][l] += mPi * gz;
            acc[3][l] += 0.5 * mPi * (dvx * gx + dvy * gy + dvz * gz);
            mu_lane[l] = std::max(mu_lane[l], vr < 0.0 ? -mu : 0.0);
        }
    }
    const double sux = lanes::sum(su[0]), suy = lanes::sum(su[1]), suz = lanes::sum(su[2]);
    double fsx = lanes::sum(fs[0]), fsy = lanes::sum(fs[1]), fsz = lanes::sum(fs[2]);
    fsx += Ti[0] * sux + Ti[1] * suy + Ti[2] * suz;
    fsy += Ti[3] * sux + Ti[4] * suy + Ti[5] * suz;
    fsz += Ti[6] * sux + Ti[7] * suy + Ti[8] * suz;
    // The volume form's sums are rho_i times the acceleration; the density form's are the acceleration.
    const double scale = sp.density_form ? 1.0 : 1.0 / me.rho;
    P.acc.x[i] = fsx * scale - lanes::sum(acc[0]);
    P.acc.y[i] = fsy * scale - lanes::sum(acc[1]);
    P.acc.z[i] = fsz * scale - lanes::sum(acc[2]);
    P.de[i] += lanes::sum(acc[3]);
    return lanes::max(mu_lane);
}

template <int Level, bool VarH, bool Single>
[[gnu::always_inline]] inline void particles(Particles& P, const SphParams& sp, const PassWorkspace& ws,
                                             Field& mu_max, std::size_t i0, std::size_t i1) {
    thread_local std::vector<double> scratch;  // per thread, kept: nothing is allocated once warm
    thread_local std::vector<std::uint32_t> pair_j;
    for (std::size_t i = i0; i < i1; ++i)
        mu_max[i] = force_particle<Level, VarH, Single>(P, sp, ws, i, scratch, pair_j);
}

template <int Level>
[[gnu::always_inline]] inline void block(Particles& P, const SphParams& sp, const PassWorkspace& ws,
                                         Field& mu_max, std::size_t i0, std::size_t i1) {
    if (sp.single_pairs)
        sp.variable_h ? particles<Level, true, true>(P, sp, ws, mu_max, i0, i1)
                      : particles<Level, false, true>(P, sp, ws, mu_max, i0, i1);
    else
        sp.variable_h ? particles<Level, true, false>(P, sp, ws, mu_max, i0, i1)
                      : particles<Level, false, false>(P, sp, ws, mu_max, i0, i1);
}

void block_baseline(Particles& P, const SphParams& sp, const PassWorkspace& ws, Field& mu_max, std::size_t i0,
                    std::size_t i1) {
    block<0>(P, sp, ws, mu_max, i0, i1);
}

#if FRAGSPH_ISA_LEVELS
[[gnu::target("arch=x86-64-v3")]] void block_v3(Particles& P, const SphParams& sp, const PassWorkspace& ws,
                                                Field& mu_max, std::size_t i0, std::size_t i1) {
    block<3>(P, sp, ws, mu_max, i0, i1);
}
[[gnu::target("arch=x86-64-v4")]] void block_v4(Particles& P, const SphParams& sp, const PassWorkspace& ws,
                                                Field& mu_max, std::size_t i0, std::size_t i1) {
    block<4>(P, sp, ws, mu_max, i0, i1);
}
#endif

}  // namespace

void force_block(Isa isa, Particles& P, const SphParams& sp, const PassWorkspace& ws, Field& mu_max,
                 std::size_t i0, std::size_t i1) {
#if FRAGSPH_ISA_LEVELS
    if (isa == Isa::V4) return block_v4(P, sp, ws, mu_max, i0, i1);
    if (isa == Isa::V3) return block_v3(P, sp, ws, mu_max, i0, i1);
#endif
    (void)isa;
    block_baseline(P, sp, ws, mu_max, i0, i1);
}

}  // namespace fragsph
