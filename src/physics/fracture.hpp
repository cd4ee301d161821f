/** @file
 *  @brief Maximum-principal-stress spall: a particle fails for good when the largest principal value of
 *  sigma = -p I + S reaches sigma_p; a failed particle keeps no deviatoric stress and no tension. */
#pragma once

#include <Eigen/Eigenvalues>
#include <cmath>

#include "core/tensor.hpp"

namespace fragsph {

/// Largest principal value [Pa] of the symmetric stress sigma.
inline double max_principal(const Mat3& sigma) {
    Eigen::SelfAdjointEigenSolver<Mat3> es;
    es.computeDirect(sigma, Eigen::EigenvaluesOnly);
    return es.eigenvalues()(2);  // ascending order
}

/// Full stress tensor [Pa] from pressure p [Pa] and deviator S [Pa].
inline Mat3 full_stress(double p, const Sym6& S) {
    return to_mat(S) - p * Mat3::Identity();
}

/// True if the stress state (p, S) reaches the spall strength sigma_p [Pa].
///
/// Most particles are far from it, so a bound decides first: the largest principal value of -p I + S is
/// -p + lambda_max(S) <= -p + |S| (Frobenius norm, which bounds every eigenvalue of a symmetric matrix).
/// Only where the bound comes within a relative 1e-9 of sigma_p (far above the eigensolver's round-off)
/// are the principal values computed, so the answer is always the eigensolver's.
inline bool spalls(double p, const Sym6& S, double sigma_p) {
    const double s_norm = std::sqrt(ddot_self(S));
    if (-p + s_norm + 1e-9 * (std::abs(p) + s_norm) < sigma_p) return false;
    return max_principal(full_stress(p, S)) >= sigma_p;
}

}  // namespace fragsph
