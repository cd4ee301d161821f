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
 * conserved.
 *
 *  Each pass first packs what a neighbour contributes into one contiguous record per particle (one or two
 *  cache lines per neighbour instead of one per field), and pass 2 reuses the kernel factor dW/dr / r of
 *  every pair computed in pass 1. */
#pragma once

#include <array>
#include <vector>

#include "core/isa.hpp"
#include "core/kernel.hpp"
#include "core/neighbor_list.hpp"
#include "core/particles.hpp"
#include "physics/pass_types.hpp"

namespace fragsph {

/// Monaghan's artificial stress R = Q diag(-epsilon max(s_k, 0) / rho^2) Q^T of a Cauchy stress with
/// principal values s_k and axes Q: tension only [Pa m^6/kg^2 = m^2/s^2 per kg/m^3].
Mat3 artificial_stress(const Mat3& sigma, double rho, double epsilon);

/// Pass 1: fills P.corr and P.L of the real particles, and their pairs within the support (ws.pair_blocks,
/// ws.pair_off, ws.pair_n), at the best instruction-set level of
/// this CPU (core/isa.hpp). The overload with isa runs a given level (tests: every level gives the same
/// bits).
void gradient_pass(Particles& P, const NeighborList& nl, const SphParams& sp, PassWorkspace& ws);
void gradient_pass(Particles& P, const NeighborList& nl, const SphParams& sp, PassWorkspace& ws, Isa isa);

/// Pass 2: fills P.acc and adds the viscous heating to P.de of the real particles; mu_max[i] receives
/// max_j |mu_ij| [m/s] for the viscous time-step limit. Reads T from the pass-2 records the constitutive
/// update and the ghosts' sync began (constitutive_pass, sync_ghosts), P.cs, P.rho, P.v of reals and ghosts,
/// and the pairs of pass 1 on the same positions (through the list pass 1 was given). With sp.hourglass > 0
/// it also adds xi G dt times the penalty sum to P.hourglass_acc (G the shear modulus, dt the step being
/// taken: penalty_step = xi G dt) and adds P.hourglass_acc to P.acc; it then reads P.L of the ghosts too
/// (sync_ghosts with the gradient). Without artificial stress and penalty it runs at the best instruction-set
/// level; the overload with isa runs a given level (every level gives the same bits).
void force_pass(Particles& P, const SphParams& sp, PassWorkspace& ws, Field& mu_max,
                double penalty_step = 0.0);
void force_pass(Particles& P, const SphParams& sp, PassWorkspace& ws, Field& mu_max, double penalty_step,
                Isa isa);

/// The velocity gradient L of every real on the pairs of the last pass 1 and the records of the last pass 2
/// (their positions and volumes, the geometry of its forces), with the velocities of P (reals and ghosts),
/// written into the records first: L_i = sum_j V_j (v_j - v_i) (x) grad_i W_ij C_i^T as pass 1 forms it,
/// the same operations in the same order, so with the velocities pass 1 had it is pass 1's L to the bit.
/// No support test and no kernel: the stored factors. The lists and pairs must be those of the last passes,
/// and the points at the records' places those of pass 2 (no reflection since). The overload with isa runs
/// a given level (every level gives the same bits).
void gradient_on_last_pairs(const Particles& P, const SphParams& sp, PassWorkspace& ws, MatField& L);
void gradient_on_last_pairs(const Particles& P, const SphParams& sp, PassWorkspace& ws, MatField& L, Isa isa);

}  // namespace fragsph
