// The study's comparisons, looks and sweep responses over made-up runs:
// the statistics are tested in tests/stats; these test the wiring.
#include "solver/study.h"
#include "solver/sweep_response.h"

#include <gtest/gtest.h>

#include <cmath>

namespace snowdem::solver {
namespace {

RunRecord run(const std::string& board, int bed, double final_y_m, double force_N = 50, double attack_deg = -5) {
    RunRecord r;
    r.board_name = board;
    r.bed_index = bed;
    r.summary.final_lateral_m = final_y_m;
    r.summary.max_abs_force_Y_N = force_N;
    r.summary.mean_attack_angle_rad = attack_deg * 3.14159265358979323846 / 180;
    r.summary.turn_radius_m = std::nan("");
    return r;
}

Study three_boards(int beds) {
    Study s;
    s.bed_count = beds;
    s.compare.max_bed_count = 0;  // a fixed study unless a test adds beds
    s.boards.resize(3);
    s.boards[0].name = "R15";
    s.boards[1].name = "R10";
    s.boards[2].name = "R5";
    return s;
}

TEST(StudyComparison, DefaultPairsAreEachBoardAgainstTheOneBefore) {
    const auto pairs = compared_pairs(three_boards(4));
    ASSERT_EQ(pairs.size(), 2u);
    EXPECT_EQ(pairs[0].a, "R10");
    EXPECT_EQ(pairs[0].b, "R15");
    EXPECT_EQ(pairs[1].a, "R5");
}

TEST(StudyComparison, PairsBedByBedAndJudgesEachMetric) {
    const Study s = three_boards(4);
    std::vector<RunRecord> runs;
    const double r15[] = {0.30, 0.31, 0.29, 0.30}, r10[] = {0.34, 0.36, 0.33, 0.35};
    for (int k = 0; k < 4; ++k) {
        runs.push_back(run("R15", k, r15[k]));
        runs.push_back(run("R10", k, r10[k], 50));
        runs.push_back(run("R5", k, r10[k] + 0.001 * (k % 2 ? 1 : -1)));
    }
    const auto c = compare_boards(s, runs);
    const auto find = [&](const std::string& a, std::string_view metric) {
        for (const auto& x : c)
            if (x.a == a && x.metric == metric) return x;
        ADD_FAILURE() << a << " " << metric;
        return MetricComparison{};
    };
    const auto y = find("R10", "final_lateral_m");
    EXPECT_EQ(y.b, "R15");
    EXPECT_EQ(y.result.n, 4);
    EXPECT_NEAR(y.result.difference, 0.045, 1e-12);
    EXPECT_EQ(y.result.verdict, stats::Verdict::greater);
    EXPECT_EQ(find("R5", "final_lateral_m").result.verdict, stats::Verdict::equivalent);  // +-1 mm inside 5 mm
    EXPECT_EQ(find("R10", "max_abs_force_Y_N").result.verdict, stats::Verdict::equivalent);
    EXPECT_EQ(find("R10", "turn_radius_m").result.n, 0);  // absent on every bed
    EXPECT_TRUE(decided(s.compare, c));
}

// Final Y apart on every bed, the attack angle noise: deciding on final Y
// alone (the default) stops the study; with the attack angle among
// compare.decide_on it goes on.
TEST(StudyComparison, OnlyTheDecideOnMetricsStopAStudy) {
    Study s = three_boards(4);
    s.compare.max_bed_count = 8;
    s.compare.bed_step = 1;
    EXPECT_EQ(s.compare.decide_on, std::vector<std::string>{"final_lateral_m"});
    s.compare.decide_on = {"final_lateral_m", "max_abs_force_Y_N", "mean_attack_angle_deg"};
    std::vector<RunRecord> runs;
    const double noise_deg[] = {-3, 4, -6, 2};
    for (int k = 0; k < 4; ++k) {
        runs.push_back(run("R15", k, 0.30 + 0.01 * k, 50, -5));
        runs.push_back(run("R10", k, 0.35 + 0.01 * k + 0.001 * (k % 2), 50, -5 + noise_deg[k]));
        runs.push_back(run("R5", k, 0.40 + 0.01 * k - 0.001 * (k % 2), 50, -5 - noise_deg[k]));
    }
    const auto c = compare_boards(s, runs);
    EXPECT_FALSE(decided(s.compare, c));
    EXPECT_EQ(next_bed_count(s, 4, c), 5);
    s.compare.decide_on = {"final_lateral_m"};
    EXPECT_TRUE(decided(s.compare, c));
    EXPECT_EQ(next_bed_count(s, 4, c), 0);
    s.compare.decide_on = {"final_lateral_m", "max_abs_force_Y_N"};  // equal forces: equivalent
    EXPECT_TRUE(decided(s.compare, c));
}

TEST(StudyComparison, AStudyUntilResolvedAddsBedsUntilDecidedOrItsLastLook) {
    Study s = three_boards(2);
    s.compare.max_bed_count = 6;
    s.compare.bed_step = 2;
    EXPECT_NEAR(comparison_level(s), 1 - 0.05 / 3, 1e-15);  // looks at 2, 4, 6
    std::vector<RunRecord> noisy;
    for (int k = 0; k < 2; ++k)
        for (const char* b : {"R15", "R10", "R5"}) noisy.push_back(run(b, k, 0.3 + 0.05 * ((k + b[1]) % 3)));
    const auto c = compare_boards(s, noisy);
    ASSERT_FALSE(decided(s.compare, c));
    EXPECT_EQ(next_bed_count(s, 2, c), 4);
    EXPECT_EQ(next_bed_count(s, 4, c), 6);
    EXPECT_EQ(next_bed_count(s, 6, c), 0);  // the last look
    Study fixed = three_boards(2);
    EXPECT_EQ(next_bed_count(fixed, 2, c), 0);
    EXPECT_DOUBLE_EQ(comparison_level(fixed), 0.95);
}

TEST(StudyTable, StatsCarryTheIntervalOfTheMean) {
    const Study s = three_boards(3);
    std::vector<RunRecord> runs = {run("R15", 0, 0.30), run("R15", 1, 0.32), run("R15", 2, 0.31)};
    const auto table = study_table(s, runs);
    const Stat& y = table[0].final_lateral_m;
    EXPECT_EQ(y.n, 3);
    EXPECT_NEAR(y.mean, 0.31, 1e-12);
    // t_{0.975, 2} = 4.302652730, sd 0.01: half-width 4.3027 * 0.01 / sqrt(3)
    EXPECT_NEAR(y.ci_high - y.mean, 4.302652730 * 0.01 / std::sqrt(3.0), 1e-9);
    EXPECT_EQ(table[1].final_lateral_m.n, 0);
}

TEST(SweepResponse, FitsTheMetricAgainstTheInverseOfTheValue) {
    Study s;
    s.bed_count = 2;
    s.sweep.field = "sidecut_radius_m";
    s.sweep.values = {5, 10, 20};
    s.sweep.fit_inverse = true;
    s.boards.clear();
    std::vector<RunRecord> runs;
    for (double r : s.sweep.values) {
        BoardDesign b;
        b.name = "R" + std::to_string(int(r));
        b.sidecut_radius_m = r;
        s.boards.push_back(b);
        for (int k = 0; k < 2; ++k) runs.push_back(run(b.name, k, 0.28 + 0.35 / r + (k ? 0.002 : -0.002)));
    }
    const auto responses = sweep_responses(s, runs);
    ASSERT_FALSE(responses.empty());
    const SweepResponse& y = responses.front();
    EXPECT_EQ(y.metric, "final_lateral_m");
    ASSERT_EQ(y.points.size(), 3u);
    EXPECT_DOUBLE_EQ(y.points[1].x, 0.1);
    EXPECT_NEAR(y.fit.slope, 0.35, 1e-9);
    EXPECT_NEAR(y.fit.intercept, 0.28, 1e-9);
    EXPECT_LT(y.fit.slope_ci_low, 0.35);
    EXPECT_GT(y.fit.slope_ci_high, 0.35);
    EXPECT_TRUE(sweep_responses(three_boards(2), runs).empty());
}

}  // namespace
}  // namespace snowdem::solver
