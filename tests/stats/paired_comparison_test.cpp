#include "solver/stats/paired_comparison.h"

#include "draws.h"
#include "member_pool.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace snowdem::stats;
using namespace snowdem::stats::testing;

namespace {

constexpr int kStudies = 4000;

/// Share of studies of two identical boards (a and b drawn alike) whose verdict
/// reads a difference.
double false_difference_rate(std::mt19937_64& rng, int n, auto draw) {
    int wrong = 0;
    for (int i = 0; i < kStudies; ++i) {
        const std::vector<double> a = draw(rng, n), b = draw(rng, n);
        const Verdict v = compare_paired(a, b, 0.0).verdict;
        wrong += v == Verdict::greater || v == Verdict::less;
    }
    return double(wrong) / kStudies;
}

}  // namespace

TEST(PairedComparison, DifferenceIntervalAndEffectOfAKnownPair) {
    const std::vector<double> a = {0.40, 0.42, 0.41, 0.43}, b = {0.35, 0.36, 0.37, 0.36};
    const PairedComparison c = compare_paired(a, b, 0.0);
    EXPECT_EQ(c.n, 4);
    EXPECT_NEAR(c.difference, 0.055, 1e-12);  // d = 0.05, 0.06, 0.04, 0.07
    EXPECT_NEAR(c.stddev, std::sqrt(0.0005 / 3), 1e-12);
    EXPECT_NEAR(c.effect_size, 0.055 / std::sqrt(0.0005 / 3), 1e-9);
    EXPECT_GT(c.ci_low, 0);
    EXPECT_EQ(c.verdict, Verdict::greater);
    EXPECT_EQ(c.members, 4);  // resolved: the members it took
    EXPECT_EQ(compare_paired(b, a, 0.0).verdict, Verdict::less);
}

TEST(PairedComparison, EquivalentWhenTheWholeIntervalIsInsideTheMargin) {
    const std::vector<double> a = {1.00, 1.01, 0.99, 1.00, 1.01, 0.99}, b = {1.00, 1.00, 1.00, 1.00, 1.00, 1.00};
    EXPECT_EQ(compare_paired(a, b, 0.05).verdict, Verdict::equivalent);
    EXPECT_EQ(compare_paired(a, b, 0.0).verdict, Verdict::unresolved);
    EXPECT_EQ(compare_paired(a, b, 0.005).verdict, Verdict::unresolved);  // the interval reaches past 0.005
}

TEST(PairedComparison, UnresolvedNamesTheMembersAPowerEstimateWants) {
    const std::vector<double> b = {0.0, 0.0, 0.0, 0.0};
    const std::vector<double> weak = {0.9, -0.3, 0.1, 0.4};
    const PairedComparison u = compare_paired(weak, b, 0.0);
    ASSERT_EQ(u.verdict, Verdict::unresolved);
    ASSERT_TRUE(u.members.has_value());
    EXPECT_GT(*u.members, 4);
    EXPECT_EQ(*u.members, *members_for_power(std::fabs(u.difference), u.stddev, 0.95, 0.8, 5));
}

TEST(PairedComparison, NoMemberCountResolvesNoDifferenceWithoutAMargin) {
    const std::vector<double> a = {1, 2, 3}, b = {2, 1, 3};  // differences -1, 1, 0
    const PairedComparison c = compare_paired(a, b, 0.0);
    EXPECT_EQ(c.verdict, Verdict::unresolved);
    EXPECT_FALSE(c.members.has_value());
    EXPECT_TRUE(compare_paired(a, b, 1.0).members.has_value());  // equivalence can be reached
}

TEST(PairedComparison, PairsOnlyMembersFiniteOnBothBoards) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const std::vector<double> a = {1, nan, 3, 4}, b = {0, 1, nan, 1};
    EXPECT_EQ(compare_paired(a, b, 0.0).n, 2);
    const std::vector<double> short_b = {0, 1};
    EXPECT_THROW(compare_paired(a, short_b, 0.0), std::invalid_argument);
}

// The estimate is the smallest count with 80 % power: simulated, its count
// resolves at least 80 % of studies of a true difference and one member
// fewer resolves under 80 % (the central-t estimate is within a couple of
// percent of the exact, non-central power: the slack below).
TEST(PairedComparison, PowerEstimateIsTheSmallestCountWithEightyPercentPower) {
    const auto power = [](double effect, int n) {
        std::mt19937_64 rng(5 + n);
        int resolved = 0;
        for (int i = 0; i < kStudies; ++i) {
            const std::vector<double> a = normal_draw(rng, n, effect, 1.0), b(n, 0.0);
            resolved += compare_paired(a, b, 0.0).verdict == Verdict::greater;
        }
        return double(resolved) / kStudies;
    };
    for (double effect : {0.5, 1.0, 2.0}) {
        const int n = *members_for_power(effect, 1.0, 0.95, 0.8, 2);
        EXPECT_GE(power(effect, n), 0.80 - 0.02) << "effect " << effect << ", " << n << " members";
        EXPECT_LT(power(effect, n - 1), 0.80 + 0.02) << "effect " << effect << ", " << n - 1 << " members";
    }
}

// Two identical boards read greater or less in at most 5 % of studies, within
// three binomial standard errors of the count.
TEST(PairedComparison, IdenticalBoardsReadADifferenceInAtMostFivePercentOfStudies) {
    std::mt19937_64 rng(7);
    for (int n : {3, 4, 8}) {
        const double rate = false_difference_rate(rng, n, [](auto& r, int k) { return normal_draw(r, k, 0.36, 0.012); });
        EXPECT_LE(rate, 0.05 + three_se(0.05, kStudies)) << n << " members";
        EXPECT_GE(rate, 0.05 - three_se(0.05, kStudies)) << n << " members: the test should not be conservative either";
    }
}

TEST(PairedComparison, IdenticalBoardsOnResampledRealMembersReadADifferenceAtMostFivePercent) {
    std::mt19937_64 rng(8);
    for (const char* board : {"straight", "R15", "R10", "R5"})
        for (const char* metric : {"final_lateral_m", "max_abs_force_Y_N", "mean_attack_angle_deg"}) {
            const std::vector<double> pool = member_pool(board, metric);
            ASSERT_FALSE(pool.empty()) << board << " " << metric;
            for (int n : {4, 8}) {
                const double rate = false_difference_rate(rng, n, [&](auto& r, int k) { return resample(r, pool, k); });
                EXPECT_LE(rate, 0.05 + three_se(0.05, kStudies)) << board << " " << metric << ", " << n << " members";
            }
        }
}
