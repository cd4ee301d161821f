/** @file
 *  @brief Neighbour-list construction: a parallel count pass, a prefix sum, a parallel fill pass. */
#include "core/neighbor_list.hpp"

namespace fragsph {

void NeighborList::build(const Particles& P, const CellGrid& grid, double radius) {
    const std::size_t n = P.n_real;
    const double r2max = radius * radius;
    const double* x = P.r.x.data();
    const double* y = P.r.y.data();
    const double* z = P.r.z.data();
    offset.resize(n + 1);
    offset[0] = 0;

    auto visit = [&](std::uint32_t i, auto&& emit) {
        grid.for_each_candidate(i, [&](std::uint32_t j) {
            if (j == i) return;
            const double dx = x[i] - x[j], dy = y[i] - y[j], dz = z[i] - z[j];
            if (dx * dx + dy * dy + dz * dz < r2max) emit(j);
        });
    };

#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
        std::uint32_t c = 0;
        visit(static_cast<std::uint32_t>(i), [&](std::uint32_t) { ++c; });
        offset[i + 1] = c;
    }
    for (std::size_t i = 0; i < n; ++i) offset[i + 1] += offset[i];
    index.resize(offset[n]);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
        std::uint32_t s = offset[i];
        visit(static_cast<std::uint32_t>(i), [&](std::uint32_t j) { index[s++] = j; });
    }
}

double NeighborList::mean_count() const {
    const std::size_t n = offset.empty() ? 0 : offset.size() - 1;
    return n == 0 ? 0.0 : static_cast<double>(offset[n]) / static_cast<double>(n);
}

}  // namespace fragsph
