/** @file
 *  @brief Conservation laws. Linear and angular momentum of a free spinning sphere: exact in the
 *  semi-discrete scheme (pairwise antisymmetric forces; corrected gradients make the stress torque vanish,
 *  Bonet & Lok 1999) and in velocity Verlet, so only round-off is allowed. Energy over an impact: exact
 *  semi-discretely, so the time-integration error must stay under 1 %. */
#include <gtest/gtest.h>

#include <cmath>

#include "core/body.hpp"
#include "solver/initial_state.hpp"
#include "solver/propagator.hpp"
#include "solver/run_loop.hpp"
#include "support/deck_run.hpp"
#include "support/spinning_sphere.hpp"

using namespace fragsph;

TEST(Conservation, SpinningSphereKeepsLinearAndAngularMomentum) {
    const RunConfig cfg = test::config_from("", {"boundary.planes=[]", "body.diameter=2.4 mm"});
    const test::MomentumDrift d = test::spinning_sphere_drift(cfg, 300);
    EXPECT_LT(d.dp, 1e-12);
    EXPECT_LT(d.dL, 1e-11);
    std::printf("[spin] |dp|/p = %.2e, |dL|/L = %.2e after %ld steps (t = %.2f us)\n", d.dp, d.dL, d.steps,
                d.t * 1e6);
}

TEST(Conservation, MassIsExactAndEnergyWithinOnePercentOverAnImpact) {
    RunConfig cfg =
        test::config_from("", {"impact.velocity=1.5 km/s", "run.t_end=8 us", "output.progress=false"});
    RunObserver quiet;
    const RunResult r = run_impact(cfg, quiet);
    double m = 0.0;
    for (const auto& f : r.catalog.fragments) m += f.mass;
    const double m_expect = static_cast<double>(r.n_particles) * 2710.0 * std::pow(0.198e-3, 3);
    EXPECT_NEAR(m / m_expect, 1.0, 1e-12);  // masses never change: only summation round-off (N eps)
    EXPECT_NEAR(r.energy_final / r.energy_initial, 1.0, 0.01);
    EXPECT_GT(r.failed_fraction, 0.0);  // the check covers fracture and plasticity, not just elastic waves
    std::printf("[energy] V = 1.5 km/s: E_final/E_initial - 1 = %+.3e, failed %.3f\n",
                r.energy_final / r.energy_initial - 1, r.failed_fraction);
}

// sph.pair_precision = "single" (each pair's kernel factor stored as a float): the factor of a pair is the
// same rounded value from both sides, and the corrected scheme's C is summed over the rounded factors, so
// momentum stays exact to round-off (angular momentum too in the corrected scheme; in the ls-dyna scheme,
// whose plain gradients do not keep it, the drift is the double-precision one), and energy within the same
// 1 % over the impact.
class SinglePairs : public ::testing::TestWithParam<std::string> {};

TEST_P(SinglePairs, KeepMomentumAndEnergy) {
    const std::string scheme = "sph.scheme=" + GetParam();
    const auto spin = [&](const char* precision) {
        return test::spinning_sphere_drift(
            test::config_from("", {"boundary.planes=[]", "body.diameter=2.4 mm",
                                   std::string("sph.pair_precision=") + precision, scheme}),
            300);
    };
    const test::MomentumDrift d = spin("single"), dd = spin("double");
    EXPECT_LT(d.dp, 1e-12);
    if (GetParam() == "corrected") {
        EXPECT_LT(d.dL, 1e-11);
    } else {
        EXPECT_NEAR(d.dL, dd.dL, 1e-6 * dd.dL + 1e-12);
    }
    RunConfig cfg = test::config_from("", {"impact.velocity=1.5 km/s", "run.t_end=8 us",
                                           "output.progress=false", "sph.pair_precision=single", scheme});
    RunObserver quiet;
    const RunResult r = run_impact(cfg, quiet);
    EXPECT_NEAR(r.energy_final / r.energy_initial, 1.0, 0.01);
    EXPECT_GT(r.failed_fraction, 0.0);
    std::printf(
        "[single pairs, %s] spin |dp|/p = %.2e, |dL|/L = %.2e (double: %.2e); V = 1.5 km/s: "
        "E_final/E_initial - 1 = %+.3e\n",
        GetParam().c_str(), d.dp, d.dL, dd.dL, r.energy_final / r.energy_initial - 1);
}

INSTANTIATE_TEST_SUITE_P(Conservation, SinglePairs, ::testing::Values("corrected", "ls-dyna"),
                         [](const auto& info) {
                             std::string s = info.param;
                             std::erase(s, '-');
                             return s;
                         });
