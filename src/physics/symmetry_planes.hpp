/** @file
 *  @brief Axis-aligned mirror planes enforced by ghost particles: every real particle within the kernel
 *  support of a set of planes gets an image for each non-empty subset of them (corners included). A ghost
 *  carries the mirrored velocity, and its stress and correction matrix mirrored as P T P with
 *  P = diag(+-1), so the pair sums see the exact mirror of the body (no work is done by the plane). */
#pragma once

#include <vector>

#include "core/particles.hpp"

namespace fragsph {

struct SymmetryPlane {
    int axis = 0;         ///< 0 = x, 1 = y, 2 = z
    double position = 0;  ///< the plane is {r[axis] = position} [m]
};

/// Rebuilds the ghosts of P (indices >= n_real) for particles within `reach` [m] of the planes, copying
/// position, velocity, mass and density (mirrored). Deterministic: ghosts appear in source order.
void build_ghosts(Particles& P, const std::vector<SymmetryPlane>& planes, double reach);

/// Moves the existing ghosts with their sources (position, velocity, mass, density, energy), keeping the
/// ghost set: valid while no particle has moved more than the reach margin since build_ghosts.
void update_ghosts(Particles& P);

/// Copies to every ghost the fields the force pass reads after the material update (T = sigma C, sound
/// speed, pressure, failure flag), mirrored.
void sync_ghosts(Particles& P);

/// Sign of a component in axis a of the reflection encoded by flip bits.
inline double flip_sign(unsigned flip, int a) {
    return (flip >> a) & 1u ? -1.0 : 1.0;
}

/// Sign of the (a, b) component of a tensor mirrored as F X F, F = diag(flip signs).
inline double mirror_sign(unsigned flip, int a, int b) {
    return flip_sign(flip, a) * flip_sign(flip, b);
}

}  // namespace fragsph
