/** @file
 *  @brief When must the neighbour lists be rebuilt? A local, conservative test.
 *
 *  At a build every pair closer than reach = support + skin is listed. A pair (i, j) that is not listed
 *  was at least max(reach, gap) apart, where gap is the distance between the build cells of i and j
 *  (cells of edge `reach`: 0 for touching cells, reach for cells two apart, 2 reach beyond). With d the
 *  displacement since the build, m_c the mean displacement of the points of cell c and R_c the largest
 *  |d - m_c| in it, the pair is now at least max(reach, gap) - R_c - R_c' - |m_c - m_c'| apart. The lists
 *  stay valid while that bound is at least the support for every pair of cells up to two apart, and while
 *  2 reach - 2 max R - (diagonal of the box of all m_c) >= support covers all farther pairs. Ghosts are
 * points of their own (displaced as the mirror of their source); a particle that had no ghost for a plane at
 * the build and now comes within the support of it needs one, so that also forces a rebuild.
 *
 *  With variable h the lists are built to a radius of each real's own, R_i = (h_i + H_c)(1 + skin), H_c
 *  the largest h at the build in i's cell and the cells up to two apart (local_radii): a pair then needs
 *  |r_ij| < h_i + h_j now, and an unlisted one was at least max(R_i, gap) apart, so the bound above holds
 *  for a pair of cells with the support replaced by the larger h(t) in the two cells and the reach by the
 *  least R_i - h_i(t) of the reals in them. One grown h thus lengthens only the lists near it.
 *
 *  Compared with one global bound on the displacement relative to the mean motion, this keeps the lists
 *  while a body is compressed against a plane (its ghosts approach its far side at twice the speed, but
 *  nowhere near it) and while fragments fly apart, and rebuilds only where neighbours really close in. */
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/particles.hpp"
#include "physics/symmetry_planes.hpp"

namespace fragsph {

class ListGuard {
public:
    /// Records the build state: positions of reals, the cell of every point (reals and ghosts), the
    /// neighbouring cells up to two apart, and which planes each real had a ghost for.
    void reset(const Particles& P, const std::vector<SymmetryPlane>& planes, double reach);
    /// After reset(P, planes, reach): each real's list radius min(reach, (h_i + H_c)(1 + skin)), H_c the
    /// largest h of the points in its cell and the cells up to two apart. Build the lists to these and
    /// hand them to use_radii: the guard is then valid at the build with a margin of skin (h_i + H_c).
    std::vector<double> local_radii(const Particles& P, double skin) const;
    /// After reset(P, planes, reach): the lists were built to a radius of each real's own (own[i] <= reach,
    /// the cell size), with the pair support h_i + h_j of variable h; stale() tests each pair of cells
    /// against the larger h(t) of the two.
    void use_radii(std::span<const double> own);

    /// True once some pair may have come within `support` without being listed; with radii of the reals'
    /// own, within h_i + h_j (P.h), where `support` is twice the largest h now. beyond: the depth of the
    /// deepest real past a plane (crossing_depth), whose support reaches that much further into the image,
    /// so every real within support + beyond of a plane needs a ghost.
    bool stale(const Particles& P, const std::vector<SymmetryPlane>& planes, double support,
               double beyond = 0.0) const;

    std::size_t heap_bytes() const;

private:
    double reach_ = 0.0;
    std::vector<double> x0_, y0_, z0_;       // real positions at the build
    std::vector<std::uint8_t> plane_mask_;   // bit q: real i had a ghost for plane q
    std::vector<std::uint32_t> cell_start_;  // points of cell c: members_[cell_start_[c] ..)
    std::vector<std::uint32_t> members_;     // point indices grouped by cell
    std::vector<std::uint32_t> pair_start_;  // cells near c (each pair once): near_[pair_start_[c] ..)
    std::vector<std::uint32_t> near_;        // neighbouring cell index
    std::vector<double> own_;                // each real's list radius, or empty: reach for all
    // Scratch of stale(): per cell mean displacement and spread.
    mutable std::vector<double> mx_, my_, mz_, spread_;
    mutable std::vector<double> slack_;  // with own radii: least R_i - h_i(t) of the cell's reals
    mutable std::vector<double> hcell_;  // with own radii: largest h(t) of the cell's points
};

}  // namespace fragsph
