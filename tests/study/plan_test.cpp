/** @file
 *  @brief Study planning: member orientations, run keys, refinement around the peak. */
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <numbers>
#include <vector>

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

// A narrower range scales each member's draw, and the quarter turn (also written as 90 deg) keeps the
// draws of the stores made before the range could be chosen, bit for bit.
TEST(StudyPlan, MaxRotationScalesTheDrawsAndKeepsTheQuarterTurn) {
    const double q = 0.5 * std::numbers::pi, five = 5.0 * std::numbers::pi / 180.0;
    for (int j = 0; j < 20; ++j) {
        EXPECT_EQ(member_rotation(1, j, q), member_rotation(1, j));
        EXPECT_EQ(member_rotation(1, j, 90.0 * (std::numbers::pi / 180.0)), member_rotation(1, j));
        EXPECT_DOUBLE_EQ(member_rotation(1, j, five), member_rotation(1, j) * (five / q));
        EXPECT_LT(member_rotation(1, j, five), five);
    }
}

// Golden sampling: member 0 keeps the random draw, each next member steps the range by 1/phi modulo 1, and
// every prefix of M members leaves no gap wider than 2/M of the range, circularly (three-distance theorem:
// for the golden ratio the widest of the at most three gap lengths stays below 1.9/M; computed for M up
// to 200 over three seeds). Independent draws do not: seed 1's first 12 put five members within 1.7 deg
// of one another on the quarter turn (19.8-21.5 deg) and leave a gap of 26 deg (0.29 of the range, 3.5/12).
TEST(StudyPlan, GoldenRotationsSpreadEveryPrefixOfMembers) {
    using S = StudyConfig::RotationSampling;
    const double five = 5.0 * std::numbers::pi / 180.0;
    EXPECT_DOUBLE_EQ(member_rotation(1, 0, five, S::golden), member_rotation(1, 0, five));
    const auto widest_gap = [](std::vector<double> r, double range) {
        std::sort(r.begin(), r.end());
        double g = r.front() + range - r.back();
        for (std::size_t k = 1; k < r.size(); ++k) g = std::max(g, r[k] - r[k - 1]);
        return g / range;
    };
    for (std::uint64_t seed : {1u, 2u, 7u})
        for (int m = 2; m <= 200; ++m) {
            std::vector<double> r;
            for (int j = 0; j < m; ++j) r.push_back(member_rotation(seed, j, five, S::golden));
            for (double x : r) EXPECT_TRUE(x >= 0.0 && x < five) << x;
            EXPECT_LT(widest_gap(r, five), 2.0 / m) << "seed " << seed << ", " << m << " members";
        }
    std::vector<double> random12;
    for (int j = 0; j < 12; ++j) random12.push_back(member_rotation(1, j));
    EXPECT_GT(widest_gap(random12, 0.5 * std::numbers::pi), 3.0 / 12);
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

namespace {
// Points with the largest fragment dominant everywhere (no break-up inside the range).
std::vector<SeriesPoint> points(const std::vector<double>& v, const std::vector<double>& mavr,
                                const std::vector<double>& largest = {}) {
    std::vector<SeriesPoint> p;
    for (std::size_t i = 0; i < v.size(); ++i)
        p.push_back({v[i], mavr[i], largest.empty() ? 0.9 : largest[i]});
    return p;
}
const RefineLimits lim5{5.0, 300.0, 1000.0};
}  // namespace

TEST(StudyPlan, RefinementHalvesTheSpacingAroundThePeak) {
    const std::vector<double> v{500, 600, 700, 800};
    EXPECT_EQ(refinement(points(v, {0.01, 0.05, 0.03, 0.02}), lim5), (std::vector<double>{550, 650}));
    EXPECT_TRUE(refinement(points({590, 595, 600}, {0.1, 0.3, 0.2}), lim5).empty());  // spacing already 5
    EXPECT_TRUE(refinement(points(v, {0.01, 0.05, 0.03, 0.02}), RefineLimits{0.0, 300, 1000}).empty());
}

TEST(StudyPlan, RefinementStepsBeyondAMaximumAtAnEndOfTheRange) {
    const std::vector<double> v{500, 600, 700, 800};
    // At the lower end: inward and one step below; at the upper end: inward and one step above.
    EXPECT_EQ(refinement(points(v, {0.09, 0.05, 0.03, 0.02}), lim5), (std::vector<double>{550, 400}));
    EXPECT_EQ(refinement(points(v, {0.01, 0.02, 0.03, 0.05}), lim5), (std::vector<double>{750, 900}));
    // Not past the limits (the coarse range widened by two steps), nor to zero velocity.
    EXPECT_EQ(refinement(points(v, {0.01, 0.02, 0.03, 0.05}), RefineLimits{5.0, 300, 850}),
              (std::vector<double>{750}));
    EXPECT_EQ(refinement(points({50, 100}, {0.05, 0.01}), RefineLimits{5.0, -100, 1000}),
              (std::vector<double>{75}));
    // No fragments anywhere yet: no peak to chase outward.
    EXPECT_EQ(refinement(points(v, {0, 0, 0, 0}), lim5), (std::vector<double>{550}));
}

TEST(StudyPlan, RefinementAlsoHalvesWhereTheLargestFragmentBreaksUp) {
    // The coarse values of N = 17269's high-rate series (docs/studies.md): M_avr rises to the end of the
    // range, while the mean largest fragment falls through one half between 0.80 and 0.88 km/s, where
    // N = 8385's sharp peak lay (0.835 km/s).
    const std::vector<double> v{560, 640, 720, 800, 880, 960};
    const std::vector<double> m{0.0002, 0.0007, 0.0046, 0.0225, 0.0446, 0.0553};
    const std::vector<double> largest{0.99, 0.98, 0.95, 0.72, 0.35, 0.16};
    EXPECT_EQ(refinement(points(v, m, largest), RefineLimits{5.0, 400, 1120}),
              (std::vector<double>{920, 1040, 840}));
    // Once the break-up interval is down to refine_to, only the peak is refined.
    EXPECT_EQ(refinement(points({800, 805, 840}, {0.02, 0.10, 0.05}, {0.6, 0.45, 0.3}), lim5),
              (std::vector<double>{822.5}));
    // The interval above the break-up is halved too: the peak can sit one step above it.
    EXPECT_EQ(refinement(points({900, 905, 910, 920, 1000}, {0.03, 0.04, 0.045, 0.04, 0.05},
                                {0.6, 0.55, 0.48, 0.42, 0.3}),
                         lim5),
              (std::vector<double>{960, 915}));
    // The same interval from both criteria is added once.
    EXPECT_EQ(refinement(points({800, 840, 880}, {0.02, 0.10, 0.05}, {0.6, 0.45, 0.3}), lim5),
              (std::vector<double>{820, 860}));
}
