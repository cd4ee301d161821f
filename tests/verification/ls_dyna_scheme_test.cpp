/** @file
 *  @brief The guarantees of the default scheme, held in LS-DYNA's (sph.scheme = "ls-dyna": plain kernel
 *  gradients, variable h, alpha 0.06, beta 1.5; docs/parity.md). The energy reference is that of
 *  conservation_test.cpp (exact semi-discretely, 1 % for the time integration); the Hugoniot of this scheme
 * is in planar_impact_test.cpp, its half model against the full collision in mirror_crossing_test.cpp. The
 * smoothing length follows dh/dt = h div v / 3, so h^3 rho stays at its initial value (continuity: drho/dt =
 * -rho div v) up to the integration error. */
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "solver/initial_state.hpp"
#include "solver/propagator.hpp"
#include "solver/run_loop.hpp"
#include "support/deck_run.hpp"
#include "support/free_sphere.hpp"

using namespace fragsph;

// Both forms of the momentum equation (sph.momentum_form) keep energy: the density form's velocity gradient
// (m_j / rho_i weights) is the one that pairs with sigma_i/rho_i^2 + sigma_j/rho_j^2.
class LsDynaEnergy : public ::testing::TestWithParam<std::string> {};

TEST_P(LsDynaEnergy, WithinOnePercentOverAnImpact) {
    const std::string& form = GetParam();
    const RunConfig cfg =
        test::config_from("", {"impact.velocity=1.5 km/s", "run.t_end=8 us", "output.progress=false",
                               "sph.scheme=ls-dyna", "sph.momentum_form=" + form});
    RunObserver quiet;
    const RunResult r = run_impact(cfg, quiet);
    ASSERT_EQ(r.h_ratio.size(), 3u);
    EXPECT_NEAR(r.energy_final / r.energy_initial, 1.0, 0.01);
    EXPECT_GT(r.failed_fraction, 0.0);
    EXPECT_GT(r.h_ratio[2], 1.0);  // h has grown where the debris expands
    std::printf(
        "[energy ls-dyna, %s form] V = 1.5 km/s: E_final/E_initial - 1 = %+.3e, failed %.3f, h/h0 %.3f .. "
        "%.3f\n",
        form.c_str(), r.energy_final / r.energy_initial - 1, r.failed_fraction, r.h_ratio[0], r.h_ratio[2]);
}

INSTANTIATE_TEST_SUITE_P(LsDynaScheme, LsDynaEnergy, ::testing::Values("volume", "density"),
                         [](const auto& info) { return info.param; });

// A free sphere in uniform expansion v = eps (r - c), elastic, with corrected gradients so that div v = 3 eps
// exactly at every particle: dh/dt = h eps at t = 0, and over the steps h^3 rho keeps its initial value.
TEST(LsDynaScheme, SmoothingLengthFollowsTheDensity) {
    RunConfig cfg =
        test::config_from("", {"boundary.planes=[]", "body.diameter=2.4 mm", "sph.smoothing=variable",
                               "fracture.model=none", "impact.velocity=0"});
    Particles P = make_initial_state(cfg);
    const Vec3 c = test::centroid(P);
    const double eps = 5e4;  // 1/s: 60 m/s at the surface
    for (std::size_t i = 0; i < P.n_real; ++i) P.v.set(i, eps * (P.r.get(i) - c));
    Propagator prop(cfg.prop, std::move(P));
    const double h0 = cfg.prop.sph.kernel.h, rho0 = cfg.prop.material.rho0;
    const Particles& Q = prop.particles();
    double worst_rate = 0.0;
    for (std::size_t i = 0; i < Q.n_real; ++i)
        worst_rate = std::max(worst_rate, std::abs(Q.dh[i] / (h0 * eps) - 1));
    EXPECT_LT(worst_rate, 1e-9);
    for (int s = 0; s < 200; ++s) prop.step();
    double worst = 0.0, grown = 0.0;
    for (std::size_t i = 0; i < Q.n_real; ++i) {
        worst = std::max(worst, std::abs(std::pow(Q.h[i] / h0, 3) * Q.rho[i] / rho0 - 1));
        grown = std::max(grown, Q.h[i] / h0 - 1);
    }
    EXPECT_GT(grown, 1e-3);          // h has moved measurably
    EXPECT_LT(worst, 1e-3 * grown);  // and with the density, to the integration error
    std::printf("[h follows rho] %ld steps: h/h0 - 1 up to %.3e, |h^3 rho / (h0^3 rho0) - 1| <= %.2e\n",
                prop.steps(), grown, worst);
}

// material.rate = "total": each particle's return runs on the yield stress scaled by the factor of its
// effective total strain rate. In an isochoric stretch v = eps (x, -y/2, -z/2) with corrected gradients the
// velocity gradient is exact, so that rate is eps at every particle: the factor is 1 + C ln(eps / eps0).
// With "plastic" (the default) the return uses the material's model unchanged.
TEST(RateMeasure, TotalRateScalesEachReturnByTheVelocityGradient) {
    for (const std::string measure : {"total", "plastic"}) {
        RunConfig cfg =
            test::config_from("", {"boundary.planes=[]", "body.diameter=2.4 mm", "fracture.model=none",
                                   "impact.velocity=0", "material.rate=" + measure});
        Particles P = make_initial_state(cfg);
        const Vec3 c = test::centroid(P);
        const double eps = 2e4;  // 1/s
        for (std::size_t i = 0; i < P.n_real; ++i) {
            const Vec3 d = P.r.get(i) - c;
            P.v.set(i, Vec3(eps * d.x(), -0.5 * eps * d.y(), -0.5 * eps * d.z()));
        }
        const Propagator prop(cfg.prop, std::move(P));
        const YieldModel& ym = cfg.prop.material.yield;
        const double want = measure == "total" ? 1.0 + ym.C * std::log(eps / ym.eps0) : 1.0;
        double worst = 0.0;
        for (std::size_t i = 0; i < prop.particles().n_real; ++i)
            worst = std::max(worst, std::abs(prop.return_model(i).A / ym.A / want - 1.0));
        EXPECT_LT(worst, 1e-9) << measure;
        std::printf("[rate %s] stretch at %.0e 1/s: yield factor %.6f, worst particle off by %.1e\n",
                    measure.c_str(), eps, want, worst);
    }
}
