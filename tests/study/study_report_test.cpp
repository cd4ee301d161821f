/** @file
 *  @brief The study report's verdicts on hand-made ensembles: a peak that every bootstrap resample finds is
 *  resolved; a flat, scattered M_avr is not; velocities short of the ensemble size are listed. */
#include <gtest/gtest.h>

#include "study/study_report.hpp"

using namespace fragsph;

namespace {
StudyConfig config() {
    StudyConfig sc;
    sc.members = 4;
    sc.links = {1.5};
    sc.eps0 = {1.0};
    sc.regime_names = {"high"};
    sc.bootstrap = 400;
    return sc;
}

/// One series at 0.80-0.88 km/s (20 m/s) whose members at velocity k have the given M2/M1 values.
SeriesData series(const std::vector<std::vector<double>>& m2m1) {
    SeriesData sd;
    sd.series.label = "D3mm_high", sd.series.N = 1839, sd.series.diameter = 3e-3, sd.series.eps0 = 1.0;
    for (std::size_t k = 0; k < m2m1.size(); ++k) {
        sd.velocities.push_back(800.0 + 20.0 * static_cast<double>(k));
        std::vector<std::vector<MemberResult>> members;
        for (double x : m2m1[k]) members.push_back({MemberResult{x, {0.5, x}, 0.5}});
        sd.members.push_back(members);
    }
    return sd;
}
}  // namespace

TEST(StudyReport, APeakEveryResampleFindsIsResolved) {
    // The middle velocity's smallest member (0.09) exceeds every other velocity's largest (0.032), so
    // every resample's argmax is 0.84 km/s and the interval is that one point.
    const auto rep = study_report(config(),
                                  {series({{0.010, 0.011, 0.012, 0.009},
                                           {0.020, 0.022, 0.018, 0.021},
                                           {0.100, 0.110, 0.090, 0.105},
                                           {0.030, 0.032, 0.028, 0.031},
                                           {0.010, 0.012, 0.011, 0.010}})},
                                  {});
    const auto& l = rep["series"][0]["links"][0];
    EXPECT_DOUBLE_EQ(l["vc"].get<double>(), 840.0);
    EXPECT_NEAR(l["mavr"][2].get<double>(), 0.10125, 1e-15);  // (0.1 + 0.11 + 0.09 + 0.105) / 4
    EXPECT_DOUBLE_EQ(l["vc_lo"].get<double>(), 840.0);
    EXPECT_DOUBLE_EQ(l["vc_hi"].get<double>(), 840.0);
    EXPECT_TRUE(l["vc_resolved"].get<bool>());
    EXPECT_FALSE(l["vc_at_edge"].get<bool>());
    EXPECT_FALSE(l.contains("short_of_members"));
    EXPECT_TRUE(rep["table2"][0]["vc_high_resolved"].get<bool>());
    EXPECT_EQ(table2_md(rep).find('*'), std::string::npos);
}

TEST(StudyReport, AFlatScatteredCurveIsNotResolved) {
    // The same four values at every velocity (the middle one 0.001 higher in one member): the full
    // ensemble's maximum is in the middle, but a resample's argmax is any of the five velocities, so the
    // 2.5-97.5 % interval runs from end to end.
    const std::vector<double> flat{0.02, 0.12, 0.05, 0.08};
    const auto rep =
        study_report(config(), {series({flat, flat, {0.021, 0.12, 0.05, 0.08}, flat, flat})}, {});
    const auto& l = rep["series"][0]["links"][0];
    EXPECT_DOUBLE_EQ(l["vc"].get<double>(), 840.0);
    EXPECT_FALSE(l["vc_at_edge"].get<bool>());
    EXPECT_DOUBLE_EQ(l["vc_lo"].get<double>(), 800.0);
    EXPECT_DOUBLE_EQ(l["vc_hi"].get<double>(), 880.0);
    EXPECT_FALSE(l["vc_resolved"].get<bool>());
    EXPECT_FALSE(rep["table2"][0]["vc_high_resolved"].get<bool>());
    const std::string md = table2_md(rep);
    EXPECT_NE(md.find("0.840±"), std::string::npos);
    EXPECT_NE(md.find("* not resolved"), std::string::npos);
}

TEST(StudyReport, VelocitiesShortOfTheEnsembleAreListed) {
    const auto rep = study_report(config(),
                                  {series({{0.010, 0.011, 0.012, 0.009},
                                           {0.020, 0.022, 0.018},
                                           {0.100, 0.110, 0.090, 0.105},
                                           {0.030, 0.032},
                                           {0.010, 0.012, 0.011, 0.010}})},
                                  {});
    const auto& l = rep["series"][0]["links"][0];
    ASSERT_TRUE(l.contains("short_of_members"));
    EXPECT_EQ(l["short_of_members"], nlohmann::json({820.0, 860.0}));
    EXPECT_EQ(l["members"], nlohmann::json({4, 3, 4, 2, 4}));
}

TEST(StudyReport, TheFitNamesTheUnresolvedValuesItUses) {
    // Three sizes; the largest has the flat curve of the test above, so its V_c enters the fit unresolved.
    const std::vector<double> flat{0.02, 0.12, 0.05, 0.08};
    std::vector<SeriesData> data;
    const std::size_t N[] = {1839, 4385, 8385};
    for (std::size_t s = 0; s < 3; ++s) {
        data.push_back(s < 2 ? series({{0.010, 0.011, 0.012, 0.009},
                                       {0.100, 0.110, 0.090, 0.105},
                                       {0.020, 0.022, 0.018, 0.021},
                                       {0.030, 0.032, 0.028, 0.031},
                                       {0.010, 0.012, 0.011, 0.010}})
                             : series({flat, flat, {0.021, 0.12, 0.05, 0.08}, flat, flat}));
        data.back().series.size_index = s, data.back().series.N = N[s];
    }
    const auto rep = study_report(config(), data, {});
    ASSERT_TRUE(rep.contains("fit"));
    EXPECT_EQ(rep["fit"]["unresolved"], nlohmann::json({"N = 8385 vc_high"}));
}
