/** @file
 *  @brief Friends-of-friends on hand-made particle sets and census numbers computed by hand. */
#include <gtest/gtest.h>

#include "analysis/fragments.hpp"
#include "solver/initial_state.hpp"

using namespace fragsph;

TEST(Fragments, ClustersByLinkLength) {
    // A 2x2x2 cube (spacing 1), a pair (spacing 1.4) and a single particle, far apart; link 1.5.
    std::vector<Vec3> pts;
    for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j)
            for (int k = 0; k < 2; ++k) pts.emplace_back(i, j, k);
    pts.emplace_back(10, 0, 0);
    pts.emplace_back(11.4, 0, 0);
    pts.emplace_back(-10, 5, 5);
    Particles P = make_particles(pts, 1.0, 1.0, Vec3::Zero());
    for (std::size_t i = 0; i < P.n_real; ++i) P.v.set(i, Vec3(static_cast<double>(i), 0, 0));
    const FragmentCatalog cat = find_fragments(P, 1.5);
    ASSERT_EQ(cat.fragments.size(), 3u);
    EXPECT_EQ(cat.fragments[0].particles, 8u);
    EXPECT_EQ(cat.fragments[1].particles, 2u);
    EXPECT_EQ(cat.fragments[2].particles, 1u);
    EXPECT_NEAR(cat.fragments[0].com.x(), 0.5, 1e-14);
    EXPECT_NEAR(cat.fragments[1].velocity.x(), 8.5, 1e-14);  // mean of particles 8 and 9
    EXPECT_EQ(cat.label[9], 1u);
    EXPECT_EQ(cat.label[10], 2u);
    // Link 1.3 splits the pair.
    EXPECT_EQ(find_fragments(P, 1.3).fragments.size(), 4u);
}

TEST(Census, MomentsWithoutTheLargestByHand) {
    // Masses 6, 3, 1 of m_tot 10: M1 = 4, M2 = 10, M2/M1 = 2.5, / m_tot = 0.25 (paper eq. 2).
    const Census c = census_of({6.0, 3.0, 1.0}, 10.0);
    EXPECT_EQ(c.n_fragments, 3u);
    EXPECT_DOUBLE_EQ(c.largest_fraction, 0.6);
    EXPECT_DOUBLE_EQ(c.m2_over_m1, 0.25);
    // One fragment: no moments left.
    EXPECT_DOUBLE_EQ(census_of({10.0}, 10.0).m2_over_m1, 0.0);
    // Equal halves: one excluded, the other alone: M2/M1 = 5 -> 0.5.
    EXPECT_DOUBLE_EQ(census_of({5.0, 5.0}, 10.0).m2_over_m1, 0.5);
}
