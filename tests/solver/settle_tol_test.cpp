/** @file
 *  @brief The automatic stop with a tolerance (run.settle_tol): the test by hand. A census counts as
 *  unchanged while its largest fraction and (M2/M1)/m_tot stay within tol (relative) of the reference, the
 *  moment measured against at least one particle's fraction 1/N. */
#include <gtest/gtest.h>

#include "solver/run_loop.hpp"

using namespace fragsph;

namespace {
Census census(double largest, double m2) {
    Census c;
    c.largest_fraction = largest, c.m2_over_m1 = m2;
    return c;
}
}  // namespace

TEST(SettleTol, WithinTheToleranceOfTheReferenceByHand) {
    const Census ref = census(0.40, 0.0300);
    const double tol = 0.01, one = 1.0 / 1839.0;
    // 0.40 +- 0.004 and 0.0300 +- 0.0003 are inside; one step beyond either is outside.
    EXPECT_TRUE(census_within_tol(ref, census(0.4039, 0.0302), tol, one));
    EXPECT_TRUE(census_within_tol(ref, census(0.3961, 0.0298), tol, one));
    EXPECT_FALSE(census_within_tol(ref, census(0.4041, 0.0300), tol, one));
    EXPECT_FALSE(census_within_tol(ref, census(0.3959, 0.0300), tol, one));
    EXPECT_FALSE(census_within_tol(ref, census(0.40, 0.03031), tol, one));
    EXPECT_FALSE(census_within_tol(ref, census(0.40, 0.02969), tol, one));
}

TEST(SettleTol, AFirstSplinterFromAWholeBodyIsAChange) {
    // A whole body: largest 1, M2/M1 = 0. A splinter of one particle in 1839 moves the largest fraction by
    // 1/1839 = 5.4e-4 (inside 1 %), but M2/M1 from 0 to 1/1839: against the floor 1/N that is a change of
    // 100 %, so the stop waits.
    const double one = 1.0 / 1839.0;
    EXPECT_FALSE(census_within_tol(census(1.0, 0.0), census(1.0 - one, one), 0.01, one));
    EXPECT_TRUE(census_within_tol(census(1.0, 0.0), census(1.0, 0.0), 0.01, one));
}
