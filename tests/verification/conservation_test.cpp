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
