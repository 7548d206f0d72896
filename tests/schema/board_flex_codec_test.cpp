// A board's flex in the study document: rigid by default, its profiles
// null (derived) or tables along the length, every bad profile named by its pointer.
#include "schema/field_rules.h"
#include "schema/scenario_codec.h"
#include "test_support.h"

#include <gtest/gtest.h>

namespace snowdem::schema {
namespace {

using nlohmann::json;
using test::error_at;
using test::errors_of;
using test::listed;
using test::one_board;

// no existing document changes meaning: without flex a board is rigid, and
// encoding writes the derived profiles as null
TEST(BoardFlexCodec, FlexIsRigidByDefaultAndProfilesAreNull) {
    const auto d = decode_study(one_board());
    ASSERT_TRUE(d.ok()) << listed(d.errors);
    EXPECT_FALSE(d.value->boards[0].flex.flexible);
    EXPECT_TRUE(d.value->boards[0].flex.bending_stiffness_Nm2.x_m.empty());
    const json flex = encode_study(*d.value)["boards"][0]["flex"];
    EXPECT_EQ(flex["flexible"], false);
    EXPECT_EQ(flex["elements"], 30);
    EXPECT_TRUE(flex["bending_stiffness_Nm2"].is_null());
    EXPECT_TRUE(flex["camber_m"].is_null());
}

TEST(BoardFlexCodec, FlexibleBoardDecodesWithItsStance) {
    json doc = one_board();
    doc["boards"][0]["flex"] = {{"flexible", true}};
    doc["boards"][0]["stance_width_m"] = 0.58;
    doc["boards"][0]["stance_setback_m"] = 0.02;
    const auto d = decode_study(doc);
    ASSERT_TRUE(d.ok()) << listed(d.errors);
    EXPECT_TRUE(d.value->boards[0].flex.flexible);
    EXPECT_EQ(d.value->boards[0].stance_width_m, 0.58);
    EXPECT_EQ(d.value->boards[0].stance_setback_m, 0.02);
}

// a binding off a flexible board is named by its field
TEST(BoardFlexCodec, StanceWiderThanTheBoardIsRefused) {
    json doc = one_board();
    doc["boards"][0]["flex"] = {{"flexible", true}};
    doc["boards"][0]["length_m"] = 1.0;
    doc["boards"][0]["effective_edge_m"] = 0.8;
    doc["boards"][0]["stance_width_m"] = 1.1;
    const auto errors = errors_of(doc);
    ASSERT_NE(error_at(errors, "/boards/0/stance_width_m"), nullptr) << listed(errors);
}

TEST(BoardFlexCodec, FlexProfileDecodesAndNullMeansDerived) {
    json doc = one_board();
    doc["boards"][0]["flex"] = json::parse(
        R"({"stiffness_scale": 10, "bending_stiffness_Nm2": {"x_m": [-0.5, 0.5], "value": [100, 300]},
            "camber_m": null})");
    const auto d = decode_study(doc);
    ASSERT_TRUE(d.ok()) << listed(d.errors);
    const solver::BoardFlex& flex = d.value->boards[0].flex;
    EXPECT_EQ(flex.stiffness_scale, 10.0);
    EXPECT_EQ(flex.bending_stiffness_Nm2.x_m, (std::vector<double>{-0.5, 0.5}));
    EXPECT_EQ(flex.bending_stiffness_Nm2.value, (std::vector<double>{100, 300}));
    EXPECT_TRUE(flex.camber_m.x_m.empty());
}

TEST(BoardFlexCodec, BadFlexProfilesNameTheirPointer) {
    const auto error_for = [](const json& flex) {
        json doc = one_board();
        doc["boards"][0]["flex"] = flex;
        return errors_of(doc);
    };
    const std::string p = "/boards/0/flex/bending_stiffness_Nm2";
    // a negative stiffness: the station's own pointer
    auto e = error_for(json::parse(R"({"bending_stiffness_Nm2": {"x_m": [0, 0.5], "value": [100, -1]}})"));
    EXPECT_NE(error_at(e, p + "/value/1"), nullptr) << listed(e);
    // stations out of order: solver::check, at the profile
    e = error_for(json::parse(R"({"bending_stiffness_Nm2": {"x_m": [0.5, 0], "value": [100, 200]}})"));
    ASSERT_NE(error_at(e, p), nullptr) << listed(e);
    EXPECT_NE(error_at(e, p)->message.find("ascending"), std::string::npos) << listed(e);
    // sizes that differ, a missing array, an unknown key, not an object
    e = error_for(json::parse(R"({"bending_stiffness_Nm2": {"x_m": [0, 0.5], "value": [100]}})"));
    EXPECT_NE(error_at(e, p), nullptr) << listed(e);
    e = error_for(json::parse(R"({"bending_stiffness_Nm2": {"x_m": [0]}})"));
    EXPECT_NE(error_at(e, p + "/value"), nullptr) << listed(e);
    e = error_for(json::parse(R"({"bending_stiffness_Nm2": {"x_m": [0], "value": [1], "unit": "N"}})"));
    EXPECT_NE(error_at(e, p + "/unit"), nullptr) << listed(e);
    e = error_for(json::parse(R"({"bending_stiffness_Nm2": [1, 2]})"));
    EXPECT_NE(error_at(e, p), nullptr) << listed(e);
    // a station beyond the longest board, too many stations
    e = error_for(json::parse(R"({"camber_m": {"x_m": [2], "value": [0]}})"));
    EXPECT_NE(error_at(e, "/boards/0/flex/camber_m/x_m/0"), nullptr) << listed(e);
    json many = {{"x_m", json::array()}, {"value", json::array()}};
    for (std::size_t k = 0; k <= kMaxProfileStations; ++k) {
        many["x_m"].push_back(-1.0 + 0.01 * static_cast<double>(k));
        many["value"].push_back(1.0);
    }
    e = error_for(json{{"mass_distribution", many}});
    EXPECT_NE(error_at(e, "/boards/0/flex/mass_distribution/x_m"), nullptr) << listed(e);
    // a leaf out of range and an unknown key in flex
    e = error_for(json::parse(R"({"elements": 2, "stiff": true})"));
    EXPECT_NE(error_at(e, "/boards/0/flex/elements"), nullptr) << listed(e);
    EXPECT_NE(error_at(e, "/boards/0/flex/stiff"), nullptr) << listed(e);
}

}  // namespace
}  // namespace snowdem::schema
