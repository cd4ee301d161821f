/** @file
 *  @brief Neighbour-list construction: one parallel scan into per-thread buffers, a prefix sum, a parallel
 * copy. */
#include "core/neighbor_list.hpp"

#include <omp.h>

#include <algorithm>

#include "core/thread_block.hpp"

namespace fragsph {

void NeighborList::build(const Particles& P, const CellGrid& grid, double radius) {
    build(P, grid, radius, best_isa());
}

void NeighborList::build(const Particles& P, const CellGrid& grid, double radius, Isa isa) {
    build(P, grid, radius, nullptr, isa);
}

void NeighborList::build(const Particles& P, const CellGrid& grid, std::span<const double> radius) {
    build(P, grid, radius, best_isa());
}

void NeighborList::build(const Particles& P, const CellGrid& grid, std::span<const double> radius, Isa isa) {
    build(P, grid, 0.0, radius.data(), isa);
}

void NeighborList::build(const Particles& P, const CellGrid& grid, double radius, const double* own,
                         Isa isa) {
    const std::size_t n = P.n_real;
    offset.resize(n + 1);
    offset[0] = 0;
    // One candidate scan: each thread lists its contiguous block of particles into a buffer, then copies
    // the block into place after the prefix sum. Thread 0's block starts at 0, so it lists straight into
    // `index`; the others use buffers kept between builds. The lists are those of a serial build, in the
    // same order, whatever the thread count.
#pragma omp parallel
    {
        const std::size_t t = static_cast<std::size_t>(omp_get_thread_num());
#pragma omp single
        scratch_.resize(static_cast<std::size_t>(omp_get_num_threads()));
        std::vector<std::uint32_t>& buf = t == 0 ? index : scratch_[t];
        const auto [i0, i1] = thread_block(n);
        std::size_t used = 0;
        for (std::size_t i = i0; i < i1; ++i) {
            const auto id = static_cast<std::uint32_t>(i);
            const std::size_t room = used + grid.candidate_count(id) + 8;  // + one group for the wide scan
            // Grown by an eighth beyond the need: the buffers keep their size between builds, so once warm
            // this seldom zero-fills more than a few entries.
            if (buf.size() < room) buf.resize(room + room / 8);
            std::uint32_t* out = buf.data() + used;
            const double r2max = own ? own[i] * own[i] : radius * radius;
            const std::uint32_t m = grid.append_within(id, r2max, out, isa);
            offset[i + 1] = m, used += m;
        }
#pragma omp barrier
#pragma omp single
        {
            for (std::size_t i = 0; i < n; ++i) offset[i + 1] += offset[i];
            index.resize(offset[n]);  // keeps thread 0's block in front
        }
        if (t > 0) std::copy_n(buf.begin(), used, index.begin() + offset[i0]);
    }
}

double NeighborList::mean_count() const {
    const std::size_t n = offset.empty() ? 0 : offset.size() - 1;
    return n == 0 ? 0.0 : static_cast<double>(offset[n]) / static_cast<double>(n);
}

std::size_t NeighborList::heap_bytes() const {
    return fragsph::heap_bytes(offset, index, scratch_);
}

}  // namespace fragsph
