/** @file
 *  @brief Maximum-principal-stress spall: a particle fails for good when the largest principal value of
 *  sigma = -p I + S reaches sigma_p; a failed particle keeps no deviatoric stress and no tension. */
#pragma once

#include <Eigen/Eigenvalues>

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
inline bool spalls(double p, const Sym6& S, double sigma_p) {
    return max_principal(full_stress(p, S)) >= sigma_p;
}

}  // namespace fragsph
