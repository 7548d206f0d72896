// The codec's entry points for encoding: a resolved study or board in the
// schema's form (every field from its table), and decoding errors as JSON or text.
#include "scenario_codec.h"

#include "error_list.h"
#include "field_rules.h"
#include "profile_codec.h"

#include <span>
#include <string>

namespace snowdem::schema {

using nlohmann::json;
using solver::BoardDesign;
using solver::Study;

namespace {

template <class T>
json encode_object(std::span<const Field<T>> table, const T& object) {
    json out = json::object();
    for (const auto& f : table) out[std::string(f.rule.key)] = encode_field(f, object);
    return out;
}

}  // namespace

json encode_board(const BoardDesign& board) {
    json out = encode_object(board_fields(), board);
    json flex = encode_object(flex_fields(), board.flex);
    for (const auto& f : profile_fields()) flex[std::string(f.values.key)] = encode_profile(board.flex.*f.member);
    out["flex"] = std::move(flex);
    return out;
}

json encode_study(const Study& study) {
    json doc = encode_object(study_fields(), study);
    doc["snow"] = encode_object(snow_fields(), study.snow);
    doc["bed"] = encode_object(bed_fields(), study.bed);
    json run = encode_object(run_fields(), study.run);
    run["edge_control"] = encode_object(edge_control_fields(), study.run.edge_control);
    run["rider"] = encode_object(rider_fields(), study.run.rider);
    run["torques"] = json::array();
    for (const auto& seg : study.run.torques) run["torques"].push_back(encode_object(torque_fields(), seg));
    doc["run"] = std::move(run);
    doc["boards"] = json::array();
    for (const auto& b : study.boards) doc["boards"].push_back(encode_board(b));
    json compare = encode_object(compare_fields(), study.compare);
    compare["margins"] = encode_object(margin_fields(), study.compare.margins);
    compare["decide_on"] = study.compare.decide_on;
    compare["pairs"] = json::array();
    for (const auto& p : study.compare.pairs) compare["pairs"].push_back(encode_object(pair_fields(), p));
    doc["compare"] = std::move(compare);
    if (!study.sweep.field.empty())
        doc["sweep"] = {{"field", study.sweep.field}, {"values", study.sweep.values},
                        {"fit", study.sweep.fit_inverse ? "inverse" : "linear"}};
    return doc;
}

json encode_errors(const std::vector<FieldError>& errors) {
    json out = json::array();
    for (const auto& e : errors) out.push_back({{"pointer", valid_utf8(e.pointer)}, {"message", valid_utf8(e.message)}});
    return out;
}

std::string format_errors(const std::vector<FieldError>& errors) {
    std::string out;
    for (const auto& e : errors) out += (e.pointer.empty() ? std::string("(document)") : e.pointer) + ": " + e.message + "\n";
    return out;
}

}  // namespace snowdem::schema
