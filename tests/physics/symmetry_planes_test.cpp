/** @file
 *  @brief Mirror planes: the body's side, the reflection of a real that crossed a plane (values worked by
 *  hand: r_a -> 2 p - r_a, vector a components negated, tensor (a, b) components times s_a s_b), and the
 *  contact release reading the normal stress of the plane's own axis; the central step's twin records after
 *  a reflection (the pass on the last pairs as if the reals had not been reflected, to the bit). */
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "core/body.hpp"
#include "core/cell_grid.hpp"
#include "core/neighbor_list.hpp"
#include "physics/constitutive.hpp"
#include "physics/sph_passes.hpp"
#include "physics/symmetry_planes.hpp"
#include "solver/initial_state.hpp"
#include "support/deck_run.hpp"

using namespace fragsph;

namespace {
/// Two reals: one at (0.5, 0.2, 0.3) mm inside the box x > 0, y < 0.6 mm, and one given.
Particles two(const Vec3& second) {
    Particles P = make_particles({Vec3(0.5e-3, 0.2e-3, 0.3e-3), second}, 1e-4, 2700.0, Vec3(-10.0, 3.0, 4.0));
    P.acc.resize(2), P.dS.resize(2);
    for (std::size_t i = 0; i < 2; ++i) {
        P.acc.set(i, Vec3(1.0, 2.0, 3.0));
        P.S.set(i, Sym6{1, 2, -3, 4, 5, 6});  // xx, yy, zz, xy, xz, yz
        P.dS.set(i, Sym6{7, 8, -15, 9, 10, 11});
        P.L.set(i, (Mat3() << 1, 2, 3, 4, 5, 6, 7, 8, 9).finished());
    }
    return P;
}
const std::vector<SymmetryPlane> kPlanes = {{0, 0.0, false}, {1, 0.6e-3, false}};
}  // namespace

TEST(SymmetryPlanes, BodySideIsTheSideOfTheCentroid) {
    const Particles P = two(Vec3(0.1e-3, 0.5e-3, 0.0));
    EXPECT_EQ(body_sides(P, kPlanes), (std::vector<int>{1, -1}));
}

TEST(SymmetryPlanes, ACrossedRealIsReplacedByItsTwin) {
    Particles P = two(Vec3(-0.05e-3, 0.5e-3, 0.1e-3));  // 0.05 mm beyond x = 0
    const Particles before = P;
    EXPECT_EQ(reflect_crossed(P, kPlanes, {1, -1}), 1u);
    // The first real is untouched.
    EXPECT_EQ(P.r.get(0), before.r.get(0));
    EXPECT_EQ(P.v.get(0), before.v.get(0));
    EXPECT_EQ(P.S.get(0), before.S.get(0));
    // The second: x mirrored, x components of the vectors negated, xy and xz of the tensors negated.
    EXPECT_DOUBLE_EQ(P.r.x[1], 0.05e-3);
    EXPECT_EQ(P.r.y[1], 0.5e-3);
    EXPECT_EQ(P.v.get(1), Vec3(10.0, 3.0, 4.0));
    EXPECT_EQ(P.acc.get(1), Vec3(-1.0, 2.0, 3.0));
    EXPECT_EQ(P.S.get(1), (Sym6{1, 2, -3, -4, -5, 6}));
    EXPECT_EQ(P.dS.get(1), (Sym6{7, 8, -15, -9, -10, 11}));
    EXPECT_EQ(P.L.get(1), (Mat3() << 1, -2, -3, -4, 5, 6, -7, 8, 9).finished());
    // Scalars are the twin's own.
    EXPECT_EQ(P.rho[1], before.rho[1]);
    EXPECT_EQ(P.mass[1], before.mass[1]);
}

TEST(SymmetryPlanes, ACornerCrossingIsReflectedAcrossBothPlanes) {
    Particles P = two(Vec3(-0.02e-3, 0.65e-3, 0.1e-3));  // beyond x = 0 and beyond y = 0.6 mm
    EXPECT_EQ(reflect_crossed(P, kPlanes, {1, -1}), 2u);
    EXPECT_DOUBLE_EQ(P.r.x[1], 0.02e-3);
    EXPECT_DOUBLE_EQ(P.r.y[1], 0.55e-3);
    EXPECT_EQ(P.v.get(1), Vec3(10.0, -3.0, 4.0));
    // xy flips twice (s_x s_y = +1 after both), xz and yz once each.
    EXPECT_EQ(P.S.get(1), (Sym6{1, 2, -3, 4, -5, -6}));
    EXPECT_EQ(reflect_crossed(P, kPlanes, {1, -1}), 0u);  // now on the body's side of both
}

TEST(SymmetryPlanes, APlaneWithoutASideReflectsNothing) {
    Particles P = two(Vec3(-0.5e-3, 0.2e-3, 0.3e-3));  // centroid on x = 0
    EXPECT_EQ(body_sides(P, {kPlanes[0]})[0], 0);
    EXPECT_EQ(reflect_crossed(P, {kPlanes[0]}, {0}), 0u);
}

// The release test reads S_nn of the plane's axis: on a y plane, S_yy - p (index 1 of xx, yy, zz, xy, ...),
// not a shear component.
TEST(SymmetryPlanes, ContactReleaseReadsTheNormalStressOfItsAxis) {
    Particles P = two(Vec3(0.1e-3, 0.59e-3, 0.1e-3));  // 0.01 mm from y = 0.6 mm
    P.released.assign(2, 0);
    P.p.assign(2, 1.0);
    P.S.set(1, Sym6{0.0, -5.0, 5.0, 50.0, 50.0, 50.0});  // compressive in y, tensile shear
    const std::vector<SymmetryPlane> y_contact = {{1, 0.6e-3, true}};
    update_plane_contact(P, y_contact, 0.05e-3, 1e-4);
    EXPECT_EQ(P.released[1], 0);
    P.S.set(1, Sym6{-50.0, 5.0, -50.0, -50.0, -50.0, -50.0});  // tensile in y only: S_yy - p = 4 > 0
    update_plane_contact(P, y_contact, 0.05e-3, 1e-4);
    EXPECT_EQ(P.released[1], 1);
    EXPECT_EQ(P.released[0], 0);  // beyond the reach
}

// The central step reads the last pass 2's records after the step's reflections (Propagator::step_central):
// a real moved back across a plane is its twin at the mirror of its record's place. With each record of the
// reflected reals' families given its twin's velocity (record_twins), the pass on the last pairs must give
// every other real the L it had without the reflections, and each reflected real that L mirrored, to the
// bit (the reflection and the mirroring only change signs). Reals near the corner of two planes cross both.
// Without the twins the same comparison must fail (the test can fail).
TEST(SymmetryPlanes, TwinRecordsGiveThePassOnTheLastPairsAsIfNotReflected) {
    for (const bool corrected : {true, false}) {
        const double a = 1e-3;
        Particles P = make_particles(make_slab(6e-3, 6e-3, 4e-3, a), a, 2700.0, Vec3::Zero());
        std::mt19937_64 rng(5);
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        for (std::size_t i = 0; i < P.n_real; ++i) {
            P.r.set(i, P.r.get(i) + 0.15 * a * Vec3(u(rng), u(rng), u(rng)));
            P.v.set(i, Vec3(300.0 * u(rng), 50.0 * u(rng), 50.0 * u(rng)));
        }
        double lo[2] = {P.r.x[0], P.r.y[0]};
        for (std::size_t i = 0; i < P.n_real; ++i)
            lo[0] = std::min(lo[0], P.r.x[i]), lo[1] = std::min(lo[1], P.r.y[i]);
        const std::vector<SymmetryPlane> planes = {{0, lo[0] - 0.3 * a, false}, {1, lo[1] - 0.3 * a, false}};
        SphParams sp = test::default_sph(Kernel{KernelKind::CubicSpline, 1.2 * a});
        sp.corrected = corrected;
        const double reach = 1.1 * sp.kernel.support();
        build_ghosts(P, planes, reach);
        CellGrid g;
        g.build(P.r.x, P.r.y, P.r.z, reach);
        NeighborList nl;
        nl.build(P, g, reach);
        PassWorkspace ws;
        gradient_pass(P, nl, sp, ws);
        for (std::size_t i = 0; i < P.n_real; ++i)
            put_stress(ws.records, i, Mat3::Identity() * -1e8), P.cs[i] = 5e3;
        sync_ghosts(P, ws.records);
        Field mu;
        force_pass(P, sp, ws, mu);
        PassWorkspace ws2 = ws;
        MatField ref, L;
        ref.resize(P.n_real), L.resize(P.n_real);
        gradient_on_last_pairs(P, sp, ws, ref);

        // Move the reals within 0.8 a of a plane to the mirror of their place across it, as a step would
        // have carried them over; reflect_crossed brings each back as its twin.
        const std::vector<int> sides = body_sides(P, planes);
        Particles Q = P;
        for (std::size_t q = 0; q < planes.size(); ++q) {
            Field& x = Q.r.axis(planes[q].axis);
            for (std::size_t i = 0; i < Q.n_real; ++i)
                if (x[i] - planes[q].position < 0.8 * a) x[i] = 2.0 * planes[q].position - x[i];
        }
        std::vector<std::pair<std::uint32_t, unsigned>> crossed;
        reflect_crossed(Q, planes, sides, &crossed);
        update_ghosts(Q);
        const auto corners =
            std::count_if(crossed.begin(), crossed.end(), [](const auto& c) { return c.second == 3u; });
        ASSERT_GT(crossed.size(), 10u);
        ASSERT_GT(corners, 0);
        std::vector<std::pair<std::uint32_t, std::uint32_t>> twins;
        ASSERT_TRUE(record_twins(Q, crossed, twins));
        for (const auto& [i, bits] : crossed) mirror_tensor(Q.corr, i, bits);
        gradient_on_last_pairs(Q, sp, ws2, L, twins);
        for (const auto& [i, bits] : crossed) mirror_tensor(Q.corr, i, bits), mirror_tensor(L, i, bits);
        auto differing = [&](const MatField& X) {
            std::size_t differ = 0;
            for (std::size_t i = 0; i < P.n_real; ++i) {
                Mat3 expect = ref.get(i);
                const auto it =
                    std::lower_bound(crossed.begin(), crossed.end(), static_cast<std::uint32_t>(i),
                                     [](const auto& e, std::uint32_t k) { return e.first < k; });
                if (it != crossed.end() && it->first == i)
                    for (int c = 0; c < 9; ++c) expect(c / 3, c % 3) *= mirror_sign(it->second, c / 3, c % 3);
                differ += X.get(i) == expect ? 0 : 1;
            }
            return differ;
        };
        EXPECT_EQ(differing(L), 0u) << (corrected ? "corrected" : "plain") << ", " << crossed.size()
                                    << " reflected (" << corners << " at the corner)";
        MatField without;
        without.resize(P.n_real);
        for (const auto& [i, bits] : crossed) mirror_tensor(Q.corr, i, bits);
        gradient_on_last_pairs(Q, sp, ws2, without);
        for (const auto& [i, bits] : crossed) mirror_tensor(Q.corr, i, bits), mirror_tensor(without, i, bits);
        EXPECT_GT(differing(without), crossed.size());
    }
}
