// scenario.schema.json and the C++ field table state the same rules: every
// key, type, bound and default (defaults as the solver structs initialise them).
#include "schema/field_rules.h"
#include "schema/scenario_codec.h"
#include "schema/sweep_fields.h"
#include "solver/run_sweep.h"
#include "solver/snow_presets.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <set>

namespace snowdem::schema {
namespace {

using nlohmann::json;

/// The solver's defaults, as its structs initialise them. At namespace scope:
/// GCC 12 warns falsely (maybe-uninitialized) on aggregate-initialised Study{}.
template <class T>
const T kDefault;

json load_schema(const std::string& file) {
    const std::string text = test::schema_file(file);
    EXPECT_FALSE(text.empty()) << file << " not found under " << SNOWDEM_SCHEMA_DIR;
    return json::parse(text);
}

const json& defs() {
    static const json schema = load_schema("scenario.schema.json");
    return schema["$defs"];
}

/// Checks one bound ("minimum"/"exclusiveMinimum" or the maximum pair) of `holder`.
void expect_bound(const json& holder, const char* inclusive, const char* exclusive, double value, bool is_exclusive,
                  const std::string& where) {
    const char* present = is_exclusive ? exclusive : inclusive;
    const char* absent = is_exclusive ? inclusive : exclusive;
    ASSERT_TRUE(holder.contains(present)) << where << " lacks " << present;
    EXPECT_EQ(holder[present].get<double>(), value) << where << "." << present;
    EXPECT_FALSE(holder.contains(absent)) << where << " has " << absent;
}

/// The schema's object `def` and the C++ `table` (+ keys the codec handles itself) agree.
template <class T>
void expect_agreement(const json& def, std::span<const Field<T>> table, const std::set<std::string>& structural,
                      const std::string& where) {
    ASSERT_TRUE(def.contains("properties")) << where;
    const json& props = def["properties"];
    for (const auto& f : table) {
        const std::string key(f.rule.key);
        const std::string at = where + "." + key;
        ASSERT_TRUE(props.contains(key)) << at << " is in the C++ table but not in the schema";
        const json& p = props[key];
        ASSERT_TRUE(p.contains("description") && p["description"].is_string() &&
                    !p["description"].get<std::string>().empty())
            << at << " has no description";
        switch (f.rule.type) {
            case FieldType::number: EXPECT_EQ(p["type"], "number") << at; break;
            case FieldType::number_or_null: EXPECT_EQ(p["type"], json::array({"number", "null"})) << at; break;
            case FieldType::integer: EXPECT_EQ(p["type"], "integer") << at; break;
            case FieldType::vector3:
                EXPECT_EQ(p["type"], "array") << at;
                EXPECT_EQ(p["minItems"], 3) << at;
                EXPECT_EQ(p["maxItems"], 3) << at;
                EXPECT_EQ(p["items"]["type"], "number") << at;
                break;
            case FieldType::name:
                EXPECT_EQ(p["type"], "string") << at;
                EXPECT_EQ(p["pattern"], std::string(kNamePattern)) << at;
                EXPECT_EQ(p["minLength"].get<double>(), f.rule.minimum) << at;
                EXPECT_EQ(p["maxLength"].get<double>(), f.rule.maximum) << at;
                EXPECT_EQ(p["not"], json::parse(R"({"enum": [".", ".."]})")) << at;
                break;
            case FieldType::boolean:
                EXPECT_EQ(p["type"], "boolean") << at;
                EXPECT_FALSE(p.contains("minimum") || p.contains("maximum")) << at << ": a boolean has no range";
                break;
        }
        if (f.rule.type != FieldType::name && f.rule.type != FieldType::boolean) {
            const json& holder = f.rule.type == FieldType::vector3 ? p["items"] : p;
            expect_bound(holder, "minimum", "exclusiveMinimum", f.rule.minimum, f.rule.exclusive_minimum, at);
            expect_bound(holder, "maximum", "exclusiveMaximum", f.rule.maximum, f.rule.exclusive_maximum, at);
        }
        ASSERT_TRUE(p.contains("default")) << at << " has no default";
        EXPECT_EQ(p["default"], encode_field(f, kDefault<T>)) << at << ": schema default " << p["default"].dump()
                                                      << ", solver default " << encode_field(f, kDefault<T>).dump();
    }
    for (const auto& item : props.items()) {
        // a named copy, not a structured binding: clang before 16 cannot capture one in a lambda
        const std::string key = item.key();
        const bool in_table = std::any_of(table.begin(), table.end(), [&](const auto& f) { return f.rule.key == key; });
        EXPECT_TRUE(in_table || structural.count(key)) << where << "." << key << " is in the schema but not in C++";
    }
    if (where != "settings") {
        EXPECT_EQ(def["additionalProperties"], false) << where << " must forbid unknown keys";
    }
}

TEST(SchemaAgreement, SnowRulesMatchTheCodecTable) { expect_agreement(defs()["snow"], snow_fields(), {"preset"}, "snow"); }
// the schema's snow presets are the solver's, powder (the defaults) first
TEST(SchemaAgreement, SnowPresetsAreTheSolvers) {
    const json& preset = defs()["snow"]["properties"]["preset"];
    json names = json::array();
    for (const auto& p : solver::snow_presets()) names.push_back(std::string(p.name));
    EXPECT_EQ(preset["enum"], names);
    EXPECT_EQ(preset["type"], "string");
    EXPECT_EQ(preset["default"], names[0]);
    solver::Study powder;
    powder.snow = *solver::find_snow_preset("powder");
    EXPECT_EQ(encode_study(powder)["snow"], encode_study(solver::Study{})["snow"]);
}
TEST(SchemaAgreement, BedRulesMatchTheCodecTable) { expect_agreement(defs()["bed"], bed_fields(), {}, "bed"); }
TEST(SchemaAgreement, RunRulesMatchTheCodecTable) {
    expect_agreement(defs()["run"], run_fields(), {"edge_control", "rider", "torques"}, "run");
}
TEST(SchemaAgreement, EdgeControlRulesMatchTheCodecTable) {
    expect_agreement(defs()["edge_control"], edge_control_fields(), {}, "edge_control");
}
TEST(SchemaAgreement, RiderRulesMatchTheCodecTable) {
    expect_agreement(defs()["rider"], rider_fields(), {}, "rider");
}
TEST(SchemaAgreement, TorqueSegmentRulesMatchTheCodecTable) {
    expect_agreement(defs()["torque_segment"], torque_fields(), {}, "torque_segment");
}
TEST(SchemaAgreement, BoardRulesMatchTheCodecTable) {
    expect_agreement(defs()["board"], board_fields(), {"flex"}, "board");
}
TEST(SchemaAgreement, BoardFlexRulesMatchTheCodecTable) {
    std::set<std::string> profiles;
    for (const auto& f : profile_fields()) profiles.insert(std::string(f.values.key));
    expect_agreement(defs()["board_flex"], flex_fields(), profiles, "board_flex");
    const json& flex = defs()["board"]["properties"]["flex"];
    EXPECT_EQ(flex["$ref"], "#/$defs/board_flex");
    EXPECT_EQ(flex["default"], encode_board(kDefault<solver::BoardDesign>)["flex"]);
}
// each profile: null (derived) or {x_m, value} with the codec's station
// limits and value range
TEST(SchemaAgreement, FlexProfileRulesMatchTheCodec) {
    const json& props = defs()["board_flex"]["properties"];
    for (const auto& f : profile_fields()) {
        const std::string key(f.values.key), at = "board_flex." + key;
        ASSERT_TRUE(props.contains(key)) << at;
        const json& p = props[key];
        EXPECT_TRUE(p.contains("description")) << at;
        EXPECT_EQ(p["type"], json::array({"object", "null"})) << at;
        EXPECT_TRUE(p["default"].is_null()) << at;
        EXPECT_EQ(p["additionalProperties"], false) << at;
        EXPECT_EQ(p["required"], json::array({"x_m", "value"})) << at;
        for (const char* list : {"x_m", "value"}) {
            const json& a = p["properties"][list];
            EXPECT_EQ(a["type"], "array") << at << "." << list;
            EXPECT_EQ(a["minItems"].get<std::size_t>(), kMinProfileStations) << at << "." << list;
            EXPECT_EQ(a["maxItems"].get<std::size_t>(), kMaxProfileStations) << at << "." << list;
            EXPECT_EQ(a["items"]["type"], "number") << at << "." << list;
        }
        const json& x = p["properties"]["x_m"]["items"];
        expect_bound(x, "minimum", "exclusiveMinimum", -kProfileReach_m, false, at + ".x_m");
        expect_bound(x, "maximum", "exclusiveMaximum", kProfileReach_m, false, at + ".x_m");
        const json& v = p["properties"]["value"]["items"];
        expect_bound(v, "minimum", "exclusiveMinimum", f.values.minimum, f.values.exclusive_minimum, at + ".value");
        expect_bound(v, "maximum", "exclusiveMaximum", f.values.maximum, f.values.exclusive_maximum, at + ".value");
    }
}
TEST(SchemaAgreement, StudyRulesMatchTheCodecTable) {
    expect_agreement(defs()["settings"], study_fields(), {"snow", "bed", "run"}, "settings");
}

TEST(SchemaAgreement, CompareRulesMatchTheCodecTables) {
    expect_agreement(defs()["compare"], compare_fields(), {"decide_on", "margins", "pairs"}, "compare");
    expect_agreement(defs()["margins"], margin_fields(), {}, "margins");
    expect_agreement(defs()["pair"], pair_fields(), {}, "pair");
    const json schema = load_schema("scenario.schema.json");
    EXPECT_EQ(schema["properties"]["compare"]["$ref"], "#/$defs/compare");
    const json& pairs = defs()["compare"]["properties"]["pairs"];
    EXPECT_EQ(pairs["maxItems"].get<std::size_t>(), kMaxComparedPairs);
    EXPECT_EQ(pairs["items"]["$ref"], "#/$defs/pair");
}

TEST(SchemaAgreement, StructureAndListLimitsMatchTheCodec) {
    const json schema = load_schema("scenario.schema.json");
    EXPECT_EQ(schema["$schema"], "https://json-schema.org/draft/2020-12/schema");
    EXPECT_EQ(schema["anyOf"], json::parse(R"([{"required": ["boards"]}, {"required": ["sweep"]}])"));
    EXPECT_EQ(schema["properties"]["sweep"]["$ref"], "#/$defs/sweep");
    EXPECT_EQ(defs()["sweep"]["properties"]["steps"]["maximum"].get<std::size_t>(), kMaxBoards);
    EXPECT_EQ(schema["unevaluatedProperties"], false);
    EXPECT_EQ(schema["$ref"], "#/$defs/settings");
    const json& boards = schema["properties"]["boards"];
    EXPECT_EQ(boards["minItems"].get<std::size_t>(), kMinBoards);
    EXPECT_EQ(boards["maxItems"].get<std::size_t>(), kMaxBoards);
    EXPECT_EQ(boards["items"]["$ref"], "#/$defs/board");
    const json& settings = defs()["settings"]["properties"];
    EXPECT_EQ(settings["snow"]["$ref"], "#/$defs/snow");
    EXPECT_EQ(settings["bed"]["$ref"], "#/$defs/bed");
    EXPECT_EQ(settings["run"]["$ref"], "#/$defs/run");
    const json& torques = defs()["run"]["properties"]["torques"];
    EXPECT_EQ(torques["type"], "array");
    EXPECT_EQ(torques["maxItems"].get<std::size_t>(), kMaxTorqueSegments);
    EXPECT_EQ(torques["items"]["$ref"], "#/$defs/torque_segment");
    // the default load program is the solver's
    EXPECT_EQ(torques["default"], encode_study(kDefault<solver::Study>)["run"]["torques"]);
}

TEST(SchemaAgreement, SweepFieldsAreTheCodecsBoardAndRunKeys) {
    EXPECT_EQ(defs()["sweep"]["properties"]["field"]["enum"], json(sweep_field_keys()));
    // every run parameter the solver sweeps has the run table's rule, in the run's own unit
    for (const auto& f : solver::run_sweep_fields()) {
        const FieldRule* rule = sweep_field_rule(f.field);
        ASSERT_NE(rule, nullptr) << f.field;
        EXPECT_EQ(rule->type, FieldType::number) << f.field;
        EXPECT_EQ(rule->unit, FieldUnit::same) << f.field;
        EXPECT_EQ(std::string(f.field).substr(std::string(f.field).rfind('.') + 1), rule->key) << f.field;
    }
}

TEST(SchemaAgreement, EncodedStudyUsesOnlySchemaKeys) {
    const json doc = encode_study(solver::paper_study());
    const auto keys_of = [](const json& def) {
        std::set<std::string> keys;
        for (const auto& [k, v] : def["properties"].items()) keys.insert(k);
        return keys;
    };
    const auto expect_keys = [&](const json& object, std::set<std::string> allowed, const std::string& where) {
        std::set<std::string> present;
        for (const auto& [k, v] : object.items()) present.insert(k);
        EXPECT_EQ(present, allowed) << where;  // fully resolved: every schema key written
    };
    std::set<std::string> top = keys_of(defs()["settings"]);
    top.insert("boards");
    top.insert("compare");  // "sweep" only when the study sweeps
    expect_keys(doc, top, "study");
    std::set<std::string> snow_keys = keys_of(defs()["snow"]);
    snow_keys.erase("preset");  // a shorthand of the input: the encoded snow is its fields, resolved
    expect_keys(doc["snow"], snow_keys, "snow");
    expect_keys(doc["bed"], keys_of(defs()["bed"]), "bed");
    expect_keys(doc["run"], keys_of(defs()["run"]), "run");
    expect_keys(doc["run"]["torques"][0], keys_of(defs()["torque_segment"]), "torque");
    expect_keys(doc["boards"][0], keys_of(defs()["board"]), "board");
    expect_keys(doc["boards"][0]["flex"], keys_of(defs()["board_flex"]), "board_flex");
}

TEST(SchemaAgreement, RunRequestSchemaReusesTheStudyDefinitions) {
    const json schema = load_schema("run_request.schema.json");
    EXPECT_EQ(schema["required"], json::array({"board"}));
    EXPECT_EQ(schema["additionalProperties"], false);
    EXPECT_EQ(schema["properties"]["board"]["$ref"], "scenario.schema.json#/$defs/board");
    EXPECT_EQ(schema["properties"]["scenario"]["$ref"], "scenario.schema.json#/$defs/settings");
    EXPECT_EQ(schema["properties"]["scenario"]["unevaluatedProperties"], false);
}

}  // namespace
}  // namespace snowdem::schema
