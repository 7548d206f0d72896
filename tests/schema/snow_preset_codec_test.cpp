// snow.preset: a named snow fills every snow field, the keys beside it
// override, and an unknown name is an error naming the allowed ones.
#include "schema/scenario_codec.h"
#include "solver/snow_presets.h"
#include "test_support.h"

#include <gtest/gtest.h>

namespace snowdem::schema {
namespace {

using nlohmann::json;
using namespace test;  // the suite's helpers: test_support.h

solver::Study decoded(const json& doc) {
    const auto d = decode_study(doc);
    EXPECT_TRUE(d.ok()) << listed(d.errors);
    return d.ok() ? *d.value : solver::Study{};
}

TEST(SnowPresetCodec, PresetFillsEverySnowField) {
    for (const auto& preset : solver::snow_presets()) {
        json doc = one_board();
        doc["snow"] = {{"preset", std::string(preset.name)}};
        solver::Study expected;
        expected.snow = preset.snow;
        EXPECT_EQ(encode_study(decoded(doc))["snow"], encode_study(expected)["snow"]) << preset.name;
    }
}

TEST(SnowPresetCodec, PowderIsTodaysDefaultSnowUnbonded) {
    json doc = one_board();
    doc["snow"] = {{"preset", "powder"}};
    const solver::Study s = decoded(doc);
    EXPECT_EQ(encode_study(s)["snow"], encode_study(decoded(one_board()))["snow"]);
    EXPECT_EQ(s.snow.bond_radius_ratio, 0.0);
}

TEST(SnowPresetCodec, KeysBesideThePresetOverrideIt) {
    json doc = one_board();
    doc["snow"] = {{"bond_tensile_strength_Pa", 5e5}, {"preset", "hard_groomed"}, {"friction_board", 0.05}};
    const solver::Study s = decoded(doc);
    const solver::SnowParams& hard = *solver::find_snow_preset("hard_groomed");
    EXPECT_EQ(s.snow.bond_tensile_strength_Pa, 5e5);  // given before the preset in the text: still wins
    EXPECT_EQ(s.snow.friction_board, 0.05);
    EXPECT_EQ(s.snow.bond_radius_ratio, hard.bond_radius_ratio);
    EXPECT_EQ(s.snow.normal_stiffness_N_m, hard.normal_stiffness_N_m);
}

TEST(SnowPresetCodec, UnknownOrNonStringPresetIsAnError) {
    for (const json& bad : {json("ice_rink"), json(3)}) {
        json doc = one_board();
        doc["snow"] = {{"preset", bad}};
        const auto errors = errors_of(doc);
        const auto* e = error_at(errors, "/snow/preset");
        ASSERT_NE(e, nullptr) << listed(errors);
        EXPECT_NE(e->message.find("powder, soft_groomed, hard_groomed"), std::string::npos) << e->message;
    }
}

}  // namespace
}  // namespace snowdem::schema
