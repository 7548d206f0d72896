// A study's sweep of a board or run parameter: boards made from one base
// board, the values checked at their pointers, and an encoded sweep read back.
#include "schema/scenario_codec.h"
#include "test_support.h"

#include <gtest/gtest.h>

namespace snowdem::schema {
namespace {

using nlohmann::json;
using namespace test;  // the suite's helpers: test_support.h

TEST(SweepCodec, ARangeMakesOneBoardAStepFromTheBase) {
    const auto d = decode_study(json::parse(R"({"sweep": {"board": {"name": "R", "width_m": 0.28},
        "field": "sidecut_radius_m", "from": 5, "to": 20, "steps": 7, "fit": "inverse"}})"));
    ASSERT_TRUE(d.ok()) << listed(d.errors);
    const solver::Study& s = *d.value;
    ASSERT_EQ(s.boards.size(), 7u);
    EXPECT_EQ(s.boards[0].name, "R5");
    EXPECT_EQ(s.boards[1].name, "R7.5");
    EXPECT_EQ(s.boards[6].sidecut_radius_m, 20);
    EXPECT_EQ(s.boards[3].width_m, 0.28);  // the base board's other fields
    EXPECT_EQ(s.sweep.field, "sidecut_radius_m");
    EXPECT_TRUE(s.sweep.fit_inverse);
    EXPECT_EQ(s.sweep.values, (std::vector<double>{5, 7.5, 10, 12.5, 15, 17.5, 20}));
}

TEST(SweepCodec, AnEncodedSweepDecodesToTheSameStudy) {
    const auto d = decode_study(json::parse(R"({"sweep": {"board": {"name": "m"}, "field": "rider_mass_kg",
        "values": [50, 60, 80]}})"));
    ASSERT_TRUE(d.ok()) << listed(d.errors);
    const json encoded = encode_study(*d.value);
    EXPECT_EQ(encoded["sweep"]["field"], "rider_mass_kg");
    EXPECT_FALSE(encoded["sweep"].contains("board"));
    const auto again = decode_study(encoded);
    ASSERT_TRUE(again.ok()) << listed(again.errors);
    EXPECT_EQ(encode_study(*again.value), encoded);
}

TEST(SweepCodec, ValuesOutOfTheFieldsRangeAreErrorsAtTheirPointer) {
    const auto d = decode_study(json::parse(R"({"sweep": {"board": {}, "field": "sidecut_radius_m",
        "values": [5, 0.5]}})"));
    EXPECT_NE(error_at(d.errors, "/sweep/values/1"), nullptr) << listed(d.errors);
}

TEST(SweepCodec, ANonNumericOrUnknownFieldIsAnError) {
    for (const char* field : {"\"name\"", "\"inertia_kg_m2\"", "\"colour\"", "3"}) {
        const auto d = decode_study(json::parse(std::string(R"({"sweep": {"board": {}, "values": [1, 2], "field": )") +
                                                field + "}}"));
        EXPECT_NE(error_at(d.errors, "/sweep/field"), nullptr) << field << ": " << listed(d.errors);
    }
}

TEST(SweepCodec, BoardsBesideASweptBoardOrEncodedValuesThatDisagreeAreErrors) {
    EXPECT_NE(error_at(decode_study(json::parse(R"({"boards": [{"name": "a"}],
        "sweep": {"board": {}, "field": "width_m", "values": [0.25, 0.3]}})")).errors, "/boards"), nullptr);
    const auto d = decode_study(json::parse(R"({"boards": [{"name": "a", "width_m": 0.25}, {"name": "b"}],
        "sweep": {"field": "width_m", "values": [0.25, 0.28]}})"));
    EXPECT_NE(error_at(d.errors, "/boards/1/width_m"), nullptr) << listed(d.errors);
}

TEST(SweepCodec, InverseFitNeedsNonZeroValuesAndASweepNeedsTwoValues) {
    EXPECT_NE(error_at(decode_study(json::parse(R"({"sweep": {"board": {}, "field": "kick_height_m",
        "values": [0, 0.03], "fit": "inverse"}})")).errors, "/sweep/fit"), nullptr);
    EXPECT_NE(error_at(decode_study(json::parse(R"({"sweep": {"board": {}, "field": "kick_height_m",
        "values": [0.03]}})")).errors, "/sweep/values"), nullptr);
}

TEST(SweepCodec, ARunParameterSweepMakesTheSameBoardOnceAValueAndLeavesTheRunAlone) {
    const auto d = decode_study(json::parse(R"({"run": {"initial_speed_m_s": 1.25},
        "sweep": {"board": {"name": "v", "sidecut_radius_m": 10}, "field": "run.initial_speed_m_s", "values": [0.5, 2]}})"));
    ASSERT_TRUE(d.ok()) << listed(d.errors);
    const solver::Study& s = *d.value;
    ASSERT_EQ(s.boards.size(), 2u);
    EXPECT_EQ(s.boards[0].name, "v0.5");
    EXPECT_EQ(s.boards[1].name, "v2");
    for (const auto& b : s.boards) EXPECT_EQ(b.sidecut_radius_m, 10) << b.name;
    EXPECT_EQ(s.run.initial_speed_m_s, 1.25);  // the base run: each board's run takes its value (one_board_study)
    EXPECT_EQ(s.sweep.field, "run.initial_speed_m_s");
    EXPECT_EQ(s.sweep.values, (std::vector<double>{0.5, 2}));
}

TEST(SweepCodec, AnUnnamedBoardOfARunSweepIsNamedByTheKeyAndARangeSpansTheEdgeAngles) {
    const auto d = decode_study(json::parse(R"({"run": {"edge_control": {"enabled": true}},
        "sweep": {"board": {}, "field": "run.edge_control.target_edge_angle_deg", "from": 20, "to": 40, "steps": 3}})"));
    ASSERT_TRUE(d.ok()) << listed(d.errors);
    ASSERT_EQ(d.value->boards.size(), 3u);
    EXPECT_EQ(d.value->boards[0].name, "target_edge_angle_deg_20");
    EXPECT_EQ(d.value->boards[2].name, "target_edge_angle_deg_40");
    EXPECT_EQ(d.value->sweep.values, (std::vector<double>{20, 30, 40}));
}

TEST(SweepCodec, AnEdgeControlSweepNeedsTheControllerOn) {
    const auto d = decode_study(json::parse(R"({"sweep": {"board": {}, "field": "run.edge_control.target_edge_angle_deg",
        "values": [20, 40]}})"));
    const FieldError* e = error_at(d.errors, "/sweep/field");
    ASSERT_NE(e, nullptr) << listed(d.errors);
    EXPECT_NE(e->message.find("run.edge_control.enabled"), std::string::npos) << e->message;
}

TEST(SweepCodec, ARunParametersValuesFollowItsRangeAndTheCrossFieldRules) {
    // run.initial_speed_m_s is [0, 20] m/s
    EXPECT_NE(error_at(decode_study(json::parse(R"({"sweep": {"board": {}, "field": "run.initial_speed_m_s",
        "values": [1, 25]}})")).errors, "/sweep/values/1"), nullptr);
    // the start must lie on the 4 m bed: solver::check, at the value that breaks it
    const auto d = decode_study(json::parse(R"({"sweep": {"board": {}, "field": "run.start_from_uphill_m",
        "values": [1, 5, 2]}})"));
    const FieldError* e = error_at(d.errors, "/sweep/values/1");
    ASSERT_NE(e, nullptr) << listed(d.errors);
    EXPECT_NE(e->message.find("run.start_from_uphill_m"), std::string::npos) << e->message;
    EXPECT_EQ(error_at(d.errors, "/sweep/values/0"), nullptr) << listed(d.errors);
    EXPECT_EQ(error_at(d.errors, "/sweep/values/2"), nullptr) << listed(d.errors);
}

TEST(SweepCodec, AnUnsweepableFieldIsAnErrorListingTheBoardAndRunKeys) {
    for (const char* field : {"run.skin_m", "run.torques", "run.edge_control.enabled", "run.", "initial_speed_m_s"}) {
        const auto d = decode_study(json::parse(std::string(R"({"sweep": {"board": {}, "values": [1, 2], "field": ")") +
                                                field + "\"}}"));
        const FieldError* e = error_at(d.errors, "/sweep/field");
        ASSERT_NE(e, nullptr) << field << ": " << listed(d.errors);
        EXPECT_NE(e->message.find("sidecut_radius_m"), std::string::npos) << e->message;
        EXPECT_NE(e->message.find("run.initial_speed_m_s"), std::string::npos) << e->message;
        EXPECT_NE(e->message.find("run.edge_control.target_edge_angle_deg"), std::string::npos) << e->message;
    }
}

TEST(SweepCodec, AnEncodedRunSweepDecodesToTheSameStudy) {
    const auto d = decode_study(json::parse(R"({"bed_count": 2, "run": {"duration_s": 0.3},
        "sweep": {"board": {"name": "T", "width_m": 0.28}, "field": "run.duration_s", "values": [0.2, 0.4, 0.6]}})"));
    ASSERT_TRUE(d.ok()) << listed(d.errors);
    const json encoded = encode_study(*d.value);
    EXPECT_EQ(encoded["sweep"]["field"], "run.duration_s");
    EXPECT_EQ(encoded["sweep"]["values"], json::parse("[0.2, 0.4, 0.6]"));
    EXPECT_EQ(encoded["run"]["duration_s"], 0.3);  // the base run, not a value
    const auto again = decode_study(encoded);
    ASSERT_TRUE(again.ok()) << listed(again.errors);
    EXPECT_TRUE(differences(*again.value, *d.value).empty()) << joined(differences(*again.value, *d.value));
    EXPECT_EQ(again.value->sweep.field, d.value->sweep.field);
    EXPECT_EQ(again.value->sweep.values, d.value->sweep.values);
    EXPECT_EQ(encode_study(*again.value), encoded);
}

TEST(SweepCodec, ARunSweepOverGivenBoardsNeedsAValueEachAndDistinctValues) {
    EXPECT_NE(error_at(decode_study(json::parse(R"({"boards": [{"name": "a"}, {"name": "b"}],
        "sweep": {"field": "run.initial_speed_m_s", "values": [0.5, 1, 2]}})")).errors, "/sweep/values"), nullptr);
    EXPECT_TRUE(decode_study(json::parse(R"({"boards": [{"name": "a"}, {"name": "b"}],
        "sweep": {"field": "run.initial_speed_m_s", "values": [0.5, 2]}})")).ok());
    // one name a value: a repeated value would make two boards of one name
    EXPECT_NE(error_at(decode_study(json::parse(R"({"sweep": {"board": {}, "field": "run.initial_speed_m_s",
        "values": [0.5, 2, 0.5]}})")).errors, "/sweep/values/2"), nullptr);
}

}  // namespace
}  // namespace snowdem::schema
