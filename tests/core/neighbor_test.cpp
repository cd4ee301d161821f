/** @file
 *  @brief Cell list and neighbour lists against brute force. */
#include <gtest/gtest.h>

#include <omp.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <random>

#include "core/cell_grid.hpp"
#include "core/neighbor_list.hpp"

using namespace fragsph;

namespace {
/// n points uniform in [-1, 1]^3 drawn from seed, the first n_real of them reals (the rest act as ghosts).
Particles random_cloud(std::size_t n, std::size_t n_real, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Particles P;
    P.resize(n);
    P.n_real = n_real;
    for (std::size_t i = 0; i < n; ++i) P.r.set(i, Vec3(u(rng), u(rng), u(rng)));
    return P;
}
}  // namespace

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

// The grid sorts in two halves and the build scans in per-thread blocks: the lists (order included) must
// not depend on the thread count, and a rebuild after the points moved must keep nothing of the last one.
TEST(NeighborList, SameListsInTheSameOrderWhateverTheThreadCount) {
    Particles P = random_cloud(1000, 997, 11);  // not a multiple of the thread counts below
    const double radius = 0.3;
    CellGrid g;
    g.build(P.r.x, P.r.y, P.r.z, radius);
    auto build_with = [&](int threads) {
        omp_set_num_threads(threads);
        g.build(P.r.x, P.r.y, P.r.z, radius);  // the grid's sort and loops run on the threads too
        NeighborList nl;
        nl.build(P, g, radius);
        return nl;
    };
    const NeighborList one = build_with(1);
    for (int t : {2, 3, 7}) {
        const NeighborList many = build_with(t);
        EXPECT_EQ(many.offset, one.offset) << t << " threads";
        EXPECT_EQ(many.index, one.index) << t << " threads";
    }
    NeighborList reused = build_with(3);
    for (std::size_t i = 0; i < P.size(); ++i) P.r.set(i, 0.5 * P.r.get(i));  // denser: longer lists
    g.build(P.r.x, P.r.y, P.r.z, radius);
    reused.build(P, g, radius);
    omp_set_num_threads(1);
    NeighborList fresh;
    fresh.build(P, g, radius);
    EXPECT_EQ(reused.offset, fresh.offset);
    EXPECT_EQ(reused.index, fresh.index);
    EXPECT_GT(fresh.mean_count(), one.mean_count());
}

// With several threads each lists its block into a region of `index` sized by its last build, spilling what
// outgrows it, and the blocks are then moved into place, up or down. Rebuilding one list while the blocks
// grow and shrink unevenly (the first third of the points pulled together, then spread, then the last third
// pulled together) must give a fresh serial build's lists every time; and once the regions are learnt,
// the lists on 1 or 3 threads must hold no more than their own entries and the regions' room (a sixteenth
// and 1024 entries a thread), not a copy of the other threads' blocks (`heap_bytes` counts the most entries
// `index` has held).
TEST(NeighborList, ThreadRegionsThatOverflowOrShrinkGiveTheSerialLists) {
    for (const int threads : {1, 3}) {
        Particles P = random_cloud(3000, 2999, 5);
        const double radius = 0.2;
        CellGrid g;
        NeighborList reused;
        const auto check = [&](const char* what) {
            omp_set_num_threads(threads);
            g.build(P.r.x, P.r.y, P.r.z, radius);
            reused.build(P, g, radius);
            omp_set_num_threads(1);
            NeighborList fresh;
            fresh.build(P, g, radius);
            EXPECT_EQ(reused.offset, fresh.offset) << what << ", " << threads << " threads";
            EXPECT_EQ(reused.index, fresh.index) << what << ", " << threads << " threads";
            return fresh.index.size();
        };
        const auto scale = [&](std::size_t from, std::size_t to, double f) {
            for (std::size_t i = from; i < to; ++i) P.r.set(i, f * P.r.get(i));
        };
        check("first build");
        scale(0, 1000, 0.6);  // block 0 outgrows its region: blocks 1 and 2 move up
        check("first block denser");
        scale(0, 1000, 1.0 / 0.6);
        const std::size_t entries = check("first block as before");  // blocks 1 and 2 move down
        scale(2000, 3000, 0.6);
        check("last block denser");
        scale(2000, 3000, 1.0 / 0.6);
        EXPECT_EQ(check("last block as before"), entries);
        omp_set_num_threads(threads);
        NeighborList steady;
        steady.build(P, g, radius), steady.build(P, g, radius);  // the first build learns the regions
        omp_set_num_threads(1);
        const std::size_t t = static_cast<std::size_t>(threads);
        EXPECT_LE(steady.heap_bytes(), 4 * (P.n_real + 1) + 4 * (entries + entries / 16 + t * 1024) + t * 32)
            << threads << " threads";
    }
}

// The AVX-512 scan (eight candidates per test, a compress) must give the scalar scan's lists, order
// included; column ranges of every length exercise its masked last group.
TEST(NeighborList, SameListsInTheSameOrderAtEveryInstructionSetLevel) {
    Particles P = random_cloud(1500, 1400, 13);
    P.r.set(7, Vec3(40.0, 0.0, 0.0));  // alone in its cells: an empty list
    const double radius = 0.27;
    CellGrid g;
    g.build(P.r.x, P.r.y, P.r.z, radius);
    NeighborList ref;
    ref.build(P, g, radius, Isa::Baseline);
    EXPECT_EQ(ref.count(7), 0u);
    EXPECT_GT(ref.mean_count(), 10.0);  // ~15.5 points in a sphere of 0.27 at this density, fewer at faces
    for (Isa isa : supported_isas()) {
        NeighborList nl;
        nl.build(P, g, radius, isa);
        EXPECT_EQ(nl.offset, ref.offset) << isa_name(isa);
        EXPECT_EQ(nl.index, ref.index) << isa_name(isa);
    }
}

// The grid orders a compact cloud by a counting sort over the box of its cells, and reads each cell's
// neighbouring columns from the box's counts; a spread one by a comparison sort, and binary searches for
// the columns. Both give the (cell key, index) order and the same columns: one far particle, added last,
// switches the build to the comparison sort and must leave every other list, order included, as it was
// (the 3000 points' box of 10^3 cells has columns that leave it on every side).
TEST(NeighborList, CountingAndComparisonSortsGiveTheSameLists) {
    std::mt19937_64 rng(23);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const std::size_t n = 3000;
    Particles compact, spread;
    compact.resize(n), spread.resize(n + 1);
    compact.n_real = n, spread.n_real = n + 1;
    for (std::size_t i = 0; i < n; ++i) {
        const Vec3 r(u(rng), u(rng), u(rng));
        compact.r.set(i, r), spread.r.set(i, r);
    }
    spread.r.set(n, Vec3(4e3, -3e3, 5e3));
    const double radius = 0.2;
    CellGrid gc, gs;
    gc.build(compact.r.x, compact.r.y, compact.r.z, radius);
    gs.build(spread.r.x, spread.r.y, spread.r.z, radius);
    NeighborList lc, ls;
    lc.build(compact, gc, radius);
    ls.build(spread, gs, radius);
    ASSERT_EQ(ls.count(n), 0u);
    for (std::size_t i = 0; i < n; ++i)
        ASSERT_TRUE(std::equal(lc.index.begin() + lc.offset[i], lc.index.begin() + lc.offset[i + 1],
                               ls.index.begin() + ls.offset[i], ls.index.begin() + ls.offset[i + 1]))
            << "particle " << i;
}

namespace {
/// The reference order of a list: brute force over all points, kept by the scan's test d2 < r2, ordered by
/// (cell key, index) with the grid's binning floor(x / cell) (z slowest, x fastest).
std::vector<std::uint32_t> brute_force_in_key_order(const Particles& P, std::size_t i, double r2,
                                                    double cell) {
    const double inv = 1.0 / cell;
    const auto cell_of = [&](std::size_t j) {
        return std::array<double, 3>{std::floor(P.r.z[j] * inv), std::floor(P.r.y[j] * inv),
                                     std::floor(P.r.x[j] * inv)};
    };
    std::vector<std::uint32_t> near;
    for (std::size_t j = 0; j < P.size(); ++j) {
        const double dx = P.r.x[i] - P.r.x[j], dy = P.r.y[i] - P.r.y[j], dz = P.r.z[i] - P.r.z[j];
        if (j != i && dx * dx + dy * dy + dz * dz < r2) near.push_back(static_cast<std::uint32_t>(j));
    }
    std::stable_sort(near.begin(), near.end(),
                     [&](std::uint32_t a, std::uint32_t b) { return cell_of(a) < cell_of(b); });
    return near;
}
}  // namespace

// The scan skips the cells whose box lies at the radius or beyond (~6 of the 27 for a radius of one cell,
// more for a smaller one). It must still give every point within the radius, in (cell key, index) order,
// at every level: on a lattice whose points lie on the cells' faces and at exactly the radius from one
// another, with radii of one cell and with each point's own smaller radius.
TEST(NeighborList, SkippedCellsLoseNoNeighbourAndKeepTheOrder) {
    std::mt19937_64 rng(29);
    std::uniform_real_distribution<double> u(-1.0, 1.0), frac(0.2, 1.0);
    Particles P;
    const int side = 9;
    const double cell = 0.25, pitch = 0.125;  // two lattice steps a cell: points on the faces
    for (int a = 0; a < side; ++a)
        for (int b = 0; b < side; ++b)
            for (int c = 0; c < side; ++c) {
                P.resize(P.size() + 1);
                P.r.set(P.size() - 1, Vec3(pitch * a, pitch * b, pitch * c));
            }
    const std::size_t lattice = P.size();
    P.resize(lattice + 700);
    for (std::size_t i = lattice; i < P.size(); ++i) P.r.set(i, Vec3(3.0 + u(rng), u(rng), u(rng)));  // apart
    P.r.set(P.size() - 1, Vec3(3e6, 0.1, -0.2));  // beyond the grid's clamp: scanned in full
    P.n_real = P.size();
    CellGrid g;
    g.build(P.r.x, P.r.y, P.r.z, cell);
    std::vector<double> own(P.size());
    for (double& r : own) r = cell * frac(rng);
    for (Isa isa : supported_isas()) {
        NeighborList common, each;
        common.build(P, g, cell, isa);
        each.build(P, g, own, isa);
        for (std::size_t i = 0; i < P.n_real; ++i) {
            const std::vector<std::uint32_t> got_common(common.index.begin() + common.offset[i],
                                                        common.index.begin() + common.offset[i + 1]),
                got_each(each.index.begin() + each.offset[i], each.index.begin() + each.offset[i + 1]);
            ASSERT_EQ(got_common, brute_force_in_key_order(P, i, cell * cell, cell))
                << isa_name(isa) << " " << i;
            ASSERT_EQ(got_each, brute_force_in_key_order(P, i, own[i] * own[i], cell))
                << isa_name(isa) << " " << i;
        }
    }
    NeighborList ref;
    ref.build(P, g, cell, Isa::Baseline);
    EXPECT_EQ(ref.count(0),
              7u);  // a lattice corner: 3 at one pitch, 3 at sqrt 2, 1 at sqrt 3 (2 pitches = cell excluded)
}
