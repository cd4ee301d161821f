/** @file
 *  @brief Mirror planes: the body's side, the reflection of a real that crossed a plane (values worked by
 *  hand: r_a -> 2 p - r_a, vector a components negated, tensor (a, b) components times s_a s_b), and the
 *  contact release reading the normal stress of the plane's own axis; the depth of the deepest crossing. */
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

// The depth of the deepest real past a plane: 0.02 mm past x = 0 and 0.05 mm past y = 0.6 mm (whose body
// side is below it); none past either, 0.
TEST(SymmetryPlanes, CrossingDepthIsTheDeepestRealPastAPlane) {
    EXPECT_DOUBLE_EQ(crossing_depth(two(Vec3(-0.02e-3, 0.65e-3, 0.1e-3)), kPlanes, {1, -1}), 0.05e-3);
    EXPECT_DOUBLE_EQ(crossing_depth(two(Vec3(-0.02e-3, 0.5e-3, 0.1e-3)), kPlanes, {1, -1}), 0.02e-3);
    EXPECT_EQ(crossing_depth(two(Vec3(0.1e-3, 0.5e-3, 0.1e-3)), kPlanes, {1, -1}), 0.0);
    EXPECT_EQ(crossing_depth(two(Vec3(-0.02e-3, 0.65e-3, 0.1e-3)), kPlanes, {0, 0}), 0.0);  // no sides
}

// The copies a step keeps are mirrored as reflect_crossed mirrors the live fields: vectors by their axes'
// signs, tensors by s_a s_b; a field that does not hold the real is left alone.
TEST(SymmetryPlanes, MirrorHelpersMatchTheReflection) {
    Particles P = two(Vec3(-0.02e-3, 0.65e-3, 0.1e-3));
    VecField v = P.v, acc = P.acc;
    SymField S = P.S;
    MatField L = P.L, empty;
    reflect_crossed(P, kPlanes, {1, -1});
    mirror_vector(v, 1, 3u), mirror_vector(acc, 1, 3u), mirror_tensor(S, 1, 3u), mirror_tensor(L, 1, 3u);
    mirror_tensor(empty, 1, 3u);
    EXPECT_EQ(v.get(1), P.v.get(1));
    EXPECT_EQ(acc.get(1), P.acc.get(1));
    EXPECT_EQ(S.get(1), P.S.get(1));
    EXPECT_EQ(L.get(1), P.L.get(1));
    EXPECT_TRUE(empty.c[0].empty());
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
