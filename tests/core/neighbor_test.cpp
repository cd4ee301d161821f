/** @file
 *  @brief Cell list and neighbour lists against brute force. */
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "core/cell_grid.hpp"
#include "core/neighbor_list.hpp"

using namespace fragsph;

TEST(NeighborList, MatchesBruteForceIncludingFarParticles) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Particles P;
    const std::size_t n = 800;
    P.resize(n);
    P.n_real = 600;  // the rest act as ghosts
    for (std::size_t i = 0; i < n; ++i) P.r.set(i, Vec3(u(rng), u(rng), u(rng)));
    P.r.set(5, Vec3(1e3, -2e3, 5e2));  // a particle far away must not break the grid
    const double radius = 0.25;
    CellGrid g;
    g.build(P.r.x, P.r.y, P.r.z, radius);
    NeighborList nl;
    nl.build(P, g, radius);
    for (std::size_t i = 0; i < P.n_real; ++i) {
        std::vector<std::uint32_t> expect,
            got(nl.index.begin() + nl.offset[i], nl.index.begin() + nl.offset[i + 1]);
        for (std::size_t j = 0; j < n; ++j)
            if (j != i && (P.r.get(i) - P.r.get(j)).norm() < radius)
                expect.push_back(static_cast<std::uint32_t>(j));
        std::sort(got.begin(), got.end());
        ASSERT_EQ(got, expect) << "particle " << i;
    }
}
