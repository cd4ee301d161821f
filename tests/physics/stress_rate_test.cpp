/** @file
 *  @brief The constitutive update's rates against values by hand: the Jaumann stress rate
 *  dS = 2 G dev(D) + W S + S W^T, the continuity and energy rates, for a velocity gradient chosen so that
 *  every term is nonzero; and the identity the update relies on to form S W^T from W S: for a symmetric S,
 *  (W S)^T equals S W^T to the bit (the same three products summed in the same order). */
#include <gtest/gtest.h>

#include <random>

#include "core/body.hpp"
#include "physics/constitutive.hpp"
#include "solver/initial_state.hpp"
#include "support/deck_run.hpp"

using namespace fragsph;

TEST(StressRate, TransposedProductIsTheOtherProductToTheBit) {
    std::mt19937_64 rng(20261220);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int trial = 0; trial < 1000; ++trial) {
        Mat3 L, S;
        for (int c = 0; c < 9; ++c) L(c / 3, c % 3) = u(rng) * std::pow(10.0, 6.0 * u(rng));
        const Sym6 s{u(rng) * 1e8, u(rng) * 1e8, u(rng) * 1e8, u(rng) * 1e7, u(rng) * 1e7, u(rng) * 1e7};
        S = to_mat(s);
        const Mat3 W = 0.5 * (L - L.transpose());
        const Mat3 WS = W * S, SWt = S * W.transpose();
        for (int c = 0; c < 9; ++c) ASSERT_EQ(WS(c % 3, c / 3), SWt(c / 3, c % 3)) << "trial " << trial;
    }
}

TEST(StressRate, JaumannContinuityAndEnergyRatesByHand) {
    const RunConfig cfg = test::config_from("", {});
    const Material& mat = cfg.prop.material;
    const double a = 1e-3;
    Particles P = make_particles(make_sphere(3 * a, a, 0.0, Vec3(0, 0, 1)), a, mat.rho0, Vec3::Zero());
    ASSERT_GE(P.n_real, 1u);
    const std::size_t i = 0;
    // L = D + W with D = diag(1, -2, 0.5) + 3 (e_x e_y + e_y e_x) and W = 4 (e_x e_z - e_z e_x), in 1/s.
    Mat3 L;
    L << 1.0, 3.0, 4.0, 3.0, -2.0, 0.0, -4.0, 0.0, 0.5;
    for (int c = 0; c < 9; ++c) P.L.c[c][i] = L(c / 3, c % 3);
    const Sym6 S{2e6, -1e6, -1e6, 5e5, 0.0, 0.0};  // xx yy zz xy xz yz [Pa]
    P.S.set(i, S);
    PassRecords records;
    records.resize(P.size());
    constitutive_pass(P, mat, false, records);

    const double G = mat.shear_modulus(), rho = P.rho[i], p = P.p[i];
    // dev(D): trace -0.5, so the diagonal + 1/6: (7/6, -11/6, 2/3); off-diagonal xy 3.
    // W S (W_xz = 4, W_zx = -4): row x = 4 S_z., row z = -4 S_x.: WS = [[0,0,-4],[0,0,0],[-8e6,-2e6,0]] x
    // 1e6. S W^T = (W S)^T. dS = 2 G dev(D) + W S + (W S)^T:
    //   xx 2G 7/6, yy -2G 11/6, zz 2G 2/3, xy 2G 3, xz -4e6 - 8e6 = -12e6, yz -2e6.
    const Sym6 dS = P.dS.get(i);
    const double tol = 1e-9 * 2.0 * G;
    EXPECT_NEAR(dS[0], 2.0 * G * 7.0 / 6.0, tol);
    EXPECT_NEAR(dS[1], -2.0 * G * 11.0 / 6.0, tol);
    EXPECT_NEAR(dS[2], 2.0 * G * 2.0 / 3.0, tol);
    EXPECT_NEAR(dS[3], 2.0 * G * 3.0, tol);
    EXPECT_NEAR(dS[4], -12e6, 1e-6);
    EXPECT_NEAR(dS[5], -2e6, 1e-6);
    // Continuity: drho = -rho tr L; energy: de = sigma : D / rho with sigma = S - p I.
    EXPECT_NEAR(P.drho[i], 0.5 * rho, 1e-12 * rho);
    const double sD = (2e6 - p) * 1.0 + (-1e6 - p) * (-2.0) + (-1e6 - p) * 0.5 + 2.0 * 5e5 * 3.0;
    EXPECT_NEAR(P.de[i], sD / rho, 1e-9 * std::abs(sD / rho) + 1e-12);
}
