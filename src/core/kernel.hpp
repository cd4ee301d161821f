/** @file
 *  @brief SPH smoothing kernels in 3D: cubic B-spline (Monaghan & Lattanzio 1985) and Wendland C2
 *  (Wendland 1995; Dehnen & Aly 2012 normalisation). Both have compact support 2h. */
#pragma once

#include <cmath>
#include <numbers>

namespace fragsph {

enum class KernelKind { CubicSpline, WendlandC2 };

/// A kernel of smoothing length h [m]; W in 1/m^3, dW/dr in 1/m^4.
struct Kernel {
    KernelKind kind = KernelKind::CubicSpline;
    double h = 1.0;

    double support() const { return 2.0 * h; }

    /// W(r, h).
    double w(double r) const {
        const double q = r / h;
        if (kind == KernelKind::CubicSpline) {
            const double sigma = 1.0 / (std::numbers::pi * h * h * h);
            if (q < 1.0) return sigma * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
            if (q < 2.0) return sigma * 0.25 * (2.0 - q) * (2.0 - q) * (2.0 - q);
            return 0.0;
        }
        // Wendland C2 with support 2h: u = q/2, W = 21/(16 pi h^3) (1-u)^4 (1+4u).
        const double u = 0.5 * q;
        if (u >= 1.0) return 0.0;
        const double sigma = 21.0 / (16.0 * std::numbers::pi * h * h * h);
        const double t = 1.0 - u;
        return sigma * t * t * t * t * (1.0 + 4.0 * u);
    }

    /// dW/dr(r, h); the gradient is (r_vec / r) dW/dr.
    double dwdr(double r) const {
        const double q = r / h;
        if (kind == KernelKind::CubicSpline) {
            const double sigma = 1.0 / (std::numbers::pi * h * h * h * h);
            if (q < 1.0) return sigma * (-3.0 * q + 2.25 * q * q);
            if (q < 2.0) return sigma * -0.75 * (2.0 - q) * (2.0 - q);
            return 0.0;
        }
        const double u = 0.5 * q;
        if (u >= 1.0) return 0.0;
        const double sigma = 21.0 / (16.0 * std::numbers::pi * h * h * h * h);
        const double t = 1.0 - u;
        return sigma * -10.0 * u * t * t * t;  // d/du[(1-u)^4(1+4u)] = -20u(1-u)^3, times du/dr = 1/(2h)
    }

    /// dW/dr divided by r, finite at r -> 0 (used as gradient factor: grad W = r_vec * f).
    double dwdr_over_r(double r) const {
        if (r <= 0.0) return 0.0;
        return dwdr(r) / r;
    }
};

}  // namespace fragsph
