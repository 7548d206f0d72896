// A study's sweep: boards made from one base board, and an encoded sweep read back.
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

}  // namespace
}  // namespace snowdem::schema
