/** @file
 *  @brief Sorted cell list: particles binned into cubic cells of a given size and sorted by cell key,
 *  so that the cells of one (y, z) column are contiguous. Unbounded domains cost nothing extra
 *  (no dense grid), which matters once fragments fly far apart. */
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/isa.hpp"

namespace fragsph {

class CellGrid {
public:
    /// Bins the points (x, y, z) [m] into cells of edge `cell` [m]. Deterministic and serial-free of
    /// thread effects: the order within a cell is the particle index order.
    void build(std::span<const double> x, std::span<const double> y, std::span<const double> z, double cell);

    /// The number of points in the 27 cells around point i's cell (i included): room append_within needs.
    std::uint32_t candidate_count(std::uint32_t i) const {
        std::uint32_t total = 0;
        for (int k = 0; k < 9; ++k)
            total += ranges_[9 * cell_of_[i] + k].second - ranges_[9 * cell_of_[i] + k].first;
        return total;
    }

    /// Writes to out, in a fixed order, every point j != i in the 27 cells around point i's cell with
    /// (x_i - x_j)^2 + (y_i - y_j)^2 + (z_i - z_j)^2 < r2max, and returns their number; out must have room
    /// for candidate_count(i). It reads the coordinates the grid keeps in cell order, so the candidates are
    /// scanned contiguously, and appends without a branch: about one candidate in seven is kept, in an
    /// unpredictable pattern, so a branch would mispredict often.
    std::uint32_t append_within(std::uint32_t i, double r2max, std::uint32_t* out) const {
        const std::uint32_t c = cell_of_[i];
        const double xi = sx_[slot_of_[i]], yi = sy_[slot_of_[i]], zi = sz_[slot_of_[i]];
        std::uint32_t m = 0;
        for (int k = 0; k < 9; ++k) {
            const auto [lo, hi] = ranges_[9 * c + k];
            for (std::uint32_t s = lo; s < hi; ++s) {
                const double dx = xi - sx_[s], dy = yi - sy_[s], dz = zi - sz_[s];
                const std::uint32_t j = order_[s];
                out[m] = j;
                m += (dx * dx + dy * dy + dz * dz < r2max) & (j != i) ? 1u : 0u;
            }
        }
        return m;
    }

    /// append_within at instruction-set level isa (the scalar scan in a build without levels); out needs
    /// room for candidate_count(i) + 8. Every level gives the same list.
    std::uint32_t append_within(std::uint32_t i, double r2max, std::uint32_t* out, Isa isa) const;

#if FRAGSPH_ISA_LEVELS
    /// append_within at the AVX-512 level (cell_grid_avx512.cpp): eight candidates at a time, the kept ones
    /// packed by a compress. The same list in the same order; out needs room for candidate_count(i) + 8.
    [[gnu::target("arch=x86-64-v4")]] std::uint32_t append_within_v4(std::uint32_t i, double r2max,
                                                                     std::uint32_t* out) const;
    /// The same at the AVX2 level (cell_grid_avx2.cpp): four candidates at a time; out needs room for
    /// candidate_count(i) + 8 too.
    [[gnu::target("arch=x86-64-v3")]] std::uint32_t append_within_v3(std::uint32_t i, double r2max,
                                                                     std::uint32_t* out) const;
#endif

    std::size_t n_cells() const {
        return cell_start_.size() - 1;
    }
    double cell_size() const {
        return cell_;
    }
    std::size_t heap_bytes() const;

private:
    static std::uint64_t key(std::int64_t ix, std::int64_t iy, std::int64_t iz);
    /// order_ by a counting sort over the box of the points' cells, where that box is small; false
    /// (order_ untouched) where it is not.
    bool count_sort();

    double cell_ = 1.0;
    std::vector<std::uint64_t> keys_;         // key of point i
    std::vector<std::uint32_t> order_;        // points sorted by (key, index)
    std::vector<std::uint32_t> merged_;       // the merge buffer of the sort, kept between builds
    std::vector<std::uint64_t> sorted_keys_;  // keys_[order_[s]]
    std::vector<std::uint32_t> cell_start_;   // start in order_ of each distinct cell, plus end
    std::vector<std::uint32_t> cell_of_;      // distinct-cell index of point i
    std::vector<std::uint32_t> slot_of_;      // position of point i in order_
    std::vector<double> sx_, sy_, sz_;        // coordinates in order_ (contiguous candidate scans)
    std::vector<std::pair<std::uint32_t, std::uint32_t>> ranges_;  // 9 column ranges per cell
};

}  // namespace fragsph
