// The example study files of schema/examples/ decode to the studies they
// say they are.
#include "schema/scenario_codec.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <string>

namespace snowdem::schema {
namespace {

using namespace test;  // the suite's helpers: test_support.h

// An example file decodes to `expected`, field by field.
void expect_example(const std::string& file, const solver::Study& expected) {
    const auto d = decode_study_text(test::schema_file(file));
    ASSERT_TRUE(d.ok()) << listed(d.errors);
    const auto diff = differences(*d.value, expected);
    EXPECT_TRUE(diff.empty()) << joined(diff);
}

TEST(ScenarioExamples, PaperExampleDecodesToPaperStudy) {
    const auto d = decode_study_text(test::schema_file("examples/paper_study.json"));
    ASSERT_TRUE(d.ok()) << listed(d.errors);
    const auto diff = differences(*d.value, solver::paper_study());
    EXPECT_TRUE(diff.empty()) << joined(diff);
    ASSERT_EQ(d.value->boards.size(), 4u);
    EXPECT_TRUE(d.value->boards[0].straight());
    EXPECT_EQ(d.value->boards[3].sidecut_radius_m, 5.0);
}

TEST(ScenarioExamples, PaperStudyPinsThePapersRunAgainstTheDefaults) {
    const solver::Study paper = solver::paper_study();
    const solver::Study defaults;
    EXPECT_EQ(paper.run.duration_s, 1.2);
    EXPECT_FALSE(paper.run.active_region);
    EXPECT_EQ(paper.bed_count, 1);
    EXPECT_NE(paper.run.duration_s, defaults.run.duration_s);
    EXPECT_NE(paper.run.active_region, defaults.run.active_region);
    EXPECT_NE(paper.bed_count, defaults.bed_count);
}

TEST(ScenarioExamples, FourBoardsExampleIsThePapersBoardsOnTheDefaults) {
    solver::Study expected;  // every setting its default: 0.6 s, active region, 4 beds until resolved up to 8
    expected.name = "four_boards";
    expected.boards = solver::paper_study().boards;
    expect_example("examples/four_boards.json", expected);
    EXPECT_EQ(expected.run.duration_s, 0.6);
    EXPECT_TRUE(expected.run.active_region);
    EXPECT_EQ(expected.bed_count, 4);
    EXPECT_EQ(expected.compare.max_bed_count, 8);
    EXPECT_EQ(expected.compare.bed_step, 2);
}

TEST(ScenarioExamples, FastPaperExampleIsThePaperStudyWithTheActiveRegion) {
    solver::Study expected = solver::paper_study();
    expected.name = "paper_study_fast";
    expected.run.active_region = true;
    expect_example("examples/paper_study_fast.json", expected);
}

TEST(ScenarioExamples, FastNarrowExampleKeepsTheMarginFromTheStart) {
    solver::Study expected = solver::paper_study();
    expected.name = "paper_study_fast_narrow";
    expected.run.active_region = true;
    expected.run.active_region_start_s = 0.0;
    expect_example("examples/paper_study_fast_narrow.json", expected);
}

TEST(ScenarioExamples, QuickExampleDecodesToCoarserBedWithSameBoards) {
    solver::Study expected = solver::paper_study();
    expected.name = "quick_study";
    expected.snow.particle_diameter_m = 0.03;
    expected.snow.normal_stiffness_N_m = 1e4;
    expected.bed.layers = 3;
    expected.bed.length_m = 3.0;
    expected.bed.width_m = 1.5;
    expected.run.duration_s = 1.0;
    expect_example("examples/quick_study.json", expected);
}

// a soft and a stiff board of the same sidecut on four_boards.json's settings
TEST(ScenarioExamples, FlexExampleIsASoftAndAStiffR10OnTheStudysSettings) {
    solver::Study expected;
    expected.name = "flex_soft_stiff";
    expected.bed_count = 4;
    expected.run.active_region = true;
    expected.run.duration_s = 0.6;
    expected.compare.max_bed_count = 8;
    expected.compare.bed_step = 2;
    expected.compare.decide_on = {"final_lateral_m"};
    expected.boards.assign(2, solver::BoardDesign{});
    for (solver::BoardDesign& b : expected.boards) {
        b.sidecut_radius_m = 10;
        b.flex.flexible = true;
    }
    expected.boards[0].name = "R10_soft";
    expected.boards[0].flex.stiffness_scale = 0.5;
    expected.boards[1].name = "R10_stiff";
    expected.boards[1].flex.stiffness_scale = 2;
    expect_example("examples/flex_soft_stiff.json", expected);
}

// one R10 at three held edge angles on the defaults: the rider holds the
// edge (no open-loop edging torque), the steering torque as the paper's
TEST(ScenarioExamples, EdgeAngleSweepIsOneR10AtThreeHeldEdgeAnglesOnTheDefaults) {
    solver::Study expected;
    expected.name = "sweep_edge_angle";
    expected.run.edge_control.enabled = true;
    expected.run.torques = {{0.0, 0.4, Eigen::Vector3d(0, 0, 5)}};
    expected.boards.assign(3, solver::BoardDesign{});
    const double angles_deg[] = {20, 30, 40};
    for (std::size_t k = 0; k < 3; ++k) {
        expected.boards[k].name = "R10_edge" + std::to_string(static_cast<int>(angles_deg[k]));
        expected.boards[k].sidecut_radius_m = 10;
        expected.sweep.values.push_back(angles_deg[k]);
    }
    expected.sweep.field = "run.edge_control.target_edge_angle_deg";
    expect_example("examples/sweep_edge_angle.json", expected);
    // the paper's steering torque, its edging torque left to the rider
    EXPECT_EQ(solver::RunParams{}.torques[1].torque_Nm, expected.run.torques[0].torque_Nm);
    EXPECT_EQ(solver::RunParams{}.torques[1].end_s, expected.run.torques[0].end_s);
}

}  // namespace
}  // namespace snowdem::schema
