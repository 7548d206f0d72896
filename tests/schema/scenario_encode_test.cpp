// The study document encoded: defaults, degrees, nulls for infinities, exact
// round trips through the decoder, and the errors as JSON.
#include "schema/field_rules.h"
#include "schema/scenario_codec.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace snowdem::schema {
namespace {

using nlohmann::json;
using namespace test;  // the suite's helpers: test_support.h

constexpr double kInf = std::numeric_limits<double>::infinity();
const solver::Study kDefaults;  // named, not a temporary: GCC 12 warns falsely on Study{} temporaries

TEST(ScenarioCodec, OmittedKeysTakeTheSolverDefaults) {
    const auto d = decode_study(json::parse(R"({"boards": [{}]})"));
    ASSERT_TRUE(d.ok()) << listed(d.errors);
    const auto diff = differences(*d.value, kDefaults);
    EXPECT_TRUE(diff.empty()) << joined(diff);
    EXPECT_TRUE(d.value->boards[0].straight());
    EXPECT_EQ(d.value->run.torques.size(), 2u);
    EXPECT_TRUE(std::isinf(d.value->run.torques[0].end_s));
}

TEST(ScenarioCodec, SlopeAngleIsDegreesInJsonAndRadiansInside) {
    json doc = one_board();
    doc["bed"]["slope_angle_deg"] = 30;
    const auto d = decode_study(doc);
    ASSERT_TRUE(d.ok()) << listed(d.errors);
    EXPECT_NEAR(d.value->bed.slope_angle_rad, 0.5235987755982988, 1e-15);
    EXPECT_EQ(encode_study(*d.value)["bed"]["slope_angle_deg"].get<double>(), 30.0);
    EXPECT_EQ(encode_study(kDefaults)["bed"]["slope_angle_deg"].get<double>(), 10.0);
}

TEST(ScenarioCodec, EncodeWritesNullForStraightBoardAndEndlessTorque) {
    const json doc = encode_study(solver::paper_study());
    EXPECT_TRUE(doc["boards"][0]["sidecut_radius_m"].is_null());
    EXPECT_EQ(doc["boards"][1]["sidecut_radius_m"].get<double>(), 15.0);
    EXPECT_TRUE(doc["run"]["torques"][0]["end_s"].is_null());
    EXPECT_EQ(doc["run"]["torques"][1]["end_s"].get<double>(), 0.4);
    EXPECT_EQ(doc["bed"]["layers"], 5);
}

TEST(ScenarioCodec, RoundTripOfPaperStudyIsExact) {
    const solver::Study s = solver::paper_study();
    const auto d = decode_study(encode_study(s));
    ASSERT_TRUE(d.ok()) << listed(d.errors);
    const auto diff = differences(*d.value, s);
    EXPECT_TRUE(diff.empty()) << joined(diff);
    // and through text
    const auto t = decode_study_text(encode_study(s).dump(2));
    ASSERT_TRUE(t.ok()) << listed(t.errors);
    EXPECT_TRUE(differences(*t.value, s).empty());
}

TEST(ScenarioCodec, RoundTripKeepsEveryFieldChangedFromItsDefault) {
    solver::Study s;
    s.name = "every-field.1";
    s.bed_count = 3;
    s.snow = {0.025, 0.05, 900.0, 2.5e4, 0.3, 0.4, 0.35, 0.12, 0.01, 0.6, 2e9, 7e8, 3e5, 4e5, 2e-3};
    s.bed.slope_angle_rad = to_radians(12.3);
    s.bed.length_m = 3.3;
    s.bed.width_m = 1.2;
    s.bed.layers = 4;
    s.bed.seed = 4000000000u;
    s.bed.settle_max_time_s = 0.7;
    s.bed.settle_kinetic_energy_J = 3e-8;
    s.run.duration_s = 0.9;
    s.run.dt_s = 1.5e-5;
    s.run.output_interval_s = 2e-3;
    s.run.average_window_s = 0.05;
    s.run.initial_speed_m_s = 1.5;
    s.run.start_from_uphill_m = 0.8;
    s.run.skin_m = 0.003;
    s.run.speed_limit_m_s = 25;
    s.run.steering_end_s = 0.3;
    s.run.skid_threshold_deg = 2.5;
    s.run.active_region = false;
    s.run.active_region_margin_m = 0.08;
    s.run.active_region_wake_speed_m_s = 0.004;
    s.run.active_region_start_margin_m = 0.25;
    s.run.active_region_start_s = 0.3;
    s.run.mixed_precision = false;  // (the default is true)
    s.run.edge_control = {true, -35.0, 0.05, 0.3, 800.0, 12.0, 15000.0, 250.0};
    s.run.rider = {true, 0.88};
    s.run.torques = {{0.1, 0.7, {-20, 1, 2}}, {0.05, kInf, {0, 0, 3}}, {0.5, 0.6, {1, -1, 0}}};
    solver::BoardDesign b;
    b.name = "custom";
    b.length_m = 1.55;
    b.width_m = 0.26;
    b.effective_edge_m = 1.25;
    b.sidecut_radius_m = 7.5;
    b.thickness_m = 0.012;
    b.kick_height_m = 0.04;
    b.board_mass_kg = 2.9;
    b.rider_mass_kg = 75;
    b.inertia_kg_m2 = {0.03, 0.7, 0.72};
    b.stance_width_m = 0.56;
    b.stance_setback_m = 0.03;
    b.flex.flexible = true;
    b.flex.elements = 24;
    b.flex.stiffness_scale = 2.5;
    b.flex.bending_damping_ratio = 0.005;
    b.flex.torsion_damping_ratio = 0.007;
    b.flex.bending_stiffness_Nm2 = {{-0.7, 0.0, 0.7}, {40.0, 210.0, 45.0}};
    b.flex.torsional_stiffness_Nm2 = {{0.0}, {95.0}};
    b.flex.mass_distribution = {{-0.75, 0.75}, {0.8, 1.2}};
    b.flex.camber_m = {{-0.6, 0.0, 0.6}, {0.0, 0.006, 0.0}};
    s.boards = {b, solver::BoardDesign{}};

    // every field really differs from its default, so a dropped field would show
    EXPECT_EQ(differences(s, kDefaults).size(), 73u) << joined(differences(s, kDefaults));

    const auto d = decode_study(encode_study(s));
    ASSERT_TRUE(d.ok()) << listed(d.errors);
    const auto diff = differences(*d.value, s);
    EXPECT_TRUE(diff.empty()) << joined(diff);
}

TEST(ScenarioCodec, DegreeConversionRoundTripsExactlyForManyAngles) {
    for (int k = 0; k <= 6000; ++k) {
        const double rad = to_radians(k * 0.01);
        ASSERT_EQ(to_radians(to_degrees(rad)), rad) << k * 0.01;
    }
    // radians that no double of degrees maps to exactly come back within one ulp
    for (double rad = 0.0; rad < 1.0; rad += 0.0123456789)
        ASSERT_LE(std::fabs(to_radians(to_degrees(rad)) - rad), std::nextafter(rad, 2.0) - rad) << rad;
}

TEST(ScenarioCodec, ActiveRegionIsOnByDefaultAndRoundTripsWhenOff) {
    const auto on = decode_study(one_board());
    ASSERT_TRUE(on.ok()) << listed(on.errors);
    EXPECT_TRUE(on.value->run.active_region);
    EXPECT_EQ(encode_study(*on.value)["run"]["active_region"], true);
    json doc = one_board();
    doc["run"]["active_region"] = false;
    const auto off = decode_study(doc);
    ASSERT_TRUE(off.ok()) << listed(off.errors);
    EXPECT_FALSE(off.value->run.active_region);
    const json encoded = encode_study(*off.value);
    EXPECT_EQ(encoded["run"]["active_region"], false);
    const auto again = decode_study_text(encoded.dump());
    ASSERT_TRUE(again.ok()) << listed(again.errors);
    EXPECT_TRUE(differences(*again.value, *off.value).empty()) << joined(differences(*again.value, *off.value));
}

TEST(ScenarioCodec, ErrorsWithIllFormedUtf8StillSerialise) {
    json doc = one_board();
    doc["\xff\xfe"] = 1;
    doc["boards"][0]["name"] = "bad\xc3";
    const auto errors = errors_of(doc);
    ASSERT_EQ(errors.size(), 2u) << listed(errors);
    std::string text;
    EXPECT_NO_THROW(text = encode_errors(errors).dump());
    EXPECT_NE(text.find("\xEF\xBF\xBD"), std::string::npos) << text;
}

TEST(ScenarioCodec, EncodeErrorsGivesPointerAndMessage) {
    const json j = encode_errors({{"/boards/2/sidecut_radius_m", "-3 is below the minimum 1"}, {"", "x"}});
    ASSERT_TRUE(j.is_array());
    ASSERT_EQ(j.size(), 2u);
    EXPECT_EQ(j[0]["pointer"], "/boards/2/sidecut_radius_m");
    EXPECT_EQ(j[0]["message"], "-3 is below the minimum 1");
    EXPECT_EQ(j[1]["pointer"], "");
}

}  // namespace
}  // namespace snowdem::schema
