// The body of POST /v1/runs: one board plus optional shared settings.
#include "schema/scenario_codec.h"
#include "test_support.h"

#include <gtest/gtest.h>

namespace snowdem::schema {
namespace {

using nlohmann::json;
using namespace test;  // the suite's helpers: test_support.h

TEST(RunRequest, BoardAloneGivesOneBoardStudyWithDefaults) {
    const auto d = decode_run_request(json::parse(R"({"board": {"name": "R7", "sidecut_radius_m": 7}})"));
    ASSERT_TRUE(d.ok()) << listed(d.errors);
    ASSERT_EQ(d.value->boards.size(), 1u);
    EXPECT_EQ(d.value->boards[0].name, "R7");
    EXPECT_EQ(d.value->boards[0].sidecut_radius_m, 7.0);
    solver::Study expected;  // the study's defaults, but one bed: a run is one board on one bed
    expected.bed_count = 1;
    expected.compare.max_bed_count = 0;
    expected.boards = d.value->boards;
    EXPECT_TRUE(test::differences(*d.value, expected).empty()) << test::joined(test::differences(*d.value, expected));
}

TEST(RunRequest, ScenarioOverridesTheSharedSettings) {
    const auto d = decode_run_request(json::parse(R"({
        "board": {"name": "R5", "sidecut_radius_m": 5},
        "scenario": {"name": "trial", "bed_count": 2, "snow": {"friction_board": 0.2},
                     "run": {"duration_s": 0.5, "torques": [{"torque_Nm": [-20, 0, 0]}]}}})"));
    ASSERT_TRUE(d.ok()) << listed(d.errors);
    EXPECT_EQ(d.value->name, "trial");
    EXPECT_EQ(d.value->bed_count, 2);
    EXPECT_EQ(d.value->snow.friction_board, 0.2);
    EXPECT_EQ(d.value->run.duration_s, 0.5);
    ASSERT_EQ(d.value->run.torques.size(), 1u);
    EXPECT_EQ(d.value->run.torques[0].torque_Nm.x(), -20.0);
    ASSERT_EQ(d.value->boards.size(), 1u);
    EXPECT_EQ(d.value->boards[0].name, "R5");
}

TEST(RunRequest, ErrorsPointIntoTheRunBody) {
    const auto d = decode_run_request(json::parse(R"({
        "board": {"sidecut_radius_m": -3},
        "scenario": {"snow": {"restitution": 0}, "bed": {"layers": "five"}}})"));
    ASSERT_FALSE(d.ok());
    const FieldError* e = error_at(d.errors, "/board/sidecut_radius_m");
    ASSERT_NE(e, nullptr) << listed(d.errors);
    EXPECT_EQ(e->message.rfind("-3 is below the minimum 1", 0), 0u) << e->message;
    EXPECT_NE(error_at(d.errors, "/scenario/snow/restitution"), nullptr) << listed(d.errors);
    EXPECT_NE(error_at(d.errors, "/scenario/bed/layers"), nullptr) << listed(d.errors);
    EXPECT_EQ(d.errors.size(), 3u) << listed(d.errors);
}

TEST(RunRequest, MissingBoardIsAnError) {
    const auto d = decode_run_request(json::parse(R"({"scenario": {}})"));
    ASSERT_FALSE(d.ok());
    EXPECT_NE(error_at(d.errors, "/board"), nullptr) << listed(d.errors);
}

TEST(RunRequest, BoardsListIsNotPartOfARunRequest) {
    const auto d = decode_run_request(json::parse(R"({"board": {}, "boards": [{}], "scenario": {"boards": [{}]}})"));
    ASSERT_FALSE(d.ok());
    EXPECT_NE(error_at(d.errors, "/boards"), nullptr) << listed(d.errors);
    EXPECT_NE(error_at(d.errors, "/scenario/boards"), nullptr) << listed(d.errors);
    EXPECT_EQ(d.errors.size(), 2u) << listed(d.errors);
}

TEST(RunRequest, UnknownKeysAndWrongTypesAreErrors) {
    const auto d = decode_run_request(json::parse(R"({"board": [], "scenario": 3, "priority": 1})"));
    ASSERT_FALSE(d.ok());
    EXPECT_NE(error_at(d.errors, "/board"), nullptr) << listed(d.errors);
    EXPECT_NE(error_at(d.errors, "/scenario"), nullptr) << listed(d.errors);
    EXPECT_NE(error_at(d.errors, "/priority"), nullptr) << listed(d.errors);
}

TEST(RunRequest, CrossFieldErrorsPointAtTheBoardAndTheScenario) {
    const auto d = decode_run_request(json::parse(R"({
        "board": {"effective_edge_m": 1.6},
        "scenario": {"bed": {"length_m": 1.0}, "run": {"start_from_uphill_m": 2.0}}})"));
    ASSERT_FALSE(d.ok());
    EXPECT_NE(error_at(d.errors, "/board/effective_edge_m"), nullptr) << listed(d.errors);
    EXPECT_NE(error_at(d.errors, "/scenario/run/start_from_uphill_m"), nullptr) << listed(d.errors);
}

TEST(RunRequest, TextIsParsedStrictly) {
    const auto dup = decode_run_request_text(R"({"board": {"name": "a", "name": "b"}})");
    ASSERT_FALSE(dup.ok());
    EXPECT_NE(error_at(dup.errors, "/board/name"), nullptr) << listed(dup.errors);
    const auto good = decode_run_request_text(R"({"board": {"name": "a"}})");
    ASSERT_TRUE(good.ok()) << listed(good.errors);
    EXPECT_EQ(good.value->boards.at(0).name, "a");
}

TEST(RunRequest, EncodedStudyOfARunDecodesBackAsAStudy) {
    const auto d = decode_run_request(json::parse(R"({"board": {"name": "R5", "sidecut_radius_m": 5}})"));
    ASSERT_TRUE(d.ok()) << listed(d.errors);
    const auto back = decode_study(encode_study(*d.value));
    ASSERT_TRUE(back.ok()) << listed(back.errors);
    EXPECT_TRUE(test::differences(*back.value, *d.value).empty());
}

}  // namespace
}  // namespace snowdem::schema
