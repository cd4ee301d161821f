/** @file
 *  @brief The two SPH neighbour passes (gather-only: each particle sums its own list in a fixed order).
 *
 *  Pass 1 (gradient_pass): correction matrix C_i = B_i^{-T}, B_i = sum_j V_j (r_j - r_i) (x) grad_i W_ij
 *  (Randles & Libersky 1996; Bonet & Lok 1999), and velocity gradient L_i = sum_j V_j (v_j - v_i) (x) C_i
 * grad_i W_ij. With C_i the velocity gradient of any linear field is exact.
 *
 *  Pass 2 (force_pass): m_i dv_i/dt = sum_j V_i V_j (T_i + T_j) grad_i W_ij - sum_j m_i m_j Pi_ij grad_i W_ij
 * with T = sigma C, the form of Bonet & Lok (1999) that conserves linear and, for symmetric sigma and
 * corrected gradients, angular momentum exactly; the artificial viscosity Pi_ij (Monaghan & Gingold 1983)
 * acts along r_ij with the plain kernel gradient, so it is central too. Its heating 1/2 sum_j m_j Pi_ij v_ij
 * . grad_i W_ij is added to de/dt, so that with de/dt = sigma : L / rho the semi-discrete total energy is
 * conserved. */
#pragma once

#include <vector>

#include "core/kernel.hpp"
#include "core/neighbor_list.hpp"
#include "core/particles.hpp"

namespace fragsph {

struct SphParams {
    Kernel kernel;
    bool corrected = true;  ///< kernel-gradient correction on/off (off: C = I)
    double av_alpha = 1.0;  ///< linear viscosity coefficient [-]
    double av_beta = 2.0;   ///< quadratic viscosity coefficient [-]
    double av_eta = 0.1;    ///< eta/h in mu_ij = h v_ij.r_ij / (r_ij^2 + eta^2) [-]
    /// The correction is dropped (C = I) where B is near-singular: det(B) / (tr(B)/3)^3 below min_isotropy
    /// (neighbours on a line or in a plane), or tr(B)/3 below min_fill (a nearly empty neighbourhood).
    double min_isotropy = 0.01;
    double min_fill = 0.1;
};

/// Pass 1: fills P.corr and P.L of the real particles.
void gradient_pass(Particles& P, const NeighborList& nl, const SphParams& sp);

/// Pass 2: fills P.acc and adds the viscous heating to P.de of the real particles; mu_max[i] receives
/// max_j |mu_ij| [m/s] for the viscous time-step limit. Reads P.T, P.cs, P.rho, P.v of reals and ghosts.
void force_pass(Particles& P, const NeighborList& nl, const SphParams& sp, std::vector<double>& mu_max);

}  // namespace fragsph
