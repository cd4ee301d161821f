/** @file
 *  @brief BalancedBlocks: the blocks tile [0, n) whatever the times, and move towards equal times. */
#include "core/balanced_blocks.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <vector>

namespace fragsph {
namespace {

// One pass of a loop over [0, n) on nt threads whose particle i costs cost[i] "seconds" (recorded as the
// thread's time), then the rebalance; returns the threads' blocks as [i0, i1) pairs.
std::vector<std::pair<std::size_t, std::size_t>> pass(BalancedBlocks& b, std::size_t n, int nt,
                                                      const std::vector<double>& cost) {
    std::vector<std::pair<std::size_t, std::size_t>> blocks(static_cast<std::size_t>(nt));
#pragma omp parallel num_threads(nt)
    {
        const auto blk = b.block(n);
        double s = 0.0;
        for (std::size_t i = blk.first; i < blk.second; ++i) s += cost[i];
        b.record(s);
        blocks[static_cast<std::size_t>(omp_get_thread_num())] = blk;
    }
    b.rebalance();
    return blocks;
}

TEST(BalancedBlocks, BlocksTileTheRangeAndStartEqual) {
    const int nt = std::min(omp_get_max_threads(), 4);
    const std::size_t n = 1001;
    std::vector<double> cost(n, 1.0);
    BalancedBlocks b;
    const auto blocks = pass(b, n, nt, cost);
    ASSERT_EQ(blocks.size(), static_cast<std::size_t>(nt));
    EXPECT_EQ(blocks.front().first, 0u);
    EXPECT_EQ(blocks.back().second, n);
    for (std::size_t t = 1; t < blocks.size(); ++t) EXPECT_EQ(blocks[t].first, blocks[t - 1].second);
    for (std::size_t t = 0; t < blocks.size(); ++t)  // thread_block's equal split
        EXPECT_EQ(blocks[t].first, n * t / static_cast<std::size_t>(nt));
}

TEST(BalancedBlocks, UnevenCostIsEvenedOutByTheMeasuredTimes) {
    // The first quarter of the particles costs 10 times the rest (a plastic zone at one end).
    const std::size_t n = 4000;
    std::vector<double> cost(n, 1.0);
    for (std::size_t i = 0; i < n / 4; ++i) cost[i] = 10.0;
    double total = 0.0;
    for (double c : cost) total += c;
    BalancedBlocks b;
    std::vector<std::pair<std::size_t, std::size_t>> blocks;
    for (int k = 0; k < 30; ++k) blocks = pass(b, n, 2, cost);
    double first = 0.0;
    for (std::size_t i = blocks[0].first; i < blocks[0].second; ++i) first += cost[i];
    // Exact balance is 0.5 of the total; the damped steps get within 2 % in 30 passes.
    EXPECT_NEAR(first / total, 0.5, 0.02);
    EXPECT_EQ(blocks[0].second, blocks[1].first);
    EXPECT_EQ(blocks[1].second, n);
}

TEST(BalancedBlocks, ANewSizeStartsFromEqualBlocks) {
    const std::size_t n = 4000;
    std::vector<double> cost(n, 1.0);
    for (std::size_t i = 0; i < n / 2; ++i) cost[i] = 5.0;
    BalancedBlocks b;
    for (int k = 0; k < 5; ++k) pass(b, n, 2, cost);
    std::vector<double> cost2(n / 2, 1.0);
    const auto blocks = pass(b, n / 2, 2, cost2);
    EXPECT_EQ(blocks[0].second, n / 4);
    EXPECT_EQ(blocks[1].second, n / 2);
}

}  // namespace
}  // namespace fragsph
