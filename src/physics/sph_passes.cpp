/** @file
 *  @brief Per-particle kernels of the two SPH passes and their OpenMP drivers. */
#include "physics/sph_passes.hpp"

#include "physics/force_pairs.hpp"
#include "physics/gradient_pairs.hpp"
#include "physics/pair_terms.hpp"
#include "physics/symmetry_planes.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <tuple>

namespace fragsph {

namespace {

/// Pass 2 for particle i; returns max |mu_ij|. With Hourglass, adds penalty_step times the hourglass
/// penalty sum to P.hourglass_acc[i] first (SphParams::hourglass).
template <bool ArtStress, bool Hourglass>
double force_pair_sum(Particles& P, const SphParams& sp, const PassWorkspace& ws, std::size_t i,
                      double penalty_step) {
    const ForceNode* nodes = ws.records.force();
    const ForceNode& me = nodes[i];
    const double h = sp.kernel.h, eta2 = sp.av_eta * sp.av_eta * h * h;
    const double alpha = sp.av_alpha, beta = sp.av_beta;
    double fsx = 0.0, fsy = 0.0, fsz = 0.0;  // sum_j V_j (T_i + T_j) grad W
    double fvx = 0.0, fvy = 0.0, fvz = 0.0;  // sum_j m_j Pi_ij grad W
    double heat = 0.0, mu_max = 0.0;
    double fax = 0.0, fay = 0.0, faz = 0.0;                    // sum_j m_j f^n (R_i + R_j) grad W
    double hgx = 0.0, hgy = 0.0, hgz = 0.0;                    // sum_j w_ij V_j f e_ij (hourglass penalty)
    const double w_i = Hourglass && !P.failed[i] ? 0.5 : 0.0;  // a spalled particle carries no shear
    double Li[9] = {};                                         // L_i, read once (only with Hourglass)
    if constexpr (Hourglass)
        for (int c = 0; c < 9; ++c) Li[c] = P.L.c[c][i];
    const double w_dp_inv = ArtStress ? 1.0 / sp.kernel.w(sp.dp) : 0.0;
    const PairSpan pairs = ws.pairs(i);
    thread_local std::vector<std::uint32_t> pair_j;  // per thread, kept
    if (pair_j.size() < pairs.n) pair_j.resize(pairs.n);
    pairs.indices(pair_j.data());
    for (std::uint32_t s = 0; s < pairs.n; ++s) {
        const double f = pairs.factor(s);
        const std::uint32_t j = pair_j[s];
        const ForceNode& nb = nodes[j];
        const double dx = me.x - nb.x, dy = me.y - nb.y, dz = me.z - nb.z;
        const double gx = dx * f, gy = dy * f, gz = dz * f;
        const double* Ti = me.T;
        const double* Tj = nb.T;
        const double v = nb.vol;
        add_stress_pair(Ti, Tj, v, gx, gy, gz, fsx, fsy, fsz);

        const double dvx = me.vx - nb.vx, dvy = me.vy - nb.vy, dvz = me.vz - nb.vz;
        const double vr = dvx * dx + dvy * dy + dvz * dz;
        if (vr < 0.0) {
            const double r2 = dx * dx + dy * dy + dz * dz;
            const double hij = sp.variable_h ? 0.5 * (me.h + nb.h) : h;
            const double eta2ij = sp.variable_h ? sp.av_eta * sp.av_eta * hij * hij : eta2;
            const auto [mu, mPi] =
                monaghan_viscosity(hij, eta2ij, alpha, beta, vr, r2, me.cs, nb.cs, me.rho, nb.rho, nb.mass);
            fvx += mPi * gx, fvy += mPi * gy, fvz += mPi * gz;
            heat += 0.5 * mPi * (dvx * gx + dvy * gy + dvz * gz);
            mu_max = std::max(mu_max, -mu);
        }
        if constexpr (ArtStress) {
            const double fw = sp.kernel.w(std::sqrt(dx * dx + dy * dy + dz * dz)) * w_dp_inv;
            const auto [ax, ay, az] =
                artificial_stress_pair(ws.art[i], ws.art[j], fw, sp.art_stress_n, nb.mass, gx, gy, gz);
            fax += ax, fay += ay, faz += az;
            heat -= 0.5 * (dvx * ax + dvy * ay + dvz * az);  // the work of the pair force, so energy is kept
        }
        if constexpr (Hourglass) {
            double Lj[9];
            for (int c = 0; c < 9; ++c) Lj[c] = P.L.c[c][j];
            const double d[3] = {dx, dy, dz}, dv[3] = {dvx, dvy, dvz};
            const auto e = hourglass_error(Li, Lj, d, dv);
            const double w = (w_i + (P.failed[j] ? 0.0 : 0.5)) * v * f;
            hgx += w * e[0], hgy += w * e[1], hgz += w * e[2];
        }
    }
    const double inv_rho = 1.0 / me.rho;
    const double scale = sp.density_form ? 1.0 : inv_rho;  // SphParams::density_form
    P.acc.x[i] = fsx * scale - fvx + fax;
    P.acc.y[i] = fsy * scale - fvy + fay;
    P.acc.z[i] = fsz * scale - fvz + faz;
    if constexpr (Hourglass) {
        VecField& hg = P.hourglass_acc;
        const double c = penalty_step * inv_rho;
        hg.x[i] += c * hgx, hg.y[i] += c * hgy, hg.z[i] += c * hgz;
        P.acc.x[i] += hg.x[i], P.acc.y[i] += hg.y[i], P.acc.z[i] += hg.z[i];
    }
    P.de[i] += heat;
    return mu_max;
}

/// The weight of neighbour j in both passes' sums: the mass in the density form (SphParams::density_form),
/// the volume m / rho in the volume form. Pass 2 forms it again, so it must be the same expression.
double pair_weight(const Particles& P, const SphParams& sp, std::size_t j) {
    return sp.density_form ? P.mass[j] : P.mass[j] / P.rho[j];
}

/// GradientNode::contact of particle j (real or ghost).
double contact_code(const Particles& P, std::size_t j) {
    if (j < P.n_real) return 3.0 - P.released[j];
    const std::size_t g = j - P.n_real;
    return P.ghost_contact[g] ? 1.0 - P.released[P.ghost_src[g]] : 2.0;
}

std::array<double, 6> particle_art_stress(const Particles& P, const SphParams& sp, std::size_t i) {
    const Mat3 R = artificial_stress(to_mat(P.S.get(i)) - P.p[i] * Mat3::Identity(), P.rho[i], sp.art_stress);
    return {R(0, 0), R(0, 1), R(0, 2), R(1, 1), R(1, 2), R(2, 2)};
}

/// The pass-2 loop over the reals (inside a parallel region), with or without the hourglass penalty.
template <bool ArtStress>
void run_force_pair_sums(Particles& P, const SphParams& sp, const PassWorkspace& ws, BalancedBlocks& blocks,
                         Field& mu_max, double penalty_step, Isa isa) {
    const std::size_t n = P.n_real;
    if (sp.hourglass > 0.0) {
#pragma omp for schedule(static)
        for (std::size_t i = 0; i < n; ++i)
            mu_max[i] = force_pair_sum<ArtStress, true>(P, sp, ws, i, penalty_step);
    } else if constexpr (ArtStress) {
#pragma omp for schedule(static)
        for (std::size_t i = 0; i < n; ++i) mu_max[i] = force_pair_sum<ArtStress, false>(P, sp, ws, i, 0.0);
    } else {
        // The fragmentation runs: the vectorised kernel, one contiguous block per thread.
        blocks.timed(n, [&](std::size_t i0, std::size_t i1) { force_block(isa, P, sp, ws, mu_max, i0, i1); });
    }
}

}  // namespace

Mat3 artificial_stress(const Mat3& sigma, double rho, double epsilon) {
    Eigen::SelfAdjointEigenSolver<Mat3> es;
    es.computeDirect(sigma);
    const Vec3 lam = es.eigenvalues();
    const double scale = -epsilon / (rho * rho);
    const Vec3 r(scale * std::max(lam[0], 0.0), scale * std::max(lam[1], 0.0), scale * std::max(lam[2], 0.0));
    const Mat3 Q = es.eigenvectors();
    return Q * r.asDiagonal() * Q.transpose();
}

void gradient_pass(Particles& P, const NeighborList& nl, const SphParams& sp, PassWorkspace& ws) {
    gradient_pass(P, nl, sp, ws, best_isa());
}

void gradient_pass(Particles& P, const NeighborList& nl, const SphParams& sp, PassWorkspace& ws, Isa isa) {
    const std::size_t n = P.n_real, nt = P.size();
    ws.records.resize(nt);
    size_scratch(ws.pair_off, n);
    size_scratch(ws.keep_off, n);
    size_scratch(ws.pair_n, n);
    ws.list = &nl;
    if (sp.variable_h)
        ws.h_max = *std::max_element(P.h.begin(), P.h.begin() + static_cast<std::ptrdiff_t>(nt));
#pragma omp parallel
    {
#pragma omp for schedule(static)
        for (std::size_t j = 0; j < nt; ++j) {
            // GradientNode::aux: read only with contact planes or variable h.
            const double aux = sp.contact ? contact_code(P, j) : sp.variable_h ? P.h[j] : 0.0;
            ws.records.put(
                j, {P.r.x[j], P.r.y[j], P.r.z[j], P.v.x[j], P.v.y[j], P.v.z[j], pair_weight(P, sp, j), aux});
        }
#pragma omp single
        ws.pair_blocks.resize(static_cast<std::size_t>(omp_get_num_threads()));
        // One contiguous block per thread, and its pairs in a block of their own.
        PairBlock& out = ws.pair_blocks[static_cast<std::size_t>(omp_get_thread_num())];
        ws.gradient_blocks.timed(n, [&](std::size_t i0, std::size_t i1) {
            out.i0 = i0, out.i1 = i1;
            gradient_block(isa, P, nl, sp, ws, out);
        });
    }
    ws.gradient_blocks.rebalance();
}

void force_pass(Particles& P, const SphParams& sp, PassWorkspace& ws, Field& mu_max, double penalty_step) {
    force_pass(P, sp, ws, mu_max, penalty_step, best_isa());
}

void force_pass(Particles& P, const SphParams& sp, PassWorkspace& ws, Field& mu_max, double penalty_step,
                Isa isa) {
    const std::size_t n = P.n_real, nt = P.size();
    // Pass 2's records took pass 1's place as the constitutive update and the ghosts' sync wrote their T.
    if (!ws.records.holds(nt)) throw std::logic_error("force_pass: no pass-2 records (run pass 1 first)");
    if (sp.art_stress > 0.0) size_scratch(ws.art, nt);
    mu_max.resize(n);
    if (sp.hourglass > 0.0 && P.hourglass_acc.x.size() != n) P.hourglass_acc.resize(n);  // zero at the start
#pragma omp parallel
    {
#pragma omp for schedule(static)
        for (std::size_t j = 0; j < nt; ++j) {
            // The weight as pass 1 formed it (its records are overwritten here): neither m nor rho has
            // changed since.
            const double vol = pair_weight(P, sp, j);
            ForceNode& fn = ws.records.force_mut(j);  // its T is there
            fn.x = P.r.x[j], fn.y = P.r.y[j], fn.z = P.r.z[j];
            fn.vx = P.v.x[j], fn.vy = P.v.y[j], fn.vz = P.v.z[j];
            fn.vol = vol, fn.mass = P.mass[j], fn.rho = P.rho[j], fn.cs = P.cs[j];
            fn.h = sp.variable_h ? P.h[j] : sp.kernel.h;
        }
        if (sp.art_stress > 0.0) {
            // Reals from their stress; ghosts as the mirror image F R F of their source's.
#pragma omp for schedule(static)
            for (std::size_t i = 0; i < n; ++i) ws.art[i] = particle_art_stress(P, sp, i);
#pragma omp for schedule(static)
            for (std::size_t g = n; g < nt; ++g) {
                const std::array<double, 6>& R = ws.art[P.ghost_src[g - n]];
                const unsigned f = P.ghost_flip[g - n];
                ws.art[g] = {R[0], mirror_sign(f, 0, 1) * R[1], mirror_sign(f, 0, 2) * R[2],
                             R[3], mirror_sign(f, 1, 2) * R[4], R[5]};
            }
            run_force_pair_sums<true>(P, sp, ws, ws.force_blocks, mu_max, penalty_step, isa);
        } else {
            run_force_pair_sums<false>(P, sp, ws, ws.force_blocks, mu_max, penalty_step, isa);
        }
    }
    ws.force_blocks.rebalance();
}

}  // namespace fragsph
