/** @file
 *  @brief Ensemble statistics on hand-made catalogs, values computed by hand. */
#include <gtest/gtest.h>

#include "analysis/ensemble_stats.hpp"

using namespace fragsph;

namespace {
MemberResult member(double m2m1, std::vector<double> fr) {
    return MemberResult{m2m1, std::move(fr)};
}
}  // namespace

TEST(EnsembleStats, MeanAndBootstrapOfM2OverM1) {
    const std::vector<MemberResult> ens{member(0.1, {}), member(0.2, {}), member(0.3, {}), member(0.6, {})};
    const Estimate e = mean_m2_over_m1(ens, Bootstrap{4000, 3});
    EXPECT_DOUBLE_EQ(e.value, 0.3);
    // Bootstrap sd of a mean of 4: population sd / sqrt(4); population sd = sqrt(0.035) = 0.18708 -> 0.0935.
    EXPECT_NEAR(e.err, 0.0935, 0.006);
    EXPECT_LE(e.lo, 0.3);
    EXPECT_GE(e.hi, 0.3);
    EXPECT_GE(e.lo, 0.1);
    EXPECT_LE(e.hi, 0.6);
    // Same seed, same interval.
    EXPECT_EQ(mean_m2_over_m1(ens, Bootstrap{4000, 3}).lo, e.lo);
}

TEST(EnsembleStats, CumulativeDistributionByHand) {
    // Member 1: fractions 0.5, 0.3, 0.2; member 2: 0.9, 0.05, 0.05.
    const std::vector<MemberResult> ens{member(0, {0.5, 0.3, 0.2}), member(0, {0.9, 0.05, 0.05})};
    const auto n = cumulative_distribution(ens, {0.01, 0.1, 0.25, 0.6, 0.95});
    EXPECT_DOUBLE_EQ(n[0], 3.0);  // every fragment
    EXPECT_DOUBLE_EQ(n[1], 2.0);  // (3 + 1) / 2
    EXPECT_DOUBLE_EQ(n[2], 1.5);  // (2 + 1) / 2
    EXPECT_DOUBLE_EQ(n[3], 0.5);  // (0 + 1) / 2
    EXPECT_DOUBLE_EQ(n[4], 0.0);
}

TEST(EnsembleStats, CriticalVelocityIsTheArgmaxWithAnInterval) {
    const std::vector<double> v{500, 550, 600, 650, 700, 750};
    std::vector<std::vector<MemberResult>> ens;
    const double mean[] = {0.001, 0.01, 0.05, 0.02, 0.015, 0.03};
    for (double m : mean) ens.push_back({member(0.9 * m, {}), member(m, {}), member(1.1 * m, {})});
    const Estimate vc = critical_velocity(v, ens, Bootstrap{500, 1});
    EXPECT_DOUBLE_EQ(vc.value, 600.0);
    EXPECT_DOUBLE_EQ(vc.lo, 600.0);  // the peak is clear in every resample
    EXPECT_DOUBLE_EQ(vc.hi, 600.0);
    std::vector<double> y(mean, mean + 6);
    EXPECT_EQ(argmax(y), 2u);
    EXPECT_EQ(hump_index(y, 2), 5u);                     // down to 0.015 at 700, up again at 750
    EXPECT_EQ(hump_index({0.1, 0.3, 0.2, 0.1}, 1), 4u);  // no hump
}
