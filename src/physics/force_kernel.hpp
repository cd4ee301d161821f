/** @file
 *  @brief Pass 2 without artificial stress and hourglass penalty (the fragmentation runs) for a block of
 *  real particles, compiled for each instruction-set level (core/isa.hpp). Used by force_pass
 *  (sph_passes.hpp), whose contract it implements. */
#pragma once

#include <cstddef>
#include <vector>

#include "core/isa.hpp"
#include "physics/sph_passes.hpp"

namespace fragsph {

/// Adds V_j (T_i + T_j) g, one pair's stress force per unit mass times rho_i (T row-major), to (fx, fy, fz).
inline void add_stress_pair(const double* Ti, const double* Tj, double v, double gx, double gy, double gz,
                            double& fx, double& fy, double& fz) {
    fx += v * ((Ti[0] + Tj[0]) * gx + (Ti[1] + Tj[1]) * gy + (Ti[2] + Tj[2]) * gz);
    fy += v * ((Ti[3] + Tj[3]) * gx + (Ti[4] + Tj[4]) * gy + (Ti[5] + Tj[5]) * gz);
    fz += v * ((Ti[6] + Tj[6]) * gx + (Ti[7] + Tj[7]) * gy + (Ti[8] + Tj[8]) * gz);
}

/// Monaghan's (1992) viscosity of a pair (i, j): mu = h v_ij.r_ij / (r^2 + eta2) and m_j Pi_ij =
/// m_j (-alpha cbar mu + beta mu^2) / rhobar, with the means of the sound speeds and densities. Shared by
/// the vector kernel and the scalar one (sph_passes.cpp), so that both evaluate it alike; the callers keep
/// it for approaching pairs (vr < 0) only.
struct PairViscosity {
    double mu, mPi;
};
inline PairViscosity monaghan_viscosity(double h, double eta2, double alpha, double beta, double vr,
                                        double r2, double cs_i, double cs_j, double rho_i, double rho_j,
                                        double m_j) {
    const double mu = h * vr / (r2 + eta2);
    const double cbar = 0.5 * (cs_i + cs_j), rhobar = 0.5 * (rho_i + rho_j);
    return {mu, m_j * (-alpha * cbar * mu + beta * mu * mu) / rhobar};
}

/// Pass 2 for the real particles [i0, i1): P.acc, the viscous heating added to P.de, and mu_max. Reads
/// ws.force and the compacted pairs of pass 1. Identical results at every isa.
void force_block(Isa isa, Particles& P, const NeighborList& nl, const SphParams& sp, const PassWorkspace& ws,
                 Field& mu_max, std::size_t i0, std::size_t i1);

}  // namespace fragsph
