/** @file
 *  @brief Neighbour lists in compressed-row form for the real particles, built from a CellGrid over
 *  reals and ghosts. Each list is in the grid's fixed order, so every gather loop sums in the same
 *  order whatever the thread count. */
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/cell_grid.hpp"
#include "core/isa.hpp"
#include "core/particles.hpp"

namespace fragsph {

struct NeighborList {
    std::vector<std::uint32_t> offset;  ///< neighbours of i are index[offset[i] .. offset[i+1])
    std::vector<std::uint32_t> index;   ///< particle indices (reals or ghosts), i itself excluded

    /// Rebuilds the lists of the first n_real points: all points j != i with |r_i - r_j| < radius [m],
    /// scanning at the best instruction-set level of this CPU; the overload with isa scans at a given level
    /// (every level gives the same lists).
    void build(const Particles& P, const CellGrid& grid, double radius);
    void build(const Particles& P, const CellGrid& grid, double radius, Isa isa);
    /// The same with a radius of each real's own, radius[i] <= the grid's cell size (variable h: a pair
    /// needs h_i + h_j, so i lists to h_i + max h plus the skin, not to twice the largest h).
    void build(const Particles& P, const CellGrid& grid, std::span<const double> radius);
    void build(const Particles& P, const CellGrid& grid, std::span<const double> radius, Isa isa);

    std::size_t count(std::size_t i) const { return offset[i + 1] - offset[i]; }
    double mean_count() const;
    /// Heap bytes of the lists, counting the most entries `index` has held during a build (its threads'
    /// regions with their room to grow).
    std::size_t heap_bytes() const;

private:
    /// own: radius of each real, or empty for `radius` for all.
    void build(const Particles& P, const CellGrid& grid, double radius, const double* own, Isa isa);
    /// Moves each thread's block from its region to its place after the prefix sum (see the build).
    void close_gaps();

    std::vector<std::size_t> start_;  // thread t's region in `index` during a build, from start_[t] on
    std::vector<std::size_t> in_;     // entries thread t wrote in its region
    std::vector<std::size_t> used_;   // entries of thread t's block (region and overflow), last build
    std::vector<std::size_t> first_;  // the first real of thread t's block
    std::vector<std::vector<std::uint32_t>> overflow_;  // what outgrew a region; freed after the build
    std::size_t touched_ = 0;  // the most entries `index` has held (its resident part)
};

}  // namespace fragsph
