/** @file
 *  @brief Kernels: analytic normalisation and derivative, and lattice sums (SPH consistency). */
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/kernel.hpp"

using namespace fragsph;

namespace {
// Radial integral 4 pi int_0^2h W r^2 dr by Simpson's rule: must be 1 (normalisation).
double radial_integral(const Kernel& k) {
    const int n = 20000;
    const double b = k.support(), dr = b / n;
    double s = 0.0;
    for (int i = 0; i <= n; ++i) {
        const double r = i * dr, w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
        s += w * k.w(r) * r * r;
    }
    return 4.0 * std::numbers::pi * s * dr / 3.0;
}
}  // namespace

TEST(Kernel, CubicSplineIsNormalised) {
    Kernel k{KernelKind::CubicSpline, 0.7};
    EXPECT_NEAR(radial_integral(k), 1.0, 1e-10);
    // Monaghan & Lattanzio (1985): W(0) = 1/(pi h^3).
    EXPECT_NEAR(k.w(0.0), 1.0 / (std::numbers::pi * 0.343), 1e-12);
    EXPECT_EQ(k.w(1.4), 0.0);
}

TEST(Kernel, WendlandC2IsNormalised) {
    Kernel k{KernelKind::WendlandC2, 1.3};
    EXPECT_NEAR(radial_integral(k), 1.0, 1e-10);
    EXPECT_EQ(k.w(2.6), 0.0);
}

TEST(Kernel, DerivativeMatchesFiniteDifference) {
    for (auto kind : {KernelKind::CubicSpline, KernelKind::WendlandC2}) {
        Kernel k{kind, 1.0};
        for (double r : {0.1, 0.5, 0.99, 1.01, 1.5, 1.9}) {
            const double fd = (k.w(r + 1e-6) - k.w(r - 1e-6)) / 2e-6;
            EXPECT_NEAR(k.dwdr(r), fd, 1e-7) << "r = " << r;
        }
    }
}

// On an infinite cubic lattice of period a with h = 1.2 a, the discrete sums sum_j a^3 W_ij ~ 1 and
// sum_j a^3 (r_j - r_i) (x) grad W_ij ~ I (first-order consistency); reference: the continuum identities,
// within the ~2 % error of the lattice sums at h = 1.2 a.
TEST(Kernel, LatticeSumsAreConsistent) {
    for (auto kind : {KernelKind::CubicSpline, KernelKind::WendlandC2}) {
        const double a = 1.0;
        Kernel k{kind, 1.2 * a};
        double sumW = 0.0, bxx = 0.0, bxy = 0.0;
        for (int i = -3; i <= 3; ++i)
            for (int j = -3; j <= 3; ++j)
                for (int l = -3; l <= 3; ++l) {
                    const double x = i * a, y = j * a, z = l * a, r = std::sqrt(x * x + y * y + z * z);
                    sumW += a * a * a * k.w(r);
                    const double f =
                        k.grad_factor(r * r);  // grad_i W_ij = (r_i - r_j) f, r_j - r_i = (x,y,z)
                    bxx += a * a * a * x * (-x * f);
                    bxy += a * a * a * x * (-y * f);
                }
        // Discretisation error of the lattice sums at h = 1.2 a: 1.7 % (cubic), 1.5 % (Wendland).
        EXPECT_NEAR(sumW, 1.0, 0.025);
        EXPECT_NEAR(bxx, 1.0, 0.025);
        EXPECT_NEAR(bxy, 0.0, 1e-12);
    }
}

// The pair factor of the SPH passes equals dW/dr / r inside the support and vanishes at and beyond it.
TEST(Kernel, GradFactorIsDwdrOverR) {
    for (auto kind : {KernelKind::CubicSpline, KernelKind::WendlandC2}) {
        Kernel k{kind, 0.7};
        for (double r = 0.01; r < 1.4; r += 0.0137)
            EXPECT_NEAR(k.grad_factor(r * r) * r, k.dwdr(r), 1e-12 * std::abs(k.dwdr(0.7))) << "r = " << r;
        EXPECT_EQ(k.grad_factor(1.4 * 1.4), 0.0);
        EXPECT_EQ(k.grad_factor(2.0), 0.0);
        EXPECT_TRUE(std::isfinite(k.grad_factor(0.0)));
    }
}
