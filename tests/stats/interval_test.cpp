#include "solver/stats/interval.h"

#include "draws.h"
#include "member_pool.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace snowdem::stats;
using namespace snowdem::stats::testing;

namespace {

constexpr int kDraws = 4000;

double coverage(std::mt19937_64& rng, int n, auto draw, double truth) {
    int covered = 0;
    for (int i = 0; i < kDraws; ++i) {
        const std::vector<double> v = draw(rng, n);
        const MeanInterval m = mean_interval(v);
        covered += m.ci_low <= truth && truth <= m.ci_high;
    }
    return double(covered) / kDraws;
}

}  // namespace

TEST(MeanInterval, MeanSpreadAndHalfWidthOfAKnownSample) {
    const std::vector<double> v = {1, 2, 3, 4};
    const MeanInterval m = mean_interval(v);
    EXPECT_EQ(m.n, 4);
    EXPECT_DOUBLE_EQ(m.mean, 2.5);
    EXPECT_NEAR(m.stddev, std::sqrt(5.0 / 3.0), 1e-15);
    // t_{0.975, 3} = 3.182446305 (table), half-width t * sd / 2
    EXPECT_NEAR(m.ci_high - m.mean, 3.182446305 * std::sqrt(5.0 / 3.0) / 2, 1e-8);
    EXPECT_NEAR(m.mean - m.ci_low, m.ci_high - m.mean, 1e-12);
}

TEST(MeanInterval, LeavesNonFiniteValuesOut) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const std::vector<double> v = {1, nan, 3, std::numeric_limits<double>::infinity()};
    const MeanInterval m = mean_interval(v);
    EXPECT_EQ(m.n, 2);
    EXPECT_DOUBLE_EQ(m.mean, 2);
}

TEST(MeanInterval, OneMemberHasNoInterval) {
    const std::vector<double> v = {0.3};
    const MeanInterval m = mean_interval(v);
    EXPECT_EQ(m.n, 1);
    EXPECT_TRUE(std::isinf(m.ci_low) && std::isinf(m.ci_high));
}

// 95 % +- 2 % over 4000 draws (the binomial se is 0.34 %).
TEST(MeanInterval, CoversTheTrueMeanOfNormalDraws95PercentOfTheTime) {
    std::mt19937_64 rng(11);
    for (int n : {3, 4, 8, 20}) {
        const double c = coverage(rng, n, [](auto& r, int k) { return normal_draw(r, k, 0.37, 0.013); }, 0.37);
        EXPECT_NEAR(c, 0.95, 0.02) << n << " members";
    }
}

// The real members are lumpy and skewed; the difference of two boards'
// members, which is what a study compares, covers its truth as well.
TEST(MeanInterval, CoversTheTrueDifferenceOfResampledRealMembers) {
    std::mt19937_64 rng(12);
    for (const char* metric : {"final_lateral_m", "max_abs_force_Y_N", "mean_attack_angle_deg"}) {
        const std::vector<double> a = member_pool("R5", metric), b = member_pool("R10", metric);
        ASSERT_FALSE(a.empty() || b.empty()) << metric;
        const double truth = mean_of(a) - mean_of(b);
        for (int n : {4, 8}) {
            const double c = coverage(
                rng, n,
                [&](auto& r, int k) {
                    std::vector<double> x = resample(r, a, k), y = resample(r, b, k);
                    for (int i = 0; i < k; ++i) x[i] -= y[i];
                    return x;
                },
                truth);
            EXPECT_NEAR(c, 0.95, 0.02) << metric << ", " << n << " members";
        }
    }
}
