#include "solver/stats/sequential_plan.h"

#include "solver/stats/paired_comparison.h"

#include "draws.h"
#include "member_pool.h"

#include <gtest/gtest.h>

using namespace snowdem::stats;
using namespace snowdem::stats::testing;

namespace {

constexpr int kStudies = 4000;

struct Outcome {
    double false_difference = 0;  ///< share of studies that stopped on greater or less
    double covered = 0;           ///< share whose interval at the stop held the true difference (0)
};

/// Identical boards: members added look by look until the comparison is
/// resolved (or the plan's last look), each look's interval at `level`.
Outcome optional_stopping(std::mt19937_64& rng, const SequentialPlan& plan, double level, auto draw) {
    const std::vector<int> looks = look_members(plan);
    int wrong = 0, covered = 0;
    for (int s = 0; s < kStudies; ++s) {
        const std::vector<double> a = draw(rng, plan.max_members), b = draw(rng, plan.max_members);
        PairedComparison c;
        for (int n : looks) {
            c = compare_paired(std::span(a).first(n), std::span(b).first(n), 0.0, level);
            if (c.verdict != Verdict::unresolved) break;
        }
        wrong += c.verdict == Verdict::greater || c.verdict == Verdict::less;
        covered += c.ci_low <= 0 && 0 <= c.ci_high;
    }
    return {double(wrong) / kStudies, double(covered) / kStudies};
}

}  // namespace

TEST(SequentialPlan, LooksStepFromTheMinimumToTheMaximum) {
    EXPECT_EQ(look_members({4, 12, 2}), (std::vector<int>{4, 6, 8, 10, 12}));
    EXPECT_EQ(look_members({4, 11, 3}), (std::vector<int>{4, 7, 10, 11}));
    EXPECT_EQ(look_members({4, 4, 1}), (std::vector<int>{4}));
    EXPECT_DOUBLE_EQ(per_look_level({4, 4, 1}), 0.95);
    EXPECT_NEAR(per_look_level({4, 12, 2}), 0.99, 1e-15);
    EXPECT_THROW(look_members({1, 4, 1}), std::invalid_argument);
    EXPECT_THROW(look_members({4, 3, 1}), std::invalid_argument);
}

// Without the correction, stopping at the first resolved look reads a
// difference between identical boards far more often than 5 %: the reason
// the plan exists (and proof this harness can see an inflated rate).
TEST(SequentialPlan, NaiveRepeatedLooksInflateTheErrorRate) {
    std::mt19937_64 rng(21);
    const Outcome o = optional_stopping(rng, {4, 16, 1}, 0.95, [](auto& r, int k) { return normal_draw(r, k, 0, 1); });
    EXPECT_GT(o.false_difference, 0.05 + three_se(0.05, kStudies));
}

TEST(SequentialPlan, OptionalStoppingKeepsTheErrorRateOnNormalDraws) {
    std::mt19937_64 rng(22);
    for (const SequentialPlan plan : {SequentialPlan{4, 16, 1}, SequentialPlan{4, 8, 2}, SequentialPlan{2, 20, 3}}) {
        const Outcome o = optional_stopping(rng, plan, per_look_level(plan),
                                            [](auto& r, int k) { return normal_draw(r, k, 0.36, 0.012); });
        EXPECT_LE(o.false_difference, 0.05 + three_se(0.05, kStudies)) << plan.min_members << ".." << plan.max_members;
        EXPECT_GE(o.covered, 0.95 - 0.02) << plan.min_members << ".." << plan.max_members;
    }
}

TEST(SequentialPlan, OptionalStoppingKeepsTheErrorRateOnResampledRealMembers) {
    std::mt19937_64 rng(23);
    const SequentialPlan plan{4, 16, 2};
    for (const char* board : {"straight", "R10", "R5"})
        for (const char* metric : {"final_lateral_m", "max_abs_force_Y_N", "mean_attack_angle_deg"}) {
            const std::vector<double> pool = member_pool(board, metric);
            ASSERT_FALSE(pool.empty());
            const Outcome o = optional_stopping(rng, plan, per_look_level(plan),
                                                [&](auto& r, int k) { return resample(r, pool, k); });
            EXPECT_LE(o.false_difference, 0.05 + three_se(0.05, kStudies)) << board << " " << metric;
        }
}
