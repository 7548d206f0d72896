// The study document decoded field by field: unknown keys, wrong types,
// ranges, names, lists, and hostile documents (the example files:
// scenario_examples_test.cpp).
#include "schema/field_rules.h"
#include "schema/scenario_codec.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

namespace snowdem::schema {
namespace {

using nlohmann::json;
using namespace test;  // the suite's helpers: test_support.h

constexpr double kInf = std::numeric_limits<double>::infinity();

/// "b7" (written out so GCC 12 does not warn falsely on operator+ with to_string)
std::string numbered(const char* prefix, int k) {
    std::string s(prefix);
    s += std::to_string(k);
    return s;
}

/// The message of the error that one bad `value` at /section/key of a valid
/// one-board document gives; "" (and a failure) when there is none there.
std::string message_for(const std::string& section, const std::string& key, const json& value) {
    json doc = one_board();
    doc[section][key] = value;
    const auto errors = errors_of(doc);
    const FieldError* e = error_at(errors, "/" + section + "/" + key);
    if (!e) ADD_FAILURE() << "no error at /" << section << "/" << key << ": " << listed(errors);
    return e ? e->message : "";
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

// The rider at height: its fields decode, and a height out of range or an
// unknown key is an error that names the field.
TEST(ScenarioCodec, RiderAtHeightDecodesAndNamesItsBadFields) {
    json doc = one_board();
    doc["run"]["rider"] = {{"at_height", true}, {"com_height_m", 0.9}};
    const auto d = decode_study(doc);
    ASSERT_TRUE(d.ok()) << listed(d.errors);
    EXPECT_TRUE(d.value->run.rider.at_height);
    EXPECT_EQ(d.value->run.rider.com_height_m, 0.9);
    doc["run"]["rider"] = {{"com_height_m", 5.0}, {"knees", 1}};
    const auto errors = errors_of(doc);
    EXPECT_NE(error_at(errors, "/run/rider/com_height_m"), nullptr) << listed(errors);
    EXPECT_NE(error_at(errors, "/run/rider/knees"), nullptr) << listed(errors);
    EXPECT_EQ(errors.size(), 2u) << listed(errors);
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

TEST(ScenarioCodec, ActiveRegionThatIsNoBooleanIsAnError) {
    for (const json& bad : {json(1), json("true"), json(nullptr)}) {
        const std::string message = message_for("run", "active_region", bad);
        EXPECT_EQ(message.rfind("expected a boolean (true or false), got ", 0), 0u) << message;
    }
}

TEST(ScenarioCodec, StringWhereNumberGoesIsAnError) {
    EXPECT_EQ(message_for("run", "duration_s", "1.0"), "expected a number, got a string");
}

TEST(ScenarioCodec, NullWhereOnlyNumberGoesIsAnError) {
    EXPECT_EQ(message_for("run", "duration_s", nullptr), "expected a number, got null");
}

TEST(ScenarioCodec, BelowMinimumIsAnErrorNamingTheRange) {
    EXPECT_EQ(message_for("bed", "layers", 0), "0 is below the minimum 1 (allowed [1, 20])");
}

TEST(ScenarioCodec, AboveMaximumIsAnError) {
    EXPECT_EQ(message_for("run", "duration_s", 10.5), "10.5 is above the maximum 10 (allowed (0, 10])");
}

TEST(ScenarioCodec, ExclusiveMinimumRejectsTheBoundItself) {
    const std::string message = message_for("run", "duration_s", 0);
    EXPECT_EQ(message.rfind("0 is not above the exclusive minimum 0", 0), 0u) << message;
}

TEST(ScenarioCodec, FractionWhereIntegerGoesIsAnError) {
    EXPECT_EQ(message_for("bed", "layers", 2.5), "2.5 is not a whole number");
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

}  // namespace
}  // namespace snowdem::schema
