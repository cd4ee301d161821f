/** @file
 *  @brief Sorted cell list implementation. */
#include "core/cell_grid.hpp"

#include "core/heap_bytes.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

namespace fragsph {

namespace {
constexpr std::int64_t kOffset = std::int64_t{1} << 20;  // 21 bits per axis, cells in [-2^20, 2^20)
constexpr std::uint64_t kAxisMask = (std::uint64_t{1} << 21) - 1;

std::int64_t cell_coord(double x, double inv_cell) {
    const double c = std::floor(x * inv_cell);
    return std::clamp<std::int64_t>(static_cast<std::int64_t>(std::clamp(c, -1.0e7, 1.0e7)), -kOffset + 2,
                                    kOffset - 2);
}
}  // namespace

std::uint64_t CellGrid::key(std::int64_t ix, std::int64_t iy, std::int64_t iz) {
    // x is the fastest-varying part so cells (ix-1..ix+1, iy, iz) are adjacent in key order.
    return (static_cast<std::uint64_t>(iz + kOffset) << 42) |
           (static_cast<std::uint64_t>(iy + kOffset) << 21) | static_cast<std::uint64_t>(ix + kOffset);
}

std::array<std::int64_t, 3> CellGrid::coords(std::uint64_t k) {
    return {static_cast<std::int64_t>(k & kAxisMask) - kOffset,
            static_cast<std::int64_t>((k >> 21) & kAxisMask) - kOffset,
            static_cast<std::int64_t>(k >> 42) - kOffset};
}

inline std::uint32_t CellGrid::BoxCounts::first_at(std::int64_t x, std::int64_t y, std::int64_t z) const {
    const std::int64_t X = x - lo[0], Y = y - lo[1], Z = z - lo[2];
    const std::int64_t nx = dim[0], ny = dim[1], nz = dim[2];
    if (Z < 0) return 0;
    if (Z >= nz) return end.back();
    std::int64_t b;  // the first box cell at or after (x, y, z) in key order
    if (Y < 0)
        b = Z * ny * nx;
    else if (Y >= ny)
        b = (Z + 1) * ny * nx;
    else
        b = (Z * ny + Y) * nx + std::clamp<std::int64_t>(X, 0, nx);
    return b == 0 ? 0 : end[static_cast<std::size_t>(b - 1)];
}

void CellGrid::build(std::span<const double> x, std::span<const double> y, std::span<const double> z,
                     double cell) {
    cell_ = cell;
    const double inv = inv_cell_ = 1.0 / cell;
    const std::size_t n = x.size();
    keys_.resize(n);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
        keys_[i] = key(cell_coord(x[i], inv), cell_coord(y[i], inv), cell_coord(z[i], inv));

    order_.resize(n);
    BoxCounts box;
    if (!count_sort(box)) {
        std::iota(order_.begin(), order_.end(), 0u);
        // (key, index) is a total order, so the two halves sorted side by side and merged give exactly the
        // serial sort.
        auto before = [&](std::uint32_t a, std::uint32_t b) {
            return keys_[a] != keys_[b] ? keys_[a] < keys_[b] : a < b;
        };
        const auto mid = order_.begin() + static_cast<std::ptrdiff_t>(n / 2);
#pragma omp parallel sections
        {
#pragma omp section
            std::sort(order_.begin(), mid, before);
#pragma omp section
            std::sort(mid, order_.end(), before);
        }
        merged_.resize(n);
        std::merge(order_.begin(), mid, mid, order_.end(), merged_.begin(), before);
        order_.swap(merged_);
    }
    sorted_keys_.resize(n);
    slot_of_.resize(n), sx_.resize(n), sy_.resize(n), sz_.resize(n);
#pragma omp parallel for schedule(static)
    for (std::size_t s = 0; s < n; ++s) {
        const std::uint32_t j = order_[s];
        sorted_keys_[s] = keys_[j];
        slot_of_[j] = static_cast<std::uint32_t>(s);
        sx_[s] = x[j], sy_[s] = y[j], sz_[s] = z[j];
    }

    cell_start_.clear();
    cell_of_.resize(n);
    for (std::size_t s = 0; s < n; ++s) {
        if (s == 0 || sorted_keys_[s] != sorted_keys_[s - 1])
            cell_start_.push_back(static_cast<std::uint32_t>(s));
        cell_of_[order_[s]] = static_cast<std::uint32_t>(cell_start_.size() - 1);
    }
    cell_start_.push_back(static_cast<std::uint32_t>(n));

    const std::size_t nc = cell_start_.size() - 1;
    columns_.resize(9 * nc);
    // The slots of the x-cells ix - 1, ix, ix + 1 of row (y, z): from the counting sort's box counts (the
    // slots before a cell are its prefix count), or by binary searches over the sorted keys; the same slots.
    const auto first = sorted_keys_.begin(), last = sorted_keys_.end();
    const auto slot = [&](auto it) { return static_cast<std::uint32_t>(it - first); };
    const auto column = [&](std::int64_t ix, std::int64_t y, std::int64_t z) -> Column {
        if (!box.end.empty())
            return {box.first_at(ix - 1, y, z), box.first_at(ix, y, z), box.first_at(ix + 1, y, z),
                    box.first_at(ix + 2, y, z)};
        const auto lo = std::lower_bound(first, last, key(ix - 1, y, z));
        const auto hi = std::upper_bound(lo, last, key(ix + 1, y, z));
        const auto mid_lo = std::lower_bound(lo, hi, key(ix, y, z));
        const auto mid_hi = std::lower_bound(mid_lo, hi, key(ix + 1, y, z));
        return {slot(lo), slot(mid_lo), slot(mid_hi), slot(hi)};
    };
#pragma omp parallel for schedule(static)
    for (std::size_t c = 0; c < nc; ++c) {
        const auto [ix, iy, iz] = coords(sorted_keys_[cell_start_[c]]);
        int k = 0;
        for (int dz = -1; dz <= 1; ++dz)
            for (int dy = -1; dy <= 1; ++dy, ++k) columns_[9 * c + k] = column(ix, iy + dy, iz + dz);
    }
}

std::uint32_t CellGrid::reach_ranges(std::uint32_t i, double r2max, Range near[9]) const {
    const std::uint32_t si = slot_of_[i];
    const Column* col = columns_.data() + 9 * cell_of_[i];
    // Point i's distances to the faces of its cell, in cells, squared: to the lower face (gap2[a][0]) and
    // to the upper (gap2[a][2]). The keys binned it by floor(x / cell); a point clamped into the grid's
    // range lies outside its cell's box and gets no gap on that axis, so its cells there are all scanned.
    const std::array<std::int64_t, 3> ic = coords(keys_[i]);
    const double xs[3] = {sx_[si], sy_[si], sz_[si]};
    double gap2[3][3];  // [axis][offset + 1]: the squared gap to the cells at offset -1, 0, +1
    for (int a = 0; a < 3; ++a) {
        const double u = xs[a] * inv_cell_ - static_cast<double>(ic[a]);
        // A margin of 1e-6 cells on each gap covers the rounding of the binning (~1e-16 |x| / cell).
        const bool inside = u >= 0.0 && u <= 1.0;
        const double below = inside ? std::max(u - 1e-6, 0.0) : 0.0;
        const double above = inside ? std::max(1.0 - u - 1e-6, 0.0) : 0.0;
        gap2[a][0] = below * below, gap2[a][1] = 0.0, gap2[a][2] = above * above;
    }
    // A cell is cut where the squared gap, in m^2, is at r2max or beyond, with a relative margin far above
    // the rounding of the distance test (d2 < r2max keeps a point). An infinite r2max cuts nothing (and a NaN
    // one, which keeps no point, cuts all).
    const double limit = r2max * (1.0 + 1e-9) * (inv_cell_ * inv_cell_);
    int n = 0;
    for (int dz = 0; dz < 3; ++dz)
        for (int dy = 0; dy < 3; ++dy, ++n) {
            const Column& c = col[n];
            const double yz = gap2[1][dy] + gap2[2][dz];
            if (!(yz < limit)) {
                near[n] = {c.lo, c.lo};
                continue;
            }
            near[n] = {yz + gap2[0][0] < limit ? c.lo : c.mid_lo, yz + gap2[0][2] < limit ? c.hi : c.mid_hi};
        }
    return si;
}

bool CellGrid::count_sort(BoxCounts& box) {
    // While the points are compact (the body before it breaks up, when the lists are rebuilt most), a
    // counting sort over the box of their cells: the box's cells numbered in key order (x fastest) and the
    // points placed in index order, so it gives the (key, index) order of the sort, in O(n + cells).
    const std::size_t n = keys_.size();
    if (n == 0) return false;
    std::uint64_t lo[3] = {kAxisMask, kAxisMask, kAxisMask}, hi[3] = {0, 0, 0};
    for (const std::uint64_t k : keys_) {
        const std::uint64_t c[3] = {k & kAxisMask, (k >> 21) & kAxisMask, k >> 42};
        for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], c[a]), hi[a] = std::max(hi[a], c[a]);
    }
    const std::uint64_t nx = hi[0] - lo[0] + 1, ny = hi[1] - lo[1] + 1, nz = hi[2] - lo[2] + 1;
    if (static_cast<double>(nx) * static_cast<double>(ny) * static_cast<double>(nz) >
        4.0 * static_cast<double>(n) + 4096.0)
        return false;  // spread out: the sort's n log n is less than the box
    const auto cell = [&](std::uint64_t k) {
        return (((k >> 42) - lo[2]) * ny + (((k >> 21) & kAxisMask) - lo[1])) * nx +
               ((k & kAxisMask) - lo[0]);
    };
    // A temporary of the build, unlike the sort's merge buffer: kept, it would hold up to 16 B a particle
    // between builds. After the placement start[b] is the end of box cell b (the start of b + 1).
    std::vector<std::uint32_t>& start = box.end;
    start.assign(nx * ny * nz + 1, 0);
    for (const std::uint64_t k : keys_) ++start[cell(k) + 1];
    std::partial_sum(start.begin(), start.end(), start.begin());
    for (std::size_t i = 0; i < n; ++i) order_[start[cell(keys_[i])]++] = static_cast<std::uint32_t>(i);
    box.lo = {static_cast<std::int64_t>(lo[0]) - kOffset, static_cast<std::int64_t>(lo[1]) - kOffset,
              static_cast<std::int64_t>(lo[2]) - kOffset};
    box.dim = {static_cast<std::int64_t>(nx), static_cast<std::int64_t>(ny), static_cast<std::int64_t>(nz)};
    return true;
}

std::uint32_t CellGrid::append_within(std::uint32_t i, double r2max, std::uint32_t* out, Isa isa) const {
#if FRAGSPH_ISA_LEVELS
    if (isa == Isa::V4) return append_within_v4(i, r2max, out);
    if (isa == Isa::V3) return append_within_v3(i, r2max, out);
#endif
    (void)isa;
    return append_within(i, r2max, out);
}

std::size_t CellGrid::heap_bytes() const {
    return fragsph::heap_bytes(keys_, order_, merged_, sorted_keys_, cell_start_, cell_of_, slot_of_, sx_,
                               sy_, sz_, columns_);
}

}  // namespace fragsph
