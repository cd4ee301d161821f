/** @file
 *  @brief Per-particle kernels of the two SPH passes and their OpenMP drivers. */
#include "physics/sph_passes.hpp"

#include <algorithm>
#include <cmath>

namespace fragsph {

namespace {

/// Pass 1 for particle i.
inline void gradient_kernel(Particles& P, const NeighborList& nl, const SphParams& sp, std::size_t i) {
    const double xi = P.r.x[i], yi = P.r.y[i], zi = P.r.z[i];
    const double vxi = P.v.x[i], vyi = P.v.y[i], vzi = P.v.z[i];
    Mat3 B = Mat3::Zero(), A = Mat3::Zero();
    for (std::uint32_t s = nl.offset[i]; s < nl.offset[i + 1]; ++s) {
        const std::uint32_t j = nl.index[s];
        const double dx = xi - P.r.x[j], dy = yi - P.r.y[j], dz = zi - P.r.z[j];
        const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
        const double f = P.mass[j] / P.rho[j] * sp.kernel.dwdr_over_r(r);  // V_j dW/dr / r
        const Vec3 gw(dx * f, dy * f, dz * f);                             // V_j grad_i W_ij
        const Vec3 dr(-dx, -dy, -dz);
        const Vec3 dv(P.v.x[j] - vxi, P.v.y[j] - vyi, P.v.z[j] - vzi);
        B.noalias() += dr * gw.transpose();
        A.noalias() += dv * gw.transpose();
    }
    Mat3 C = Mat3::Identity();
    if (sp.corrected) {
        const double fill = B.trace() / 3.0;
        if (fill > sp.min_fill && B.determinant() > sp.min_isotropy * fill * fill * fill)
            C = B.inverse().transpose();
    }
    P.corr.set(i, C);
    P.L.set(i, A * C.transpose());
}

/// Pass 2 for particle i; returns max |mu_ij|.
inline double force_kernel(Particles& P, const NeighborList& nl, const SphParams& sp, std::size_t i) {
    const double xi = P.r.x[i], yi = P.r.y[i], zi = P.r.z[i];
    const double vxi = P.v.x[i], vyi = P.v.y[i], vzi = P.v.z[i];
    const double rhoi = P.rho[i], ci = P.cs[i];
    const double h = sp.kernel.h, eta2 = sp.av_eta * sp.av_eta * h * h;
    Mat3 Ti;
    for (int c = 0; c < 9; ++c) Ti(c / 3, c % 3) = P.T.c[c][i];
    Vec3 fs = Vec3::Zero();  // sum_j V_j (T_i + T_j) grad W
    Vec3 fv = Vec3::Zero();  // sum_j m_j Pi_ij grad W
    double heat = 0.0, mu_max = 0.0;
    for (std::uint32_t s = nl.offset[i]; s < nl.offset[i + 1]; ++s) {
        const std::uint32_t j = nl.index[s];
        const double dx = xi - P.r.x[j], dy = yi - P.r.y[j], dz = zi - P.r.z[j];
        const double r2 = dx * dx + dy * dy + dz * dz;
        const double r = std::sqrt(r2);
        const double f = sp.kernel.dwdr_over_r(r);
        const Vec3 gw(dx * f, dy * f, dz * f);
        Mat3 Tij = Ti;
        for (int c = 0; c < 9; ++c) Tij(c / 3, c % 3) += P.T.c[c][j];
        fs.noalias() += (P.mass[j] / P.rho[j]) * (Tij * gw);

        const double dvx = vxi - P.v.x[j], dvy = vyi - P.v.y[j], dvz = vzi - P.v.z[j];
        const double vr = dvx * dx + dvy * dy + dvz * dz;
        if (vr < 0.0) {
            const double mu = h * vr / (r2 + eta2);
            const double cbar = 0.5 * (ci + P.cs[j]), rhobar = 0.5 * (rhoi + P.rho[j]);
            const double Pi = (-sp.av_alpha * cbar * mu + sp.av_beta * mu * mu) / rhobar;
            fv.noalias() += (P.mass[j] * Pi) * gw;
            heat += 0.5 * P.mass[j] * Pi * (dvx * gw.x() + dvy * gw.y() + dvz * gw.z());
            mu_max = std::max(mu_max, -mu);
        }
    }
    const Vec3 a = fs / rhoi - fv;
    P.acc.set(i, a);
    P.de[i] += heat;
    return mu_max;
}

}  // namespace

void gradient_pass(Particles& P, const NeighborList& nl, const SphParams& sp) {
    const std::size_t n = P.n_real;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) gradient_kernel(P, nl, sp, i);
}

void force_pass(Particles& P, const NeighborList& nl, const SphParams& sp, std::vector<double>& mu_max) {
    const std::size_t n = P.n_real;
    mu_max.resize(n);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) mu_max[i] = force_kernel(P, nl, sp, i);
}

}  // namespace fragsph
