/** @file
 *  @brief StaggeredAllocator: large arrays start on distinct cache lines of a page, and keep their data. */
#include "core/staggered_allocator.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <set>
#include <vector>

#include "core/particles.hpp"

namespace fragsph {
namespace {

std::size_t line_in_page(const void* p) {
    return (reinterpret_cast<std::uintptr_t>(p) % 4096) / 64;
}

// The property the constitutive update needs: 64 arrays allocated one after another, each 64-byte aligned,
// start on 64 different lines of a page (with malloc's mmap they would all start at byte 16 of one).
TEST(StaggeredAllocator, SuccessiveArraysStartOnDistinctLinesOfAPage) {
    std::vector<StaggeredVector<double>> arrays;
    for (int k = 0; k < 64; ++k) arrays.emplace_back(20000, 1.0);  // 160 kB each: glibc would mmap them
    std::set<std::size_t> lines;
    for (const auto& a : arrays) {
        EXPECT_EQ(reinterpret_cast<std::uintptr_t>(a.data()) % 64, 0u);
        lines.insert(line_in_page(a.data()));
    }
    EXPECT_EQ(lines.size(), 64u);
}

TEST(StaggeredAllocator, ArraysKeepTheirDataThroughGrowthAndCopies) {
    StaggeredVector<double> a;
    for (int i = 0; i < 100000; ++i) a.push_back(0.5 * i);  // reallocates through both size classes
    StaggeredVector<double> b = a;
    b.resize(300);      // the copy stays; shrinking keeps the block
    b.shrink_to_fit();  // below a page: operator new
    ASSERT_EQ(a.size(), 100000u);
    for (int i = 0; i < 100000; ++i) ASSERT_EQ(a[static_cast<std::size_t>(i)], 0.5 * i);
    for (int i = 0; i < 300; ++i) ASSERT_EQ(b[static_cast<std::size_t>(i)], 0.5 * i);
}

// The particles' arrays of a run at N = 17269 spread over the lines of a page: at most a few share one.
TEST(StaggeredAllocator, ParticleArraysSpreadOverThePage) {
    Particles P;
    P.keeps_corr = true;
    P.resize(17269);
    std::vector<const double*> starts{P.rho.data(),  P.e.data(),  P.p.data(),     P.cs.data(),
                                      P.drho.data(), P.de.data(), P.eps_p.data(), P.eps_rate.data()};
    for (int c = 0; c < 6; ++c) starts.push_back(P.S.c[c].data()), starts.push_back(P.dS.c[c].data());
    for (int c = 0; c < 9; ++c) starts.push_back(P.L.c[c].data()), starts.push_back(P.corr.c[c].data());
    std::vector<int> per_line(64, 0);
    for (const double* s : starts) ++per_line[line_in_page(s)];
    for (int k = 0; k < 64; ++k) EXPECT_LE(per_line[static_cast<std::size_t>(k)], 2) << "line " << k;
}

}  // namespace
}  // namespace fragsph
