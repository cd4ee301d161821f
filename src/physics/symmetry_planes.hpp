/** @file
 *  @brief Axis-aligned mirror planes enforced by ghost particles: every real particle within the kernel
 *  support of a set of planes gets an image for each non-empty subset of them (corners included). A ghost
 *  carries the mirrored velocity, and its stress and correction matrix mirrored as P T P with
 *  P = diag(+-1), so the pair sums see the exact mirror of the body (no work is done by the plane).
 *
 *  A contact plane is a mirror that pushes but never pulls: the interface of two identical bodies in
 *  frictionless contact, which can open (a plain mirror plane welds a body to its image). A particle lets
 *  go of the contact planes when the normal stress on the plane's orientation turns tensile at it, and
 *  takes hold again when it comes back within half a particle spacing, moving toward the plane; while it
 *  has let go, no pair joins it to a ghost across a contact plane, nor its ghosts to anyone. */
#pragma once

#include <utility>
#include <vector>

#include "core/particles.hpp"
#include "physics/pass_types.hpp"

namespace fragsph {

struct SymmetryPlane {
    int axis = 0;          ///< 0 = x, 1 = y, 2 = z
    double position = 0;   ///< the plane is {r[axis] = position} [m]
    bool contact = false;  ///< unilateral: the mirror body is let go of under tension (see above)
    bool operator==(const SymmetryPlane&) const = default;
};

/// Updates Particles::released for the reals within `reach` [m] of a contact plane: let go where
/// sigma_nn = S_nn - p > 0, take hold again within dp / 2 of the plane while moving toward it.
void update_plane_contact(Particles& P, const std::vector<SymmetryPlane>& planes, double reach, double dp);

/// Rebuilds the ghosts of P (indices >= n_real) for particles within `reach` [m] of the planes, copying
/// position, velocity, mass, density and h (mirrored). Deterministic: ghosts appear in source order. The
/// ghosts have only the fields the passes read of a neighbour (Particles::resize_with_ghosts).
void build_ghosts(Particles& P, const std::vector<SymmetryPlane>& planes, double reach);

/// Moves the existing ghosts with their sources (position, velocity, mass, density, h), keeping the
/// ghost set: valid while no particle has moved more than the reach margin since build_ghosts.
void update_ghosts(Particles& P);

/// Copies to every ghost the fields the force pass reads after the material update (sound speed, failure
/// flag, and T = sigma C, which begins the ghost's pass-2 record in `records` from its source's), mirrored;
/// with velocity_gradient also L (for the hourglass penalty).
void sync_ghosts(Particles& P, PassRecords& records, bool velocity_gradient = false);

/// The side of each plane the body lies on (+1 above, -1 below its position), from the centroid of the
/// reals; 0 for a plane through the centroid (no side: such a plane reflects nothing).
std::vector<int> body_sides(const Particles& P, const std::vector<SymmetryPlane>& planes);

/// Moves every real that has crossed a plane (it stands for its twin across it) back to the body's side as
/// that twin: r_a -> 2 position - r_a, the a components of v, acc and the hourglass acceleration negated, and
/// S, dS, corr and L mirrored as P X P (T is formed again before it is read). Exact by the mirror symmetry
/// the planes express; it keeps every particle within reach of its ghosts. Returns the number of reflections
/// (the lists must then be rebuilt). With crossed, the reflected reals in index order, each with the bits
/// of the axes it was reflected on (as Particles::ghost_flip counts them), replace its content.
std::size_t reflect_crossed(Particles& P, const std::vector<SymmetryPlane>& planes,
                            const std::vector<int>& sides,
                            std::vector<std::pair<std::uint32_t, unsigned>>* crossed = nullptr);

/// The positions r and velocities v of the first n reals as reflect_crossed would leave them, the same
/// test and arithmetic, without the rest of the state (what the census reads).
void fold_crossed(VecField& r, VecField& v, std::size_t n, const std::vector<SymmetryPlane>& planes,
                  const std::vector<int>& sides);

/// M X M of real i's tensor X, M = diag of the flip signs of bits: exact, and its own inverse (nothing where
/// X does not hold i, as C without the correction).
void mirror_tensor(MatField& X, std::size_t i, unsigned bits);
void mirror_tensor(SymField& X, std::size_t i, unsigned bits);
/// M x of real i's vector x (nothing where X does not hold i).
void mirror_vector(VecField& X, std::size_t i, unsigned bits);

/// How far the deepest real stands beyond a plane on the far side from the body [m]; 0 if none does.
double crossing_depth(const Particles& P, const std::vector<SymmetryPlane>& planes,
                      const std::vector<int>& sides);

/// Sign of a component in axis a of the reflection encoded by flip bits.
inline double flip_sign(unsigned flip, int a) {
    return (flip >> a) & 1u ? -1.0 : 1.0;
}

/// Sign of the (a, b) component of a tensor mirrored as F X F, F = diag(flip signs).
inline double mirror_sign(unsigned flip, int a, int b) {
    return flip_sign(flip, a) * flip_sign(flip, b);
}

}  // namespace fragsph
