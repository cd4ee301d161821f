/** @file
 *  @brief The neighbour-list guard: never claims valid lists that miss a pair within the support
 *  (checked against brute force over random motions, with a symmetry plane), and keeps the lists under
 *  motions that cannot invalidate them (a rigid translation far beyond the skin). */
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "core/cell_grid.hpp"
#include "core/neighbor_list.hpp"
#include "physics/symmetry_planes.hpp"
#include "solver/list_guard.hpp"

using namespace fragsph;

namespace {
constexpr double kSupport = 0.2, kReach = 0.22;

Particles cloud(std::size_t n, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    Particles P;
    P.resize(n);
    P.n_real = n;
    for (std::size_t i = 0; i < n; ++i) P.r.set(i, Vec3(u(rng), u(rng), 0.01 + u(rng)));
    return P;
}

struct Built {
    CellGrid grid;
    NeighborList nl;
    ListGuard guard;
};

void build(Particles& P, const std::vector<SymmetryPlane>& planes, Built& b) {
    build_ghosts(P, planes, kReach);
    b.grid.build(P.r.x, P.r.y, P.r.z, kReach);
    b.nl.build(P, b.grid, kReach);
    b.guard.reset(P, planes, kReach);
}

/// Number of real-real and real-ghost pairs within the support that the lists miss, counting also the
/// ghosts a fresh build within `support` + `beyond` would create (beyond: the depth of the deepest real past
/// a plane, whose support reaches that far into the image). With `own_h` a pair's support is h_i + h_j (a
/// ghost has its source's h), else `support`.
std::size_t missed_pairs(const Particles& P, const std::vector<SymmetryPlane>& planes, const NeighborList& nl,
                         double support = kSupport, bool own_h = false, double beyond = 0.0) {
    Particles fresh = P;
    fresh.resize(fresh.n_real);
    build_ghosts(fresh, planes, support + beyond);
    auto h_of = [&](std::size_t p) {
        return p < fresh.n_real ? P.h[p] : P.h[fresh.ghost_src[p - fresh.n_real]];
    };
    std::size_t missed = 0;
    for (std::size_t i = 0; i < P.n_real; ++i) {
        auto listed = [&](const Vec3& r) {
            for (std::uint32_t s = nl.offset[i]; s < nl.offset[i + 1]; ++s)
                if ((P.r.get(nl.index[s]) - r).norm() < 1e-12) return true;
            return false;
        };
        for (std::size_t j = 0; j < fresh.size(); ++j) {
            const double need = own_h ? h_of(i) + h_of(j) : support;
            if (j != i && (fresh.r.get(i) - fresh.r.get(j)).norm() < need && !listed(fresh.r.get(j)))
                ++missed;
        }
    }
    return missed;
}
}  // namespace

namespace {
/// 60 random deformations of a 700-particle cloud over a plane; with `far`, every seventh particle is moved
/// 500 units away first (a far fragment), so the guard indexes its cells by hash instead of a dense box;
/// with `cross`, particles may cross the plane (to 0.75 of the skin), as they do between the list builds
/// that reflect them, and the guard is given the depth of the deepest.
void check_never_misses(bool far, bool cross = false) {
    const std::vector<SymmetryPlane> planes{{2, 0.0}};
    std::mt19937_64 rng(11);
    std::normal_distribution<double> g(0.0, 1.0);
    int kept = 0, stale = 0, crossed = 0;
    for (int trial = 0; trial < 60; ++trial) {
        Particles P = cloud(700, 100 + trial);
        if (far)
            for (std::size_t i = 0; i < P.n_real; i += 7) P.r.x[i] += 500.0;
        Built b;
        build(P, planes, b);
        // A smooth shear and compression toward the plane plus per-particle noise, growing with the trial.
        const double amp = 0.004 * (trial % 20 + 1);
        const double shear = g(rng), squeeze = std::abs(g(rng)), noise = 0.2 * std::abs(g(rng));
        for (std::size_t i = 0; i < P.n_real; ++i) {
            Vec3 r = P.r.get(i);
            r.x() += amp * (shear * r.z() + noise * g(rng));
            r.y() += amp * noise * g(rng);
            r.z() -= amp * (squeeze * r.z() + noise * g(rng));
            r.z() = std::max(r.z(), cross ? -0.75 * (kReach - kSupport) : 1e-3);
            P.r.set(i, r);
        }
        update_ghosts(P);
        const double beyond = crossing_depth(P, planes, {1});
        crossed += beyond > 0.0;
        if (b.guard.stale(P, planes, kSupport, beyond)) {
            ++stale;
        } else {
            ++kept;
            EXPECT_EQ(missed_pairs(P, planes, b.nl, kSupport, false, beyond), 0u) << "trial " << trial;
        }
    }
    if (cross) {
        EXPECT_GT(crossed, 10);
    }
    // Both outcomes occur, so the brute-force check above is exercised and the guard is not trivial.
    EXPECT_GT(kept, 5);
    EXPECT_GT(stale, 5);
}
}  // namespace

TEST(ListGuard, NeverKeepsListsThatMissAPair) {
    check_never_misses(false);
}

// The same with a far fragment: the cells' box is then too large for the dense index.
TEST(ListGuard, NeverKeepsListsThatMissAPairWithAFarFragment) {
    check_never_misses(true);
}

// The same with particles past the plane: each stands for its twin until the next build reflects it.
TEST(ListGuard, NeverKeepsListsThatMissAPairWithCrossedParticles) {
    check_never_misses(false, true);
}

TEST(ListGuard, RigidTranslationKeepsTheLists) {
    Particles P = cloud(500, 3);
    Built b;
    build(P, {}, b);
    for (std::size_t i = 0; i < P.n_real; ++i) P.r.set(i, P.r.get(i) + Vec3(3.0, -2.0, 5.0));  // 100 x skin
    EXPECT_FALSE(b.guard.stale(P, {}, kSupport));
}

TEST(ListGuard, ParticleNearingAPlaneWithoutAGhostIsStale) {
    const std::vector<SymmetryPlane> planes{{2, 0.0}};
    Particles P = cloud(300, 5);
    for (std::size_t i = 0; i < P.n_real; ++i) P.r.z[i] += 0.5;  // all farther than the reach
    Built b;
    build(P, planes, b);
    ASSERT_EQ(P.n_ghost(), 0u);
    EXPECT_FALSE(b.guard.stale(P, planes, kSupport));
    P.r.z[7] = 0.15;  // one particle now within the support of the plane: it needs a ghost
    EXPECT_TRUE(b.guard.stale(P, planes, kSupport));
}

// A particle past the plane by d reaches d further into the image, so a particle within support + d of the
// plane needs a ghost, one beyond the support no less.
TEST(ListGuard, ParticleNearingAPlaneWithoutAGhostIsStaleAsFarAsACrossedOneReaches) {
    const std::vector<SymmetryPlane> planes{{2, 0.0}};
    Particles P = cloud(300, 5);
    for (std::size_t i = 0; i < P.n_real; ++i) P.r.z[i] += 0.5;
    P.r.z[7] = kReach + 0.005;  // just beyond the reach at the build: no ghost
    Built b;
    build(P, planes, b);
    ASSERT_EQ(P.n_ghost(), 0u);
    P.r.z[7] = kSupport + 0.015;  // moved 0.01: beyond the support, within it of the image of a crossed one
    EXPECT_FALSE(b.guard.stale(P, planes, kSupport));
    EXPECT_FALSE(b.guard.stale(P, planes, kSupport, 0.01));
    EXPECT_TRUE(b.guard.stale(P, planes, kSupport, 0.02));
}

// Two particles in neighbouring cells, 0.23 apart at the build (beyond the reach, so not listed), then
// 0.19 apart (within the support): stale, whether the cells are indexed densely or, with a third particle
// 5000 units away (a box of 5.7e5 cells), by hash. Only the neighbouring-cell bound sees this; the bound for
// farther cells alone (2 reach - box of the mean displacements = 0.40 >= support) would keep the lists.
TEST(ListGuard, PairClosingAcrossNeighbouringCellsIsStale) {
    for (const bool far : {false, true}) {
        Particles P;
        P.resize(far ? 3 : 2);
        P.n_real = P.size();
        P.r.set(0, Vec3(0.01, 0.5, 0.5));
        P.r.set(1, Vec3(0.24, 0.5, 0.5));
        if (far) P.r.set(2, Vec3(5000.0, 0.5, 0.5));
        Built b;
        build(P, {}, b);
        ASSERT_EQ(b.nl.offset[1] - b.nl.offset[0], 0u) << far;  // not listed
        EXPECT_FALSE(b.guard.stale(P, {}, kSupport)) << far;
        P.r.x[1] = 0.20;
        EXPECT_TRUE(b.guard.stale(P, {}, kSupport)) << far;
    }
}

namespace {
/// The list radii of one global rule, (1 + skin)(h_i + max h): the local radii's reference.
std::vector<double> radii_to_the_largest_h(const Particles& P, double skin) {
    const double hmax = *std::max_element(P.h.begin(), P.h.begin() + static_cast<std::ptrdiff_t>(P.n_real));
    std::vector<double> own(P.n_real);
    for (std::size_t i = 0; i < P.n_real; ++i) own[i] = (1.0 + skin) * (P.h[i] + hmax);
    return own;
}
}  // namespace

// Variable h: lists to each real's own radius (h_i + H)(1 + skin), H the largest h within two cells
// (ListGuard::local_radii, as the propagator builds them), then random motions and growing h. Whenever the
// guard keeps the lists, no pair within h_i + h_j is missing; and the own radii list fewer pairs than the
// radii to the largest h, which list fewer than the common reach.
TEST(ListGuard, OwnRadiiNeverMissAPairWithinTheirSupport) {
    const std::vector<SymmetryPlane> planes{{2, 0.0}};
    constexpr double skin = 0.1;
    std::mt19937_64 rng(17);
    std::normal_distribution<double> g(0.0, 1.0);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int kept = 0, stale = 0, shorter = 0;
    for (int trial = 0; trial < 60; ++trial) {
        Particles P = cloud(700, 300 + trial);
        P.h.assign(P.size(), 0.0);
        for (std::size_t i = 0; i < P.n_real; ++i) P.h[i] = 0.06 + 0.05 * u(rng) * u(rng);  // a few large
        const double hmax = *std::max_element(P.h.begin(), P.h.end()), reach = (1.0 + skin) * 2.0 * hmax;
        build_ghosts(P, planes, reach);
        Built b;
        b.grid.build(P.r.x, P.r.y, P.r.z, reach);
        b.guard.reset(P, planes, reach);
        const std::vector<double> own = b.guard.local_radii(P, skin);
        b.nl.build(P, b.grid, own);
        b.guard.use_radii(own);
        NeighborList to_max_h, common;
        to_max_h.build(P, b.grid, radii_to_the_largest_h(P, skin));
        common.build(P, b.grid, reach);
        EXPECT_LE(b.nl.index.size(), to_max_h.index.size());
        shorter += b.nl.index.size() < to_max_h.index.size() ? 1 : 0;
        EXPECT_LT(to_max_h.index.size(), common.index.size());
        for (std::size_t i = 0; i < P.n_real; ++i) ASSERT_GE(own[i], (1.0 + skin) * 2.0 * P.h[i]) << i;
        const double amp = 0.0004 * (trial % 20 + 1), grow = 0.004 * (trial % 10);
        for (std::size_t i = 0; i < P.n_real; ++i) {
            Vec3 r = P.r.get(i);
            r += amp * Vec3(g(rng), g(rng), g(rng));
            r.z() = std::max(r.z(), 1e-3);
            P.r.set(i, r);
            P.h[i] *= 1.0 + grow * u(rng);
        }
        update_ghosts(P);
        const double hmax_now = *std::max_element(P.h.begin(), P.h.begin() + P.n_real);
        if (b.guard.stale(P, planes, 2.0 * hmax_now)) {
            ++stale;
        } else {
            ++kept;
            EXPECT_EQ(missed_pairs(P, planes, b.nl, 2.0 * hmax_now, true), 0u) << "trial " << trial;
        }
    }
    EXPECT_GT(kept, 5);
    EXPECT_GT(stale, 5);
    EXPECT_GT(shorter, 30);  // the local radii are shorter than those to the largest h in most clouds
}

// Own radii: a small particle (h 0.06, R = 1.1 (0.06 + 0.11) = 0.187) and a large one (h 0.11), 0.19
// apart at the build, so only the large one lists the pair. Closing by 0.021 brings them within
// h_i + h_j = 0.17: stale, although the common reach's bound (0.242 - 0.22 = 0.022 of room) would keep them.
TEST(ListGuard, OwnRadiusPairClosingWithinTheSupportIsStale) {
    Particles P;
    P.resize(2);
    P.n_real = 2;
    P.r.set(0, Vec3(0.01, 0.1, 0.1));
    P.r.set(1, Vec3(0.20, 0.1, 0.1));
    P.h = {0.06, 0.11};
    const double reach = 1.1 * 0.22;
    const std::vector<double> own{1.1 * (0.06 + 0.11), reach};
    Built b;
    b.grid.build(P.r.x, P.r.y, P.r.z, reach);
    b.nl.build(P, b.grid, own);
    b.guard.reset(P, {}, reach);
    b.guard.use_radii(own);
    ASSERT_EQ(b.nl.count(0), 0u);
    ASSERT_EQ(b.nl.count(1), 1u);
    EXPECT_FALSE(b.guard.stale(P, {}, 0.22));
    P.r.x[1] = 0.179;  // 0.169 apart
    EXPECT_TRUE(b.guard.stale(P, {}, 0.22));
    ListGuard common;  // the same motion against lists to the common reach: still valid
    P.r.x[1] = 0.20;
    common.reset(P, {}, reach);
    P.r.x[1] = 0.179;
    EXPECT_FALSE(common.stale(P, {}, 0.22));
}

// Local radii: one large h (0.11, at x = 0.01) among h = 0.06 on a line, 0.05 apart, in cells of the
// reach 1.1 * 0.22. Within two cells of it a real lists to (h + 0.11)(1.1); beyond, to (h + 0.06)(1.1):
// the grown h lengthens only the lists near it.
TEST(ListGuard, LocalRadiiFollowTheLargestHNearby) {
    Particles P;
    P.resize(40);
    P.n_real = 40;
    P.h.assign(40, 0.06);
    for (std::size_t i = 0; i < 40; ++i) P.r.set(i, Vec3(0.01 + 0.05 * static_cast<double>(i), 0.1, 0.1));
    P.h[0] = 0.11;
    const double reach = 1.1 * 0.22;
    ListGuard guard;
    guard.reset(P, {}, reach);
    const std::vector<double> own = guard.local_radii(P, 0.1);
    EXPECT_DOUBLE_EQ(own[0], reach);
    EXPECT_DOUBLE_EQ(own[1], 1.1 * (0.06 + 0.11));   // the same cell
    EXPECT_DOUBLE_EQ(own[14], 1.1 * (0.06 + 0.11));  // x = 0.71: cell 2, two cells away
    EXPECT_DOUBLE_EQ(own[15], 1.1 * (0.06 + 0.06));  // x = 0.76: cell 3
    EXPECT_DOUBLE_EQ(own[39], 1.1 * (0.06 + 0.06));
    guard.use_radii(own);
    EXPECT_FALSE(guard.stale(P, {}, 0.22));
    // h grows in cell 2: its neighbours in cell 3 list to 0.132 and keep a margin of 0.132 - 0.06 = 0.072
    // for the h of the other end, so 0.07 keeps the lists and 0.075 does not.
    P.h[14] = 0.07;
    EXPECT_FALSE(guard.stale(P, {}, 0.22));
    P.h[14] = 0.075;
    EXPECT_TRUE(guard.stale(P, {}, 0.22));
    // Far from the large h the same growth is judged against the same small radii: stale too.
    P.h[14] = 0.06, P.h[30] = 0.075;
    EXPECT_TRUE(guard.stale(P, {}, 0.22));
}
