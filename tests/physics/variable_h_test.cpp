/** @file
 *  @brief Variable smoothing length (SphParams::variable_h): a pair at its mean h_ij = (h_i + h_j)/2 has
 *  grad_i W_ij = -grad_j W_ji exactly, so the stress and viscous pair forces are antisymmetric and the net
 *  force on a body is zero to round-off, whatever the h of each particle. The kernel at another h is the
 *  kernel built for that h (the analytic normalisations 1/(pi h^3) and 21/(16 pi h^3) of kernel.hpp). */
#include <gtest/gtest.h>

#include <cstdint>

#include "core/body.hpp"
#include "core/cell_grid.hpp"
#include "core/kernel.hpp"
#include "core/neighbor_list.hpp"
#include "physics/constitutive.hpp"
#include "physics/sph_passes.hpp"
#include "solver/initial_state.hpp"

#include "support/deck_run.hpp"
#include "support/wiggle.hpp"

using namespace fragsph;

using test::wiggle;

TEST(VariableH, KernelAtAnotherHIsThatKernel) {
    for (KernelKind kind : {KernelKind::CubicSpline, KernelKind::WendlandC2}) {
        const Kernel k(kind, 1.0e-3);
        for (double hh : {0.4e-3, 1.0e-3, 1.7e-3})
            for (double q : {0.0, 0.3, 0.99, 1.0, 1.5, 1.999, 2.0, 2.5}) {
                const double r2 = q * hh * q * hh;
                const double want = Kernel(kind, hh).grad_factor(r2);
                EXPECT_NEAR(k.grad_factor_at(r2, hh), want,
                            1e-13 * std::abs(Kernel(kind, hh).grad_factor(0.0)))
                    << "q = " << q << " h = " << hh;
            }
    }
}

/// Parameter: 0 plain gradients, 1 corrected, 2 plain with the density form (SphParams::density_form).
class VariableHMomentum : public ::testing::TestWithParam<int> {};

TEST_P(VariableHMomentum, PairForcesSumToZero) {
    const double a = 1e-3;
    Particles P = make_particles(make_sphere(8e-3, a, 0.2, Vec3(1, 1, 0)), a, 2700.0, Vec3::Zero());
    SphParams sp = test::default_sph(Kernel{KernelKind::CubicSpline, 1.2 * a});
    sp.variable_h = true;
    sp.corrected = GetParam() == 1;
    sp.density_form = GetParam() == 2;
    sp.av_alpha = 0.06, sp.av_beta = 1.5;
    const std::size_t n = P.n_real;
    P.h.resize(n), P.dh.resize(n);
    double h_max = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        P.h[i] = sp.kernel.h * (1.0 + 0.3 * wiggle(i, 0));  // 0.84 .. 1.56 a
        h_max = std::max(h_max, P.h[i]);
        P.v.set(i, 100.0 * Vec3(wiggle(i, 1), wiggle(i, 2), wiggle(i, 3)));  // approaching pairs: viscosity
    }
    CellGrid g;
    g.build(P.r.x, P.r.y, P.r.z, 2.0 * h_max);
    NeighborList nl;
    nl.build(P, g, 2.0 * h_max);
    PassWorkspace ws;
    gradient_pass(P, nl, sp, ws);
    EXPECT_DOUBLE_EQ(ws.h_max, h_max);
    double scale = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        Mat3 sigma;
        sigma << 1e9 * wiggle(i, 4), 2e8 * wiggle(i, 5), 0, 2e8 * wiggle(i, 5), -1e9, 3e8 * wiggle(i, 6), 0,
            3e8 * wiggle(i, 6), 5e8 * wiggle(i, 7);
        put_stress(ws.records, i,
                   sp.density_form ? Mat3(sigma / (P.rho[i] * P.rho[i])) : Mat3(sigma * P.corr.get(i)));
        P.cs[i] = 5000.0;
        P.de[i] = 0.0;
    }
    Field mu;
    force_pass(P, sp, ws, mu);
    Vec3 total = Vec3::Zero();
    for (std::size_t i = 0; i < n; ++i) {
        total += P.mass[i] * P.acc.get(i);
        scale += P.mass[i] * P.acc.get(i).norm();
    }
    double mu_top = 0.0;
    for (double m : mu) mu_top = std::max(mu_top, m);
    EXPECT_GT(mu_top, 0.0);  // the viscosity took part
    EXPECT_LT(total.norm(), 1e-13 * scale) << "net force " << total.transpose() << ", scale " << scale;
}

INSTANTIATE_TEST_SUITE_P(PlainCorrectedAndDensityForm, VariableHMomentum, ::testing::Values(0, 1, 2));
