/** @file
 *  @brief Body generators: the paper's sphere particle counts and placement against the mirror plane. */
#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>

#include "core/body.hpp"

using namespace fragsph;

// DESIGN 5: with a = 0.198 mm the first four diameters of the paper's Table 2 give its N exactly;
// 12.27 mm gives 124289 (paper: 124800, 0.4 % more).
TEST(Body, SphereCountsMatchThePaper) {
    const double a = 0.198e-3;
    EXPECT_EQ(sphere_site_count(6.35e-3, a), 17269u);
    EXPECT_EQ(sphere_site_count(8.10e-3, a), 35825u);
    EXPECT_EQ(sphere_site_count(9.60e-3, a), 59757u);
    EXPECT_EQ(sphere_site_count(11.19e-3, a), 94533u);
    EXPECT_EQ(sphere_site_count(12.27e-3, a), 124289u);
}

TEST(Body, SphereTouchesThePlaneAndRotationKeepsTheCount) {
    const double a = 0.198e-3, D = 6.35e-3;
    for (double angle : {0.0, 0.3, 0.25 * std::numbers::pi}) {
        const auto pts = make_sphere(D, a, angle, Vec3::UnitX());
        EXPECT_EQ(pts.size(), 17269u);
        double xmin = 1e9;
        Vec3 c = Vec3::Zero();
        for (const auto& p : pts) xmin = std::min(xmin, p.x()), c += p;
        c /= static_cast<double>(pts.size());
        EXPECT_NEAR(xmin, 0.5 * a, 1e-15);
        EXPECT_NEAR(c.y(), 0.0, 1e-15);
        EXPECT_NEAR(c.z(), 0.0, 1e-15);
        EXPECT_NEAR(c.x(), 0.5 * a + 16 * a, 1e-12);  // floor(R/a) = 16 layers below the centre
    }
}

TEST(Body, RotationAboutTheImpactAxisRotatesTheLattice) {
    const double a = 1.0;
    const auto p0 = make_sphere(6.0, a, 0.0, Vec3::UnitX());
    const auto p1 = make_sphere(6.0, a, 0.5, Vec3::UnitX());
    ASSERT_EQ(p0.size(), p1.size());
    // Same site order; each site turned by 0.5 rad about x.
    for (std::size_t i = 0; i < p0.size(); ++i) {
        EXPECT_NEAR(p1[i].x(), p0[i].x(), 1e-12);
        EXPECT_NEAR(p1[i].y(), std::cos(0.5) * p0[i].y() - std::sin(0.5) * p0[i].z(), 1e-12);
    }
}

TEST(Body, SlabAndCylinderSites) {
    const auto slab = make_slab(10e-3, 0.6e-3, 0.6e-3, 0.1e-3);
    EXPECT_EQ(slab.size(), 100u * 6u * 6u);
    EXPECT_NEAR(slab.front().x(), 0.05e-3, 1e-15);
    const auto cyl = make_cylinder(2.0, 3.0, 1.0);
    EXPECT_EQ(cyl.size(), 3u * 13u);  // 13 sites with j^2 + k^2 <= 4
}

TEST(Body, RingSitesFillTheAnnulusAndTouchThePlane) {
    // Inner radius 3, outer 4 (a = 1): sites with 9 <= i^2 + j^2 <= 16 in each of 2 layers. The count is
    // about the annulus area pi (16 - 9) = 22 per layer.
    const auto ring = make_ring(3.0, 4.0, 2.0, 1.0);
    std::size_t per_layer = 0;
    for (int i = -4; i <= 4; ++i)
        for (int j = -4; j <= 4; ++j) per_layer += (i * i + j * j >= 9 && i * i + j * j <= 16) ? 1 : 0;
    EXPECT_EQ(ring.size(), 2 * per_layer);
    double xmin = 1e9, zmin = 1e9, zmax = -1e9;
    for (const auto& p : ring)
        xmin = std::min(xmin, p.x()), zmin = std::min(zmin, p.z()), zmax = std::max(zmax, p.z());
    EXPECT_DOUBLE_EQ(xmin, 0.5);  // half a period from the impact plane x = 0
    EXPECT_DOUBLE_EQ(zmin, 0.5);  // layers at (k + 1/2) a between planes z = 0 and z = 2
    EXPECT_DOUBLE_EQ(zmax, 1.5);
}
