/** @file
 *  @brief Neighbour lists in compressed-row form for the real particles, built from a CellGrid over
 *  reals and ghosts. Each list is in the grid's fixed order, so every gather loop sums in the same
 *  order whatever the thread count. */
#pragma once

#include <cstdint>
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

    std::size_t count(std::size_t i) const { return offset[i + 1] - offset[i]; }
    double mean_count() const;
    /// Heap bytes of the lists and of the other threads' build buffers.
    std::size_t heap_bytes() const;

private:
    std::vector<std::vector<std::uint32_t>> scratch_;  // lists of threads 1.. in the last build
};

}  // namespace fragsph
