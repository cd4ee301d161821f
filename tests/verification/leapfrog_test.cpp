/** @file
 *  @brief The guarantees of the default integrator, held by the leapfrog (sph.integrator = "leapfrog",
 *  central differences in kick-drift-kick form; solver/leapfrog.cpp). Linear momentum: each half kick adds
 *  pairwise antisymmetric forces, so only round-off is allowed (conservation_test.cpp's reference). Angular
 *  momentum: positions advance by the half-step velocity, exact for central forces with corrected
 *  gradients. Energy over a 1.5 km/s impact: exact semi-discretely, the time-integration error under 1 %.
 *  Order in time: a free elastic sphere's positions at a fixed time against a run at an eighth of the
 *  Courant number; all three integrators second order (the error quarters as the step halves). The central
 *  step (sph.integrator = "central", solver/central.cpp) is held to the same, with its own momentum test.
 *  The Hugoniot of ls-dyna with the leapfrog at Courant number 0.9 is in planar_impact_test.cpp, its
 *  thread-count determinism in tests/app/determinism_test.sh. */
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <tuple>
#include <vector>

#include "solver/initial_state.hpp"
#include "solver/propagator.hpp"
#include "solver/run_loop.hpp"
#include "support/deck_run.hpp"
#include "support/free_sphere.hpp"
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

// The central step kicks with pairwise antisymmetric forces and moves the positions by v^{n+1/2}. Linear
// momentum holds to round-off. Angular momentum holds to round-off only where the forces have zero net
// torque at every step: with corrected gradients, where pass 2 weighs its pairs with the volumes pass 1
// formed C with, which the central step does not (pass 1 runs before the density is advanced), so the
// bound is looser. With the ls-dyna scheme's plain gradients no integrator keeps it (|dL|/L 7.9e-2 over
// these 300 steps with the leapfrog as well).
TEST(Leapfrog, CentralStepKeepsLinearAndAngularMomentum) {
    const RunConfig cfg =
        test::config_from("", {"boundary.planes=[]", "body.diameter=2.4 mm", "sph.integrator=central"});
    const test::MomentumDrift d = test::spinning_sphere_drift(cfg, 300);
    EXPECT_LT(d.dp, 1e-12);
    EXPECT_LT(d.dL, 1e-8);
    std::printf("[central spin] |dp|/p = %.2e, |dL|/L = %.2e after %ld steps\n", d.dp, d.dL, d.steps);
}

// Each scheme at the predictor-corrector's Courant number, and ls-dyna at LS-DYNA's (TSSFAC 0.9). The
// corrected scheme at 0.9 gains 4.9 % (docs/parity.md): the leapfrog's 0.9 is for the ls-dyna scheme.
class LeapfrogEnergy : public ::testing::TestWithParam<std::tuple<std::string, std::string, std::string>> {};

TEST_P(LeapfrogEnergy, WithinOnePercentOverAnImpact) {
    const auto& [scheme, cfl, integrator] = GetParam();
    const RunConfig cfg =
        test::config_from("", {"impact.velocity=1.5 km/s", "run.t_end=8 us", "output.progress=false",
                               "sph.scheme=" + scheme, "sph.integrator=" + integrator, "sph.cfl=" + cfl});
    RunObserver quiet;
    const RunResult r = run_impact(cfg, quiet);
    EXPECT_NEAR(r.energy_final / r.energy_initial, 1.0, 0.01);
    EXPECT_GT(r.failed_fraction, 0.0);
    std::printf("[%s energy, %s, cfl %s] V = 1.5 km/s: E_final/E_initial - 1 = %+.3e, failed %.3f\n",
                integrator.c_str(), scheme.c_str(), cfl.c_str(), r.energy_final / r.energy_initial - 1,
                r.failed_fraction);
}

INSTANTIATE_TEST_SUITE_P(
    Leapfrog, LeapfrogEnergy,
    ::testing::Values(std::tuple<std::string, std::string, std::string>{"corrected", "0.3", "leapfrog"},
                      std::tuple<std::string, std::string, std::string>{"ls-dyna", "0.3", "leapfrog"},
                      std::tuple<std::string, std::string, std::string>{"ls-dyna", "0.9", "leapfrog"},
                      std::tuple<std::string, std::string, std::string>{"ls-dyna", "0.9", "central"}),
    [](const auto& info) {
        std::string s = std::get<0>(info.param) + "_cfl" + std::get<1>(info.param);
        if (std::get<2>(info.param) != "leapfrog") s += "_" + std::get<2>(info.param);
        std::erase(s, '-');
        std::erase(s, '.');
        return s;
    });

namespace {
// Positions at time t of a free elastic sphere in a small uniform expansion (strain 2e-3 a microsecond, so
// it stays elastic and rings at its breathing mode), stepped at Courant number cfl: the last step before t
// carried to t with its velocity, an error of the order dt^2, like the scheme's.
std::vector<Vec3> breathing_positions(const std::string& scheme, const std::string& integrator, double cfl,
                                      double t) {
    const RunConfig cfg = test::config_from(
        "", {"boundary.planes=[]", "body.diameter=2.4 mm", "fracture.model=none", "impact.velocity=0",
             "sph.scheme=" + scheme, "sph.integrator=" + integrator, "sph.cfl=" + std::to_string(cfl)});
    Particles P = make_initial_state(cfg);
    const Vec3 c = test::centroid(P);
    for (std::size_t i = 0; i < P.n_real; ++i) P.v.set(i, 2e3 * (P.r.get(i) - c));
    Propagator prop(cfg.prop, std::move(P));
    while (prop.time() + prop.dt() <= t) prop.step();
    const Particles& Q = prop.particles();
    std::vector<Vec3> x(Q.n_real);
    for (std::size_t i = 0; i < Q.n_real; ++i) x[i] = Q.r.get(i) + (t - prop.time()) * Q.v.get(i);
    return x;
}

double max_distance(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
    double d = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, (a[i] - b[i]).norm());
    return d;
}
}  // namespace

// Every integrator is second order in time, in both schemes: halving the Courant number divides the
// position error at a fixed time by ~4 (the reference: Courant 0.0375). Measured orders are printed; 1.6 is
// the bound.
TEST(Leapfrog, IntegratorsAreSecondOrderInTime) {
    const double t = 1.0e-6;
    for (const std::string scheme : {"corrected", "ls-dyna"})
        for (const std::string integ : {"predictor-corrector", "leapfrog", "central"}) {
            const auto ref = breathing_positions(scheme, integ, 0.0375, t);
            const double e1 = max_distance(breathing_positions(scheme, integ, 0.3, t), ref);
            const double e2 = max_distance(breathing_positions(scheme, integ, 0.15, t), ref);
            const double order = std::log2(e1 / e2);
            EXPECT_GT(order, 1.6) << scheme << ", " << integ << ": errors " << e1 << ", " << e2 << " m";
            std::printf(
                "[order %s, %s] position error at 1 us: %.3e m (Courant 0.3), %.3e m (0.15): order %.2f\n",
                scheme.c_str(), integ.c_str(), e1, e2, order);
        }
}
