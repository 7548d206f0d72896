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

}  // namespace
}  // namespace snowdem::schema
