/** @file
 *  @brief Principal stresses of known tensors and the spall criterion. */
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "physics/fracture.hpp"

using namespace fragsph;

TEST(Fracture, PrincipalStressesOfKnownTensors) {
    Mat3 d = Mat3::Zero();
    d.diagonal() << 3.0, -1.0, 2.0;
    EXPECT_NEAR(max_principal(d), 3.0, 1e-12);
    // Pure shear tau in xy: principal values +-tau, 0.
    Mat3 s = Mat3::Zero();
    s(0, 1) = s(1, 0) = 5.0;
    EXPECT_NEAR(max_principal(s), 5.0, 1e-12);
    // Rotated uniaxial tension: R diag(7, 0, 0) R^T.
    const Mat3 R = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
    Mat3 u = Mat3::Zero();
    u(0, 0) = 7.0;
    EXPECT_NEAR(max_principal(R * u * R.transpose()), 7.0, 1e-12);
}

TEST(Fracture, SpallsAtSigmaP) {
    // Hydrostatic tension p = -1.2 GPa > sigma_p = 1.15 GPa in every direction.
    EXPECT_TRUE(spalls(-1.2e9, Sym6{0, 0, 0, 0, 0, 0}, 1.15e9));
    EXPECT_FALSE(spalls(-1.0e9, Sym6{0, 0, 0, 0, 0, 0}, 1.15e9));
    // Compression with a large deviator: sigma_xx = -p + Sxx = -0.2e9 + 1.4e9 = 1.2e9.
    EXPECT_TRUE(spalls(0.2e9, Sym6{1.4e9, -0.7e9, -0.7e9, 0, 0, 0}, 1.15e9));
}

// The bound that spares most particles the eigensolver must never decide a case the eigensolver would
// decide otherwise: random stress states around sigma_p, both criteria compared state by state.
TEST(Fracture, BoundAgreesWithThePrincipalStressEverywhere) {
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const double sigma_p = 1.15e9;
    int spalled = 0, near = 0;
    for (int k = 0; k < 200000; ++k) {
        const double scale = k % 2 ? 1e9 : 3e8;
        const double p = 1.5e9 * u(rng);
        const Sym6 S{scale * u(rng), scale * u(rng), scale * u(rng),
                     scale * u(rng), scale * u(rng), scale * u(rng)};
        const double top = max_principal(full_stress(p, S));
        ASSERT_EQ(spalls(p, S, sigma_p), top >= sigma_p) << k;
        spalled += top >= sigma_p;
        near += std::abs(top - sigma_p) < 0.05 * sigma_p;
    }
    EXPECT_GT(spalled, 1000);
    EXPECT_GT(near, 1000);  // many states close to the threshold
    // States on the threshold itself: hydrostatic tension of exactly sigma_p spalls.
    EXPECT_TRUE(spalls(-sigma_p, Sym6{0, 0, 0, 0, 0, 0}, sigma_p));
    EXPECT_FALSE(spalls(-std::nextafter(sigma_p, 0.0), Sym6{0, 0, 0, 0, 0, 0}, sigma_p));
}
