/** @file
 *  @brief The guarantees of the default integrator, held by the leapfrog (sph.integrator = "leapfrog",
 *  central differences in kick-drift-kick form; solver/leapfrog.cpp). Linear momentum: each half kick adds
 *  pairwise antisymmetric forces, so only round-off is allowed (conservation_test.cpp's reference). Angular
 *  momentum: positions advance by the half-step velocity, exact for central forces with corrected
 *  gradients. Energy over a 1.5 km/s impact: exact semi-discretely, the time-integration error under 1 %.
 *  The Hugoniot of ls-dyna with the leapfrog at Courant number 0.9 is in planar_impact_test.cpp, its
 *  thread-count determinism in tests/app/determinism_test.sh. */
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <tuple>

#include "solver/initial_state.hpp"
#include "solver/propagator.hpp"
#include "solver/run_loop.hpp"
#include "support/deck_run.hpp"
#include "support/spinning_sphere.hpp"

using namespace fragsph;

TEST(Leapfrog, SpinningSphereKeepsLinearAndAngularMomentum) {
    const RunConfig cfg =
        test::config_from("", {"boundary.planes=[]", "body.diameter=2.4 mm", "sph.integrator=leapfrog"});
    const test::MomentumDrift d = test::spinning_sphere_drift(cfg, 300);  // conservation_test.cpp's case
    EXPECT_LT(d.dp, 1e-12);
    EXPECT_LT(d.dL, 1e-11);
    std::printf("[leapfrog spin] |dp|/p = %.2e, |dL|/L = %.2e after %ld steps\n", d.dp, d.dL, d.steps);
}

// Each scheme at the predictor-corrector's Courant number, and ls-dyna at LS-DYNA's (TSSFAC 0.9). The
// corrected scheme at 0.9 gains 4.9 % (docs/parity.md): the leapfrog's 0.9 is for the ls-dyna scheme.
class LeapfrogEnergy : public ::testing::TestWithParam<std::tuple<std::string, std::string>> {};

TEST_P(LeapfrogEnergy, WithinOnePercentOverAnImpact) {
    const auto& [scheme, cfl] = GetParam();
    const RunConfig cfg =
        test::config_from("", {"impact.velocity=1.5 km/s", "run.t_end=8 us", "output.progress=false",
                               "sph.scheme=" + scheme, "sph.integrator=leapfrog", "sph.cfl=" + cfl});
    RunObserver quiet;
    const RunResult r = run_impact(cfg, quiet);
    EXPECT_NEAR(r.energy_final / r.energy_initial, 1.0, 0.01);
    EXPECT_GT(r.failed_fraction, 0.0);
    std::printf("[leapfrog energy, %s, cfl %s] V = 1.5 km/s: E_final/E_initial - 1 = %+.3e, failed %.3f\n",
                scheme.c_str(), cfl.c_str(), r.energy_final / r.energy_initial - 1, r.failed_fraction);
}

INSTANTIATE_TEST_SUITE_P(Leapfrog, LeapfrogEnergy,
                         ::testing::Values(std::tuple<std::string, std::string>{"corrected", "0.3"},
                                           std::tuple<std::string, std::string>{"ls-dyna", "0.3"},
                                           std::tuple<std::string, std::string>{"ls-dyna", "0.9"}),
                         [](const auto& info) {
                             std::string s = std::get<0>(info.param) + "_cfl" + std::get<1>(info.param);
                             std::erase(s, '-');
                             std::erase(s, '.');
                             return s;
                         });
