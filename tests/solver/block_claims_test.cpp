// How the threads of a pass share its blocks (solver/block_claims.h).
#include "solver/block_claims.h"

#include <gtest/gtest.h>

#include <omp.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

namespace snowdem {
namespace {

std::vector<double> shares(const std::vector<solver::BlockEnd>& ends) {
    std::vector<double> out;
    for (const solver::BlockEnd& e : ends) out.push_back(double(e.num) / double(e.den));
    return out;
}

TEST(BlockClaims, EqualBlocksEndAtEqualShares) {
    EXPECT_EQ(shares(solver::equal_block_ends(4)), (std::vector<double>{0.25, 0.5, 0.75, 1.0}));
    EXPECT_EQ(shares(solver::equal_block_ends(1)), std::vector<double>{1.0});
    // a fraction t / blocks, so a split's target is total * t / blocks as before
    const std::vector<solver::BlockEnd> three = solver::equal_block_ends(3);
    ASSERT_EQ(three.size(), 3u);
    EXPECT_EQ(three[1].num, 2);
    EXPECT_EQ(three[1].den, 3);
}

TEST(BlockClaims, TwoEndedBlocksHalveTowardsTheMiddle) {
    const std::vector<double> ends = shares(solver::two_ended_block_ends());
    ASSERT_EQ(ends.size(), 12u);
    EXPECT_EQ(ends.back(), 1.0);
    std::vector<double> size;
    double before = 0;
    for (double e : ends) size.push_back(e - before), before = e;
    EXPECT_DOUBLE_EQ(size.front(), 0.25);
    for (std::size_t k = 0; k < size.size(); ++k) EXPECT_NEAR(size[k], size[size.size() - 1 - k], 1e-15) << k;
    for (std::size_t k = 0; k < 4; ++k) EXPECT_DOUBLE_EQ(size[k + 1], size[k] / 2) << k;  // halving
    EXPECT_DOUBLE_EQ(size[5], size[6]);  // the two in the middle
    EXPECT_DOUBLE_EQ(size[5], 1.0 / 64);
}

TEST(BlockClaims, TheTwoEndsMeetAndEachBlockGoesOnce) {
    solver::BlockClaims claims(7);
    EXPECT_EQ(claims.next(true), 0);
    EXPECT_EQ(claims.next(false), 6);
    EXPECT_EQ(claims.next(false), 5);
    EXPECT_EQ(claims.next(true), 1);
    EXPECT_EQ(claims.next(true), 2);
    EXPECT_EQ(claims.next(false), 4);
    EXPECT_EQ(claims.next(true), 3);
    EXPECT_EQ(claims.next(true), -1);
    EXPECT_EQ(claims.next(false), -1);
    solver::BlockClaims none(0);
    EXPECT_EQ(none.next(true), -1);
}

// Two threads, one of them slow: every block is visited exactly once, the
// first thread's from the front and the second's from the back, and the
// two runs of blocks meet (each thread's blocks are contiguous).
TEST(BlockClaims, TwoThreadsTakeEveryBlockOnceFromTheirEnds) {
    constexpr int kBlocks = 12;
    for (int round = 0; round < 3; ++round) {
        std::vector<std::atomic<int>> visits(kBlocks);
        std::vector<int> owner(kBlocks, -1);
        solver::BlockClaims claims(kBlocks);
        const int slow = round - 1;  // round 0: neither thread slowed; 1: the first; 2: the second
        int threads = 0;
#pragma omp parallel num_threads(2)
        {
#pragma omp single
            threads = omp_get_num_threads();
            solver::for_claimed_blocks(claims, [&](int t) {
                ++visits[t];
                owner[t] = omp_get_thread_num();
                if (omp_get_thread_num() == slow) std::this_thread::sleep_for(std::chrono::milliseconds(2));
            });
        }
        if (threads != 2) GTEST_SKIP() << "no second thread";
        for (int t = 0; t < kBlocks; ++t) EXPECT_EQ(visits[t].load(), 1) << "round " << round << " block " << t;
        // thread 0 holds a prefix, thread 1 the rest
        int k = 0;
        while (k < kBlocks && owner[k] == 0) ++k;
        for (int t = k; t < kBlocks; ++t) EXPECT_EQ(owner[t], 1) << "round " << round << " block " << t;
    }
}

// Any other count of threads: block t to thread t mod threads, as before.
TEST(BlockClaims, OtherThreadCountsTakeBlocksInTurn) {
    constexpr int kBlocks = 7;
    std::vector<int> owner(kBlocks, -1);
    solver::BlockClaims claims(kBlocks);
    int threads = 0;
#pragma omp parallel num_threads(3)
    {
#pragma omp single
        threads = omp_get_num_threads();
        solver::for_claimed_blocks(claims, [&](int t) { owner[t] = omp_get_thread_num(); });
    }
    if (threads == 2) GTEST_SKIP() << "the runtime gave two threads: the two-ended path (tested above)";
    for (int t = 0; t < kBlocks; ++t) EXPECT_EQ(owner[t], t % threads) << t;
}

}  // namespace
}  // namespace snowdem
