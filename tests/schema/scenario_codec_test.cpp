// The study document: defaults, round trip, and every kind of bad field
// (the example files: scenario_examples_test.cpp).
#include "schema/field_rules.h"
#include "schema/scenario_codec.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace snowdem::schema {
namespace {

using nlohmann::json;
using test::differences;
using test::error_at;
using test::errors_of;
using test::joined;
using test::listed;
using test::one_board;

constexpr double kInf = std::numeric_limits<double>::infinity();
const solver::Study kDefaults;  // named, not a temporary: GCC 12 warns falsely on Study{} temporaries

/// "b7" (written out so GCC 12 does not warn falsely on operator+ with to_string)
std::string numbered(const char* prefix, int k) {
    std::string s(prefix);
    s += std::to_string(k);
    return s;
}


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
    s.run.active_region = true;
    s.run.active_region_margin_m = 0.08;
    s.run.active_region_wake_speed_m_s = 0.004;
    s.run.active_region_start_margin_m = 0.25;
    s.run.active_region_start_s = 0.3;
    s.run.mixed_precision = false;  // (the default is true)
    s.run.edge_control = {true, -35.0, 0.05, 0.3, 800.0, 12.0, 15000.0, 250.0};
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
    EXPECT_EQ(differences(s, kDefaults).size(), 71u) << joined(differences(s, kDefaults));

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

TEST(ScenarioCodec, UnknownTopLevelKeyIsAnError) {
    json doc = one_board();
    doc["colour"] = "red";
    const auto errors = errors_of(doc);
    const FieldError* e = error_at(errors, "/colour");
    ASSERT_NE(e, nullptr) << listed(errors);
    EXPECT_NE(e->message.find("unknown key"), std::string::npos);
}

TEST(ScenarioCodec, UnknownNestedKeysAreErrors) {
    json doc = one_board();
    doc["snow"]["colour"] = 1;
    doc["boards"][0]["wax"] = true;
    doc["run"]["torques"] = json::array({{{"start_s", 0}, {"spin", 1}}});
    doc["run"]["edge_control"] = {{"gain", 3}};
    const auto errors = errors_of(doc);
    EXPECT_NE(error_at(errors, "/snow/colour"), nullptr) << listed(errors);
    EXPECT_NE(error_at(errors, "/boards/0/wax"), nullptr) << listed(errors);
    EXPECT_NE(error_at(errors, "/run/torques/0/spin"), nullptr) << listed(errors);
    EXPECT_NE(error_at(errors, "/run/edge_control/gain"), nullptr) << listed(errors);
    EXPECT_EQ(errors.size(), 4u) << listed(errors);
}

TEST(ScenarioCodec, KeyWithSlashIsEscapedInPointer) {
    json doc = one_board();
    doc["snow"]["a/b~c"] = 1;
    const auto errors = errors_of(doc);
    EXPECT_NE(error_at(errors, "/snow/a~1b~0c"), nullptr) << listed(errors);
}

TEST(ScenarioCodec, WrongTypeIsAnError) {
    json doc = one_board();
    doc["snow"]["restitution"] = true;
    doc["bed"] = json::array();
    doc["boards"][0]["inertia_kg_m2"] = 0.5;
    const auto errors = errors_of(doc);
    const FieldError* e = error_at(errors, "/snow/restitution");
    ASSERT_NE(e, nullptr) << listed(errors);
    EXPECT_EQ(e->message, "expected a number, got a boolean");
    ASSERT_NE(error_at(errors, "/bed"), nullptr) << listed(errors);
    EXPECT_EQ(error_at(errors, "/bed")->message, "expected an object, got an array");
    EXPECT_NE(error_at(errors, "/boards/0/inertia_kg_m2"), nullptr) << listed(errors);
}

TEST(ScenarioCodec, ActiveRegionIsOffByDefaultAndRoundTripsWhenOn) {
    const auto off = decode_study(one_board());
    ASSERT_TRUE(off.ok()) << listed(off.errors);
    EXPECT_FALSE(off.value->run.active_region);
    EXPECT_EQ(encode_study(*off.value)["run"]["active_region"], false);
    json doc = one_board();
    doc["run"]["active_region"] = true;
    const auto on = decode_study(doc);
    ASSERT_TRUE(on.ok()) << listed(on.errors);
    EXPECT_TRUE(on.value->run.active_region);
    const json encoded = encode_study(*on.value);
    EXPECT_EQ(encoded["run"]["active_region"], true);
    const auto again = decode_study_text(encoded.dump());
    ASSERT_TRUE(again.ok()) << listed(again.errors);
    EXPECT_TRUE(differences(*again.value, *on.value).empty()) << joined(differences(*again.value, *on.value));
}

TEST(ScenarioCodec, ActiveRegionThatIsNoBooleanIsAnError) {
    for (const json& bad : {json(1), json("true"), json(nullptr)}) {
        json doc = one_board();
        doc["run"]["active_region"] = bad;
        const auto errors = errors_of(doc);
        const FieldError* e = error_at(errors, "/run/active_region");
        ASSERT_NE(e, nullptr) << listed(errors);
        EXPECT_EQ(e->message.rfind("expected a boolean (true or false), got ", 0), 0u) << e->message;
    }
}

TEST(ScenarioCodec, StringWhereNumberGoesIsAnError) {
    json doc = one_board();
    doc["run"]["duration_s"] = "1.0";
    const auto errors = errors_of(doc);
    const FieldError* e = error_at(errors, "/run/duration_s");
    ASSERT_NE(e, nullptr) << listed(errors);
    EXPECT_EQ(e->message, "expected a number, got a string");
}

TEST(ScenarioCodec, NullWhereOnlyNumberGoesIsAnError) {
    json doc = one_board();
    doc["run"]["duration_s"] = nullptr;
    const auto errors = errors_of(doc);
    ASSERT_NE(error_at(errors, "/run/duration_s"), nullptr) << listed(errors);
}

TEST(ScenarioCodec, BelowMinimumIsAnErrorNamingTheRange) {
    json doc = one_board();
    doc["bed"]["layers"] = 0;
    const auto errors = errors_of(doc);
    const FieldError* e = error_at(errors, "/bed/layers");
    ASSERT_NE(e, nullptr) << listed(errors);
    EXPECT_EQ(e->message, "0 is below the minimum 1 (allowed [1, 20])");
}

TEST(ScenarioCodec, AboveMaximumIsAnError) {
    json doc = one_board();
    doc["run"]["duration_s"] = 10.5;
    const auto errors = errors_of(doc);
    const FieldError* e = error_at(errors, "/run/duration_s");
    ASSERT_NE(e, nullptr) << listed(errors);
    EXPECT_EQ(e->message, "10.5 is above the maximum 10 (allowed (0, 10])");
}

TEST(ScenarioCodec, ExclusiveMinimumRejectsTheBoundItself) {
    json doc = one_board();
    doc["run"]["duration_s"] = 0;
    const auto errors = errors_of(doc);
    const FieldError* e = error_at(errors, "/run/duration_s");
    ASSERT_NE(e, nullptr) << listed(errors);
    EXPECT_EQ(e->message.rfind("0 is not above the exclusive minimum 0", 0), 0u) << e->message;
}

TEST(ScenarioCodec, FractionWhereIntegerGoesIsAnError) {
    json doc = one_board();
    doc["bed"]["layers"] = 2.5;
    const auto errors = errors_of(doc);
    const FieldError* e = error_at(errors, "/bed/layers");
    ASSERT_NE(e, nullptr) << listed(errors);
    EXPECT_EQ(e->message, "2.5 is not a whole number");
}

TEST(ScenarioCodec, WholeFloatIsAcceptedAsInteger) {
    json doc = one_board();
    doc["bed"]["layers"] = 3.0;
    const auto d = decode_study(doc);
    ASSERT_TRUE(d.ok()) << listed(d.errors);
    EXPECT_EQ(d.value->bed.layers, 3);
}

TEST(ScenarioCodec, MissingBoardsIsAnError) {
    const auto errors = errors_of(json::object());
    const FieldError* e = error_at(errors, "/boards");
    ASSERT_NE(e, nullptr) << listed(errors);
    EXPECT_NE(e->message.find("required"), std::string::npos);
}

TEST(ScenarioCodec, EmptyBoardsIsAnError) {
    const auto errors = errors_of(json::parse(R"({"boards": []})"));
    ASSERT_NE(error_at(errors, "/boards"), nullptr) << listed(errors);
}

TEST(ScenarioCodec, MoreThanSixtyFourBoardsIsAnError) {
    json doc = json::object();
    for (int k = 0; k < 65; ++k) doc["boards"].push_back({{"name", numbered("b", k)}});
    const auto errors = errors_of(doc);
    ASSERT_NE(error_at(errors, "/boards"), nullptr) << listed(errors);
    doc["boards"].erase(64);
    EXPECT_TRUE(decode_study(doc).ok());
}

TEST(ScenarioCodec, DuplicateBoardNamesAreAnError) {
    const auto errors =
        errors_of(json::parse(R"({"boards": [{"name": "R5"}, {"name": "R10"}, {"name": "R5", "sidecut_radius_m": 5}]})"));
    const FieldError* e = error_at(errors, "/boards/2/name");
    ASSERT_NE(e, nullptr) << listed(errors);
    EXPECT_NE(e->message.find("/boards/0/name"), std::string::npos) << e->message;
    EXPECT_EQ(errors.size(), 1u) << listed(errors);
    // two boards without names both get the default name
    EXPECT_NE(error_at(errors_of(json::parse(R"({"boards": [{}, {}]})")), "/boards/1/name"), nullptr);
}

TEST(ScenarioCodec, NamesUnsafeAsDirectoryNamesAreErrors) {
    for (const char* bad : {"../etc", "a/b", "", "..", ".", "with space", "tab\t", "\xC3\xA9t\xC3\xA9", "R5\n"}) {
        json doc = one_board();
        doc["boards"][0]["name"] = bad;
        const auto errors = errors_of(doc);
        EXPECT_NE(error_at(errors, "/boards/0/name"), nullptr) << "name '" << bad << "': " << listed(errors);
    }
    json doc = one_board();
    doc["boards"][0]["name"] = std::string(65, 'a');
    EXPECT_NE(error_at(errors_of(doc), "/boards/0/name"), nullptr);
    doc["boards"][0]["name"] = std::string(64, 'a');
    EXPECT_TRUE(decode_study(doc).ok());
    doc["name"] = "a b";
    EXPECT_NE(error_at(errors_of(doc), "/name"), nullptr);
}

TEST(ScenarioCodec, SidecutBelowMinimumNamesTheExactPointer) {
    const auto errors = errors_of(json::parse(R"({"boards": [
        {"name": "straight"}, {"name": "R15", "sidecut_radius_m": 15},
        {"name": "bad", "sidecut_radius_m": -3}, {"name": "R5", "sidecut_radius_m": 5}]})"));
    ASSERT_EQ(errors.size(), 1u) << listed(errors);
    EXPECT_EQ(errors[0].pointer, "/boards/2/sidecut_radius_m");
    EXPECT_EQ(errors[0].message, "-3 is below the minimum 1 (allowed [1, 1000] or null (infinity))");
}

TEST(ScenarioCodec, EveryFieldErrorIsReportedTogether) {
    json doc = json::parse(R"({"boards": [{"name": "a", "sidecut_radius_m": 0.5}, {"name": "b", "width_m": "wide"}]})");
    doc["snow"]["restitution"] = 1.5;
    doc["bed"]["layers"] = -1;
    doc["run"]["torques"] = json::array({{{"torque_Nm", {0, 0}}}, {{"torque_Nm", {0, 9999, 0}}}});
    doc["extra"] = 1;
    const auto errors = errors_of(doc);
    for (const char* p : {"/boards/0/sidecut_radius_m", "/boards/1/width_m", "/snow/restitution", "/bed/layers",
                          "/run/torques/0/torque_Nm", "/run/torques/1/torque_Nm/1", "/extra"})
        EXPECT_NE(error_at(errors, p), nullptr) << p << " missing from:\n" << listed(errors);
    EXPECT_EQ(errors.size(), 7u) << listed(errors);
}

TEST(ScenarioCodec, CrossFieldRulesOfSolverCheckPointAtTheField) {
    const auto errors = errors_of(json::parse(R"({"boards": [
        {"name": "long_edge", "effective_edge_m": 1.6, "length_m": 1.5},
        {"name": "ok"},
        {"name": "deep", "sidecut_radius_m": 1.2, "width_m": 0.3}]})"));
    const FieldError* edge = error_at(errors, "/boards/0/effective_edge_m");
    ASSERT_NE(edge, nullptr) << listed(errors);
    EXPECT_NE(edge->message.find("1.6"), std::string::npos) << edge->message;
    const FieldError* deep = error_at(errors, "/boards/2/sidecut_radius_m");
    ASSERT_NE(deep, nullptr) << listed(errors);
    EXPECT_NE(deep->message.find("sidecut deeper than half the width"), std::string::npos) << deep->message;
    EXPECT_EQ(errors.size(), 2u) << listed(errors);
}

TEST(ScenarioCodec, StartBeyondTheBedIsAnError) {
    json doc = one_board();
    doc["bed"]["length_m"] = 2.0;
    doc["run"]["start_from_uphill_m"] = 3.0;
    const auto errors = errors_of(doc);
    ASSERT_NE(error_at(errors, "/run/start_from_uphill_m"), nullptr) << listed(errors);
}

TEST(ScenarioCodec, TorqueEndingBeforeItStartsIsAnError) {
    json doc = one_board();
    doc["run"]["torques"] = json::array({{{"start_s", 0.5}, {"end_s", 0.2}, {"torque_Nm", {0, 0, 1}}}});
    const auto errors = errors_of(doc);
    ASSERT_NE(error_at(errors, "/run/torques/0"), nullptr) << listed(errors);
    // an omitted end_s means "to the end of the run"
    doc["run"]["torques"][0].erase("end_s");
    const auto d = decode_study(doc);
    ASSERT_TRUE(d.ok()) << listed(d.errors);
    EXPECT_TRUE(std::isinf(d.value->run.torques[0].end_s));
}

TEST(ScenarioCodec, VectorOfWrongLengthOrRangeIsAnError) {
    json doc = one_board();
    doc["boards"][0]["inertia_kg_m2"] = {0.02, 0.62};
    auto errors = errors_of(doc);
    ASSERT_NE(error_at(errors, "/boards/0/inertia_kg_m2"), nullptr) << listed(errors);
    doc["boards"][0]["inertia_kg_m2"] = {0.02, 0, 0.65};
    errors = errors_of(doc);
    ASSERT_NE(error_at(errors, "/boards/0/inertia_kg_m2/1"), nullptr) << listed(errors);
}

TEST(ScenarioCodec, TooManyTorqueSegmentsIsAnError) {
    json doc = one_board();
    for (int k = 0; k < 17; ++k) doc["run"]["torques"].push_back({{"start_s", 0}});
    ASSERT_NE(error_at(errors_of(doc), "/run/torques"), nullptr);
}

TEST(ScenarioCodec, EmptyTorqueListMeansNoLoads) {
    json doc = one_board();
    doc["run"]["torques"] = json::array();
    const auto d = decode_study(doc);
    ASSERT_TRUE(d.ok()) << listed(d.errors);
    EXPECT_TRUE(d.value->run.torques.empty());
}

TEST(ScenarioCodec, DocumentThatIsNoObjectIsAnError) {
    for (const json& doc : {json::array(), json(3), json("x"), json(nullptr)}) {
        const auto errors = errors_of(doc);
        ASSERT_EQ(errors.size(), 1u);
        EXPECT_EQ(errors[0].pointer, "");
    }
}

TEST(ScenarioCodec, NonFiniteNumberBuiltInMemoryIsAnError) {
    json doc = one_board();
    doc["snow"]["restitution"] = std::nan("");
    doc["boards"][0]["sidecut_radius_m"] = kInf;
    const auto errors = errors_of(doc);
    EXPECT_NE(error_at(errors, "/snow/restitution"), nullptr) << listed(errors);
    EXPECT_NE(error_at(errors, "/boards/0/sidecut_radius_m"), nullptr) << listed(errors);
}

TEST(ScenarioCodec, HugeIntegerIsARangeErrorNotAnOverflow) {
    json doc = one_board();
    doc["bed"]["seed"] = -1;
    doc["bed"]["layers"] = std::numeric_limits<std::int64_t>::max();
    doc["bed_count"] = std::numeric_limits<std::uint64_t>::max();
    const auto errors = errors_of(doc);
    EXPECT_NE(error_at(errors, "/bed/seed"), nullptr) << listed(errors);
    EXPECT_NE(error_at(errors, "/bed/layers"), nullptr) << listed(errors);
    EXPECT_NE(error_at(errors, "/bed_count"), nullptr) << listed(errors);
}

TEST(ScenarioCodec, ErrorListIsCappedForHostileDocuments) {
    json doc = one_board();
    for (int k = 0; k < 1000; ++k) doc[numbered("k", k)] = k;
    const auto errors = errors_of(doc);
    ASSERT_EQ(errors.size(), kMaxErrors + 1);
    EXPECT_EQ(errors.back().pointer, "");
    EXPECT_NE(errors.back().message.find("900 more"), std::string::npos) << errors.back().message;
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
