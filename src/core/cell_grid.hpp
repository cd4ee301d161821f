/** @file
 *  @brief Sorted cell list: particles binned into cubic cells of a given size and sorted by cell key,
 *  so that the cells of one (y, z) column are contiguous. Unbounded domains cost nothing extra
 *  (no dense grid), which matters once fragments fly far apart. */
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <utility>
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
            total += columns_[9 * cell_of_[i] + k].hi - columns_[9 * cell_of_[i] + k].lo;
        return total;
    }

    /// Writes to out, in a fixed order, every point j != i in the 27 cells around point i's cell with
    /// (x_i - x_j)^2 + (y_i - y_j)^2 + (z_i - z_j)^2 < r2max, and returns their number; out must have room
    /// for candidate_count(i). It reads the coordinates the grid keeps in cell order, so the candidates are
    /// scanned contiguously, and appends without a branch: about one candidate in seven is kept, in an
    /// unpredictable pattern, so a branch would mispredict often. The order is that of (cell key, index).
    std::uint32_t append_within(std::uint32_t i, double r2max, std::uint32_t* out) const {
        Range near[9];
        const std::uint32_t si = reach_ranges(i, r2max, near);
        const double xi = sx_[si], yi = sy_[si], zi = sz_[si];
        std::uint32_t m = 0;
        for (const auto& [lo, hi] : near)
            for (std::uint32_t s = lo; s < hi; ++s) {
                const double dx = xi - sx_[s], dy = yi - sy_[s], dz = zi - sz_[s];
                const std::uint32_t j = order_[s];
                out[m] = j;
                m += (dx * dx + dy * dy + dz * dz < r2max) & (j != i) ? 1u : 0u;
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
    using Range = std::pair<std::uint32_t, std::uint32_t>;
    /// One (y, z) column of three x-cells around a cell: the slots of cell ix - 1 are [lo, mid_lo), of ix
    /// [mid_lo, mid_hi), of ix + 1 [mid_hi, hi) (empty where the cell holds no point).
    struct Column {
        std::uint32_t lo, mid_lo, mid_hi, hi;
    };
    /// The slot ranges of the 9 columns around point i's cell, each cut to the x-cells that may hold a point
    /// within sqrt(r2max) of i (empty where none can): a cell whose box lies at r2max or beyond is not
    /// scanned. Of the 27 cells, ~20.6 meet a sphere as large as a cell, fewer a smaller one. Only cells
    /// that can hold no kept point are cut, so the list is the same in the same order. Returns i's slot.
    std::uint32_t reach_ranges(std::uint32_t i, double r2max, Range near[9]) const;
    static std::uint64_t key(std::int64_t ix, std::int64_t iy, std::int64_t iz);
    /// The cell (ix, iy, iz) of key k, as key() packed it.
    static std::array<std::int64_t, 3> coords(std::uint64_t k);
    /// The counting sort's box of cells: its lowest cell, its extent, and the number of points up to and
    /// including each of its cells in key order (empty where the sort was by comparison).
    struct BoxCounts {
        std::array<std::int64_t, 3> lo{}, dim{};
        std::vector<std::uint32_t> end;
        /// The number of points whose cell key is below that of cell (x, y, z): what a lower_bound of
        /// key(x, y, z) over the sorted keys finds, for any cell, inside the box or not.
        std::uint32_t first_at(std::int64_t x, std::int64_t y, std::int64_t z) const;
    };
    /// order_ by a counting sort over the box of the points' cells, where that box is small, with the box's
    /// counts in box; false (order_ and box untouched) where it is not.
    bool count_sort(BoxCounts& box);

    double cell_ = 1.0;
    double inv_cell_ = 1.0;                   // 1 / cell_, as the keys were computed with it
    std::vector<std::uint64_t> keys_;         // key of point i
    std::vector<std::uint32_t> order_;        // points sorted by (key, index)
    std::vector<std::uint32_t> merged_;       // the merge buffer of the sort, kept between builds
    std::vector<std::uint64_t> sorted_keys_;  // keys_[order_[s]]
    std::vector<std::uint32_t> cell_start_;   // start in order_ of each distinct cell, plus end
    std::vector<std::uint32_t> cell_of_;      // distinct-cell index of point i
    std::vector<std::uint32_t> slot_of_;      // position of point i in order_
    std::vector<double> sx_, sy_, sz_;        // coordinates in order_ (contiguous candidate scans)
    std::vector<Column> columns_;             // 9 columns per cell, (dz, dy) in key order
};

}  // namespace fragsph
