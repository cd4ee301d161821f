/** @file
 *  @brief Finite-size-scaling fits on the paper's Table 2 (../shared/paper/table2.csv, copied here) and on
 *  synthetic data with a known answer. */
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/scaling_fit.hpp"

using namespace fragsph;

namespace {
const std::vector<double> kN{17269, 35825, 59757, 94533, 124800};
const std::vector<RegimeSeries> kTable2{
    {"vc_high", {0.646, 0.578, 0.536, 0.515, 0.504}, {0.001, 0.001, 0.001, 0.001, 0.001}},
    {"vc_low", {0.628, 0.563, 0.523, 0.503, 0.494}, {0.001, 0.001, 0.001, 0.001, 0.001}}};
}  // namespace

// The paper (section 3.2): V_c(inf) = 0.446 km/s for both regimes, nu = 0.459 +- 0.015. Our reading of its
// procedure gives 0.4444 km/s shared (0.4456 and 0.4437 per regime) and nu = 0.464 +- 0.015. Tolerances:
// 0.003 km/s on V_inf and 0.01 on nu, about the paper's own quoted spread.
TEST(ScalingFit, PaperProcedureReproducesTable2) {
    const ScalingFit f = fit_paper(kN, kTable2, 100);
    ASSERT_TRUE(f.ok) << f.note;
    EXPECT_NEAR(f.vc_inf, 0.446, 0.003);
    EXPECT_NEAR(f.nu, 0.459, 0.01);
    EXPECT_NEAR(f.nu_err, 0.015, 0.005);
    ASSERT_EQ(f.regimes.size(), 2u);
    EXPECT_NEAR(f.regimes[0].vc_inf, 0.4456, 0.001);
    EXPECT_NEAR(f.regimes[1].vc_inf, 0.4437, 0.001);
    // The paper: A'_inf ~ 300 (km/s)^2; separate lines at the shared V_inf give 194 (high) and 278 (low).
    EXPECT_NEAR(f.regimes[0].A, 194.3, 5.0);
    EXPECT_NEAR(f.regimes[1].A, 277.9, 5.0);
    EXPECT_GT(f.boot_vc_inf_err, 0.0);
}

TEST(ScalingFit, NonlinearFitRecoversAKnownLaw) {
    // V^2 = 0.2 + A N^(-1/(3*0.5)), A = 300 and 250: exact data.
    std::vector<RegimeSeries> s{{"a", {}, {}}, {"b", {}, {}}};
    for (double n : kN) {
        s[0].vc.push_back(std::sqrt(0.2 + 300.0 * std::pow(n, -1.0 / 1.5)));
        s[1].vc.push_back(std::sqrt(0.2 + 250.0 * std::pow(n, -1.0 / 1.5)));
    }
    const ScalingFit f = fit_nlls(kN, s, 0);
    ASSERT_TRUE(f.ok) << f.note;
    EXPECT_NEAR(f.vc_inf, std::sqrt(0.2), 1e-6);
    EXPECT_NEAR(f.nu, 0.5, 1e-6);
    EXPECT_NEAR(f.regimes[0].A, 300.0, 1e-3);
    EXPECT_NEAR(f.regimes[1].A, 250.0, 1e-3);
}

TEST(ScalingFit, NonlinearFitOnTable2) {
    const ScalingFit f = fit_nlls(kN, kTable2, 100);
    ASSERT_TRUE(f.ok) << f.note;
    // Recorded in docs/studies.md; here only sanity: V_inf below the smallest V_c, nu positive and finite.
    EXPECT_GT(f.vc_inf, 0.3);
    EXPECT_LT(f.vc_inf, 0.494);
    EXPECT_GT(f.nu, 0.2);
    EXPECT_LT(f.nu, 1.5);
    std::printf(
        "[nlls table2] vc_inf = %.4f +- %.4f km/s, nu = %.4f +- %.4f, A' = %.1f, %.1f; bootstrap sd %.4f, "
        "%.4f\n",
        f.vc_inf, f.vc_inf_err, f.nu, f.nu_err, f.regimes[0].A, f.regimes[1].A, f.boot_vc_inf_err,
        f.boot_nu_err);
}

TEST(ScalingFit, RefusesTooFewSizes) {
    const ScalingFit f = fit_paper({1000, 2000}, {{"a", {1.0, 0.9}, {}}});
    EXPECT_FALSE(f.ok);
}

// A size one regime was not measured at (NaN) leaves that regime's own line to its other sizes and the other
// regime's as it was: each regime's own V_inf and nu equal those of a fit to what it has (to 1e-8: the search
// grid spans (0, min V_c) over all regimes, so it is not the single fit's grid).
TEST(ScalingFit, ARegimeMissingASizeIsFittedOnTheSizesItHas) {
    const double nan = std::nan("");
    std::vector<RegimeSeries> ragged = kTable2;
    ragged[1].vc.back() = nan, ragged[1].err.back() = 0.0;
    const ScalingFit f = fit_paper(kN, ragged, 0);
    ASSERT_TRUE(f.ok) << f.note;
    const std::vector<double> n4(kN.begin(), kN.end() - 1);
    RegimeSeries low4 = kTable2[1];
    low4.vc.pop_back(), low4.err.pop_back();
    const ScalingFit low = fit_paper(n4, {low4}, 0), high = fit_paper(kN, {kTable2[0]}, 0);
    EXPECT_NEAR(f.regimes[0].vc_inf, high.regimes[0].vc_inf, 1e-8);
    EXPECT_NEAR(f.regimes[0].nu, high.regimes[0].nu, 1e-8);
    EXPECT_NEAR(f.regimes[1].vc_inf, low.regimes[0].vc_inf, 1e-8);
    EXPECT_NEAR(f.regimes[1].nu, low.regimes[0].nu, 1e-8);
    EXPECT_GT(f.vc_inf, 0.0);
    EXPECT_LT(f.vc_inf, 0.494);
    const ScalingFit g = fit_nlls(kN, ragged, 0);
    ASSERT_TRUE(g.ok) << g.note;
    EXPECT_NEAR(g.vc_inf, fit_nlls(kN, kTable2, 0).vc_inf, 0.01);
    // Two sizes left are too few for a line.
    ragged[1].vc[3] = nan, ragged[1].vc[2] = nan;
    EXPECT_FALSE(fit_paper(kN, ragged, 0).ok);
}
