/** @file
 *  @brief Long physics runs (CTest label "long", not in the default suite; ~2-3 min each on 2 cores):
 *  the paper's N = 17269 sphere at 0.6 km/s through its automatic stop. References: energy conservation
 *  of the scheme (1 %), and the census of the 60 us convergence run in docs/physics.md (89 fragments,
 *  largest 0.99143): the automatic stop must give the settled census. */
#include <gtest/gtest.h>

#include "solver/run_loop.hpp"
#include "support/deck_run.hpp"

using namespace fragsph;

TEST(Long, PaperSphereN17269SettlesWithEnergyConserved) {
    RunObserver quiet;
    const RunResult r =
        run_impact(test::config_from(test::example_deck("sphere-paper-N17269.toml"), {}), quiet);
    EXPECT_EQ(r.n_particles, 17269u);
    EXPECT_EQ(r.stop_reason, "census settled");
    EXPECT_NEAR(r.energy_final / r.energy_initial, 1.0, 0.01);
    EXPECT_NEAR(r.census.largest_fraction, 0.99143, 0.002);
    EXPECT_NEAR(static_cast<double>(r.census.n_fragments), 89.0, 10.0);
    std::printf("[long] N17269 0.6 km/s: t_end %.2f us, %zu fragments, largest %.5f, dE/E %+.2e, %.1f s\n",
                r.t_end * 1e6, r.census.n_fragments, r.census.largest_fraction,
                r.energy_final / r.energy_initial - 1, r.wall_seconds);
}
