/** @file
 *  @brief Neighbour-list construction: one parallel scan into per-thread regions of the lists, a prefix
 *  sum, and the regions moved into place. */
#include "core/neighbor_list.hpp"

#include <omp.h>

#include <algorithm>
#include <cstring>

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
    // One candidate scan, each thread listing its contiguous block of reals into a region of `index` of
    // the size its block had in the last build and a sixteenth more, what outgrows the region going to a
    // buffer of its own. After the prefix sum the blocks are moved to their places (close_gaps). So the
    // lists take their own size and the regions' room to grow, not a second copy of the other threads'
    // blocks. The lists are those of a serial build, in the same order, whatever the thread count.
    bool learn = false;  // this build counts the blocks first (a new team); shared
#pragma omp parallel
    {
        const std::size_t t = static_cast<std::size_t>(omp_get_thread_num());
        const std::size_t nt = static_cast<std::size_t>(omp_get_num_threads());
        const auto [i0, i1] = thread_block(n);
        const auto r2max = [&](std::size_t i) { return own ? own[i] * own[i] : radius * radius; };
#pragma omp single
        learn = used_.size() != nt;
        if (learn) {
            // A new team has no last build: it counts its blocks first (one scan more, once a run), since
            // regions too small would hold the lists twice, in the buffers and in `index`, for a moment.
            std::vector<std::uint32_t> one;
            std::size_t count = 0;
            for (std::size_t i = i0; i < i1; ++i) {
                const auto id = static_cast<std::uint32_t>(i);
                one.resize(std::max<std::size_t>(one.size(), grid.candidate_count(id) + 8));
                count += grid.append_within(id, r2max(i), one.data(), isa);
            }
#pragma omp single
            used_.resize(nt);
            used_[t] = count;
#pragma omp barrier
        }
#pragma omp single
        {
            start_.resize(nt + 1), in_.resize(nt), first_.resize(nt), overflow_.resize(nt);
            start_[0] = 0;
            for (std::size_t k = 0; k < nt; ++k) start_[k + 1] = start_[k] + used_[k] + used_[k] / 16 + 1024;
            if (index.size() < start_[nt]) size_scratch(index, start_[nt]);  // the last lists are not kept
            touched_ = std::max(touched_, index.size());
        }
        const std::size_t room = start_[t + 1] - start_[t];
        std::vector<std::uint32_t>& spill = overflow_[t];
        std::size_t in = 0, out_n = 0;  // entries in the region, and in the overflow
        bool spilled = false;
        for (std::size_t i = i0; i < i1; ++i) {
            const auto id = static_cast<std::uint32_t>(i);
            const std::size_t need = grid.candidate_count(id) + 8;  // + one group for the wide scan
            std::uint32_t* out;
            if (!spilled && in + need <= room) {
                out = index.data() + start_[t] + in;
            } else {
                spilled = true;
                if (spill.size() < out_n + need) spill.resize((out_n + need) + (out_n + need) / 8);
                out = spill.data() + out_n;
            }
            const std::uint32_t m = grid.append_within(id, r2max(i), out, isa);
            offset[i + 1] = m;
            (spilled ? out_n : in) += m;
        }
        in_[t] = in, used_[t] = in + out_n, first_[t] = i0;
#pragma omp barrier
#pragma omp single
        {
            for (std::size_t i = 0; i < n; ++i) offset[i + 1] += offset[i];
            close_gaps();
            touched_ = std::max(touched_, index.size());
            index.resize(offset[n]);
        }
    }
}

void NeighborList::close_gaps() {
    const std::size_t nt = used_.size();
    if (index.size() < offset.back()) index.resize(offset.back());  // keeps the regions' contents
    // Block t goes from start_[t] to offset[first_[t]]. A block that moves up is moved after the blocks
    // above it (so none of their entries is overwritten before it has moved), one that moves down or
    // stays after the blocks below it; the two orders do not conflict: a block moving down ends where the
    // next begins, below that block's region when that one moves up.
    auto move = [&](std::size_t t) {
        const std::size_t to = offset[first_[t]];
        if (to != start_[t])
            std::memmove(index.data() + to, index.data() + start_[t], in_[t] * sizeof(std::uint32_t));
        std::copy_n(overflow_[t].begin(), used_[t] - in_[t],
                    index.begin() + static_cast<std::ptrdiff_t>(to + in_[t]));
        if (!overflow_[t].empty()) std::vector<std::uint32_t>().swap(overflow_[t]);
    };
    for (std::size_t t = nt; t-- > 0;)
        if (offset[first_[t]] > start_[t]) move(t);
    for (std::size_t t = 0; t < nt; ++t)
        if (offset[first_[t]] <= start_[t]) move(t);
}

double NeighborList::mean_count() const {
    const std::size_t n = offset.empty() ? 0 : offset.size() - 1;
    return n == 0 ? 0.0 : static_cast<double>(offset[n]) / static_cast<double>(n);
}

std::size_t NeighborList::heap_bytes() const {
    return fragsph::heap_bytes(offset, overflow_) + std::max(touched_, index.size()) * sizeof(std::uint32_t);
}

}  // namespace fragsph
