// The study's compare block: defaults, round trip, and its rules.
#include "schema/scenario_codec.h"
#include "solver/study_comparison.h"
#include "test_support.h"

#include <gtest/gtest.h>

namespace snowdem::schema {
namespace {

using nlohmann::json;
using namespace test;  // the suite's helpers: test_support.h

json three_boards(const char* compare) {
    json doc = json::parse(R"({"bed_count": 4, "boards": [{"name": "R15", "sidecut_radius_m": 15},
        {"name": "R10", "sidecut_radius_m": 10}, {"name": "R5", "sidecut_radius_m": 5}]})");
    doc["compare"] = json::parse(compare);
    return doc;
}

TEST(CompareCodec, OmittedCompareComparesEachBoardWithTheOneBefore) {
    const auto d = decode_study(json::parse(R"({"boards": [{"name": "a"}, {"name": "b"}]})"));
    ASSERT_TRUE(d.ok()) << listed(d.errors);
    EXPECT_TRUE(d.value->compare.pairs.empty());
    EXPECT_EQ(d.value->compare.max_bed_count, solver::CompareParams{}.max_bed_count);
    EXPECT_EQ(d.value->compare.margins.final_lateral_m, 0.005);
    EXPECT_EQ(d.value->compare.decide_on, (std::vector<std::string>{"final_lateral_m"}));
}

TEST(CompareCodec, PairsMarginsAndLooksRoundTrip) {
    const auto d = decode_study(three_boards(R"({"max_bed_count": 12, "bed_step": 2, "decide_on": ["final_lateral_m"],
        "margins": {"final_lateral_m": 0.01, "mean_attack_angle_deg": 0.5},
        "pairs": [{"a": "R5", "b": "R15"}, {"a": "R10", "b": "R15"}]})"));
    ASSERT_TRUE(d.ok()) << listed(d.errors);
    const solver::CompareParams& c = d.value->compare;
    EXPECT_EQ(c.max_bed_count, 12);
    EXPECT_EQ(c.bed_step, 2);
    EXPECT_EQ(c.decide_on, std::vector<std::string>{"final_lateral_m"});
    EXPECT_EQ(c.margins.final_lateral_m, 0.01);
    EXPECT_EQ(c.margins.mean_attack_angle_deg, 0.5);
    EXPECT_EQ(c.margins.max_abs_force_Y_N, 1.0);  // untouched: its default
    ASSERT_EQ(c.pairs.size(), 2u);
    EXPECT_EQ(c.pairs[0].a, "R5");
    EXPECT_EQ(c.pairs[1].b, "R15");
    const auto again = decode_study(encode_study(*d.value));
    ASSERT_TRUE(again.ok()) << listed(again.errors);
    EXPECT_EQ(encode_study(*again.value), encode_study(*d.value));
}

TEST(CompareCodec, APairNamingNoBoardOfTheStudyIsAnError) {
    const auto d = decode_study(three_boards(R"({"pairs": [{"a": "R10", "b": "R12"}]})"));
    ASSERT_FALSE(d.ok());
    const FieldError* e = error_at(d.errors, "/compare/pairs/0");
    ASSERT_NE(e, nullptr) << listed(d.errors);
    EXPECT_NE(e->message.find("two of the study's boards"), std::string::npos) << e->message;
}

TEST(CompareCodec, APairOfOneBoardWithItselfOrWithoutBIsAnError) {
    EXPECT_NE(error_at(decode_study(three_boards(R"({"pairs": [{"a": "R10", "b": "R10"}]})")).errors, "/compare/pairs/0"),
              nullptr);
    EXPECT_NE(error_at(decode_study(three_boards(R"({"pairs": [{"a": "R10"}]})")).errors, "/compare/pairs/0/b"), nullptr);
}

TEST(CompareCodec, BedsAreAddedOnlyAboveAFirstLookOfTwo) {
    // a maximum at or below bed_count, or a first look of one bed (no spread), is a fixed study
    json doc = three_boards(R"({"max_bed_count": 3})");
    ASSERT_TRUE(decode_study(doc).ok()) << listed(decode_study(doc).errors);
    EXPECT_FALSE(solver::until_resolved(*decode_study(doc).value)) << "3 <= bed_count 4";
    doc["bed_count"] = 1;
    doc["compare"]["max_bed_count"] = 8;
    EXPECT_FALSE(solver::until_resolved(*decode_study(doc).value)) << "a first look of one bed";
    doc["bed_count"] = 2;
    EXPECT_TRUE(solver::until_resolved(*decode_study(doc).value));
    doc["compare"]["max_bed_count"] = -1;
    EXPECT_NE(error_at(decode_study(doc).errors, "/compare/max_bed_count"), nullptr);
}

TEST(CompareCodec, TheDefaultMaximumIsNoRequestToAddBeds) {
    // one bed, or more beds than the default maximum, asked for without compare: a fixed study
    json doc = three_boards("{}");
    doc.erase("compare");
    for (int beds : {1, 12}) {
        doc["bed_count"] = beds;
        const auto d = decode_study(doc);
        ASSERT_TRUE(d.ok()) << beds << " beds: " << listed(d.errors);
        EXPECT_FALSE(solver::until_resolved(*d.value)) << beds << " beds";
    }
    doc["bed_count"] = 4;
    EXPECT_TRUE(solver::until_resolved(*decode_study(doc).value)) << "4 beds, up to the default 8";
}

TEST(CompareCodec, DecideOnNamesAtLeastOneMetricEachOnce) {
    const auto unknown = decode_study(three_boards(R"({"decide_on": ["final_lateral_m", "speed"]})"));
    const FieldError* e = error_at(unknown.errors, "/compare/decide_on/1");
    ASSERT_NE(e, nullptr) << listed(unknown.errors);
    EXPECT_NE(e->message.find("mean_attack_angle_deg"), std::string::npos) << e->message;  // lists the metrics
    EXPECT_NE(error_at(decode_study(three_boards(R"({"decide_on": []})")).errors, "/compare/decide_on"), nullptr);
    EXPECT_NE(error_at(decode_study(three_boards(R"({"decide_on": ["sink_m", "sink_m"]})")).errors,
                       "/compare/decide_on/1"),
              nullptr);
    EXPECT_NE(error_at(decode_study(three_boards(R"({"decide_on": "sink_m"})")).errors, "/compare/decide_on"), nullptr);
}

TEST(CompareCodec, UnknownKeysAndNegativeMarginsAreErrors) {
    EXPECT_NE(error_at(decode_study(three_boards(R"({"level": 0.9})")).errors, "/compare/level"), nullptr);
    EXPECT_NE(error_at(decode_study(three_boards(R"({"margins": {"sink_m": -1}})")).errors, "/compare/margins/sink_m"),
              nullptr);
}

}  // namespace
}  // namespace snowdem::schema
