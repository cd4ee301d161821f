/** @file
 *  @brief Study planning: member orientations, run keys, refinement around the peak. */
#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>

#include "io/deck_schema.hpp"
#include "study/plan.hpp"

using namespace fragsph;

TEST(StudyPlan, MembersAreReproducibleAndDistinct) {
    EXPECT_EQ(member_rotation(1, 3), member_rotation(1, 3));
    EXPECT_NE(member_rotation(1, 3), member_rotation(1, 4));
    EXPECT_NE(member_rotation(1, 3), member_rotation(2, 3));
    for (int j = 0; j < 50; ++j) {
        EXPECT_GE(member_rotation(7, j), 0.0);
        EXPECT_LT(member_rotation(7, j), 0.5 * std::numbers::pi);
    }
}

TEST(StudyPlan, RunsCarryTheirAxesAndStableKeys) {
    StudyConfig sc;
    sc.base_deck_text = default_deck_text();
    sc.diameters = {3e-3};
    sc.eps0 = {1.0, 1e6};
    sc.regime_names = {"high", "low"};
    sc.members = 3;
    const auto series = plan_series(sc, 0.198e-3);
    ASSERT_EQ(series.size(), 2u);
    EXPECT_EQ(series[0].N, 1839u);
    const auto runs = plan_runs(sc, series[1], 1, 650.0);
    ASSERT_EQ(runs.size(), 3u);
    auto has = [&](const std::string& o) {
        return std::find(runs[0].overrides.begin(), runs[0].overrides.end(), o) != runs[0].overrides.end();
    };
    EXPECT_TRUE(has("material.eps0=1000000"));
    EXPECT_TRUE(has("impact.velocity=650"));
    EXPECT_TRUE(has("body.rotation_axis=z"));
    EXPECT_EQ(runs[0].key, plan_runs(sc, series[1], 1, 650.0)[0].key);
    EXPECT_NE(runs[0].key, runs[1].key);
    EXPECT_EQ(runs[2].key.rfind("D3mm_low_v650.0_m02_", 0), 0u) << runs[2].key;
}

TEST(StudyPlan, TargetParticleCountPicksTheDiameter) {
    StudyConfig sc;
    sc.target_N = {17269};
    sc.eps0 = {1.0};
    sc.regime_names = {"high"};
    const auto s = plan_series(sc, 0.198e-3);
    EXPECT_GE(s[0].N, 17269u);
    EXPECT_LT(s[0].N, 17269u * 1.01);
}

TEST(StudyPlan, RefinementHalvesTheSpacingAroundThePeak) {
    const std::vector<double> v{500, 600, 700, 800};
    const std::vector<double> m{0.01, 0.05, 0.03, 0.02};
    EXPECT_EQ(refinement(v, m, 5.0), (std::vector<double>{550, 650}));
    EXPECT_TRUE(refinement({590, 595, 600}, {0.1, 0.3, 0.2}, 5.0).empty());               // spacing already 5
    EXPECT_EQ(refinement(v, {0.09, 0.05, 0.03, 0.02}, 5.0), (std::vector<double>{550}));  // peak at the edge
    EXPECT_TRUE(refinement(v, m, 0.0).empty());
}
