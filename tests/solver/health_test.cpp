/** @file
 *  @brief A non-finite state stops the propagator with the step, the particle and the field. */
#include <gtest/gtest.h>

#include <cmath>

#include "solver/health.hpp"
#include "solver/initial_state.hpp"
#include "solver/propagator.hpp"
#include "support/deck_run.hpp"

using namespace fragsph;

TEST(Health, NonFiniteStateNamesStepParticleAndField) {
    RunConfig cfg = test::config_from("", {});
    Particles P = make_initial_state(cfg);
    P.v.y[17] = std::nan("");
    try {
        Propagator prop(cfg.prop, std::move(P));
        FAIL() << "expected NonFiniteError";
    } catch (const NonFiniteError& e) {
        EXPECT_EQ(e.step, 0);
        EXPECT_EQ(e.issue.particle, 17u);
        EXPECT_EQ(e.issue.field, "velocity.y");
        EXPECT_NE(std::string(e.what()).find("particle 17"), std::string::npos);
    }
}

TEST(Health, DetectsNegativeDensity) {
    RunConfig cfg = test::config_from("", {});
    Particles P = make_initial_state(cfg);
    P.rho[3] = -1.0;
    const auto h = check_health(P);
    ASSERT_TRUE(h.has_value());
    EXPECT_EQ(h->particle, 3u);
    EXPECT_EQ(h->field, "density");
}
