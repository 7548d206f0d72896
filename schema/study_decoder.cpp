#include "study_decoder.h"

#include "profile_codec.h"
#include "sweep_fields.h"

#include "solver/snow_presets.h"
#include "solver/study_metrics.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace snowdem::schema {

using nlohmann::json;
using solver::BoardDesign;
using solver::Study;
using solver::TorqueSegment;

void StudyDecoder::study(const json& doc, const StudyLayout& at, Study& s, bool with_boards) {
    if (!expect_object(doc, at.scenario)) return;
    if (with_boards) leaves(doc, at.scenario, study_fields(), s, {"snow", "bed", "run", "boards", "compare", "sweep"});
    else leaves(doc, at.scenario, study_fields(), s, {"snow", "bed", "run"});
    if (doc.contains("snow") && expect_object(doc["snow"], at.scenario + "/snow"))
        snow(doc["snow"], at.scenario + "/snow", s.snow);
    child_leaves(doc, at.scenario, "bed", bed_fields(), s.bed);
    if (doc.contains("run") && expect_object(doc["run"], at.scenario + "/run")) run(doc["run"], at, s.run);
    const bool swept_board = with_boards && doc.contains("sweep") && doc["sweep"].is_object() && doc["sweep"].contains("board");
    if (with_boards && swept_board && doc.contains("boards"))
        errors.add("/boards", "a sweep with a board makes the boards: give one or the other");
    else if (with_boards && !swept_board)
        boards(doc, s);
    if (with_boards && doc.contains("sweep")) sweep(doc["sweep"], s);
    if (with_boards && doc.contains("compare")) compare(doc["compare"], s.compare);
}

bool StudyDecoder::board(const json& doc, const std::string& ptr, BoardDesign& b) {
    const std::size_t before = errors.size();
    if (expect_object(doc, ptr)) {
        leaves(doc, ptr, board_fields(), b, {"flex"});
        if (doc.contains("flex")) flex(doc["flex"], ptr + "/flex", b.flex);
    }
    return errors.size() == before;
}

// A preset fills every snow field; the keys given beside it override them.
void StudyDecoder::snow(const json& doc, const std::string& ptr, solver::SnowParams& out) {
    if (doc.contains("preset")) {
        const json& v = doc["preset"];
        const solver::SnowParams* preset = v.is_string() ? solver::find_snow_preset(v.get<std::string>()) : nullptr;
        if (preset) {
            out = *preset;
        } else {
            std::string names;
            for (const auto& p : solver::snow_presets()) names += (names.empty() ? "" : ", ") + std::string(p.name);
            errors.add(ptr + "/preset", "must be one of " + names);
        }
    }
    leaves(doc, ptr, snow_fields(), out, {"preset"});
}

void StudyDecoder::flex(const json& doc, const std::string& ptr, solver::BoardFlex& out) {
    if (!expect_object(doc, ptr)) return;
    std::vector<std::string_view> profiles;
    for (const auto& f : profile_fields()) profiles.push_back(f.values.key);
    leaves(doc, ptr, flex_fields(), out, profiles);
    for (const auto& f : profile_fields())
        if (doc.contains(f.values.key))
            if (auto table = decode_profile(doc[f.values.key], child_pointer(ptr, f.values.key), f.values, errors))
                out.*f.member = std::move(*table);
}

void StudyDecoder::run(const json& doc, const StudyLayout& at, solver::RunParams& run) {
    const std::string ptr = at.scenario + "/run";
    leaves(doc, ptr, run_fields(), run, {"edge_control", "rider", "torques"});
    child_leaves(doc, ptr, "edge_control", edge_control_fields(), run.edge_control);
    child_leaves(doc, ptr, "rider", rider_fields(), run.rider);
    const json* list = bounded_array(doc, ptr, "torques", kMaxTorqueSegments, "segments");
    if (!list) return;
    std::vector<TorqueSegment> segments(list->size());
    for (std::size_t k = 0; k < list->size(); ++k) {
        const std::string p = child_pointer(ptr + "/torques", k);
        if (expect_object((*list)[k], p)) leaves((*list)[k], p, torque_fields(), segments[k], {});
    }
    run.torques = std::move(segments);
}

/// {"board", "field", "values" | "from", "to", "steps", "fit"}: with a
/// board, the study's boards are made from it; without, the boards given
/// must hold the values (an encoded sweep). A run parameter's values stay in
/// the sweep: each board's run takes its own (solver::one_board_study).
void StudyDecoder::sweep(const json& doc, Study& s) {
    const std::string ptr = "/sweep";
    if (!expect_object(doc, ptr)) return;
    for (const auto& item : doc.items())
        if (!std::set<std::string>{"board", "field", "values", "from", "to", "steps", "fit"}.count(item.key()))
            errors.add(child_pointer(ptr, item.key()), "unknown key; allowed keys here: board, field, values, from, to, steps, fit");
    solver::SweepParams& w = s.sweep;
    const std::string key = doc.contains("field") && doc["field"].is_string() ? doc["field"].get<std::string>() : "";
    const FieldRule* rule = sweep_field_rule(key);
    if (!rule) {
        std::string keys;
        for (const std::string& k : sweep_field_keys()) keys += (keys.empty() ? "" : ", ") + k;
        return errors.add(ptr + "/field", "is required: a numeric board key or a run parameter (" + keys + ")");
    }
    const Field<BoardDesign>* board_field = swept_board_field(key);  // nullptr: a run parameter
    if (!board_field && key.starts_with("run.edge_control.") && !s.run.edge_control.enabled)
        errors.add(ptr + "/field", key + " acts only on a rider who holds the edge: set run.edge_control.enabled");
    w.field = key;
    if (doc.contains("fit")) {
        if (doc["fit"] == "inverse") w.fit_inverse = true;
        else if (doc["fit"] != "linear") errors.add(ptr + "/fit", "must be \"linear\" or \"inverse\" (against 1 / value)");
    }
    if (doc.contains("values") == (doc.contains("from") || doc.contains("to") || doc.contains("steps")))
        return errors.add(ptr, "needs either values or from, to and steps");
    if (doc.contains("values")) {
        const json& list = doc["values"];
        if (!expect_array(list, ptr + "/values")) return;
        for (std::size_t k = 0; k < list.size(); ++k)
            if (const auto x = number(list[k], child_pointer(ptr + "/values", k), *rule)) w.values.push_back(*x);
    } else {
        const auto from = doc.contains("from") ? number(doc["from"], ptr + "/from", *rule) : std::nullopt;
        const auto to = doc.contains("to") ? number(doc["to"], ptr + "/to", *rule) : std::nullopt;
        const FieldRule steps_rule{"steps", FieldType::integer, 2, double(kMaxBoards)};
        const auto steps = doc.contains("steps") ? number(doc["steps"], ptr + "/steps", steps_rule) : std::nullopt;
        if (!from || !to || !steps) return errors.add(ptr, "needs from, to and steps (2 to 64)");
        for (int k = 0; k < int(*steps); ++k) w.values.push_back(*from + (*to - *from) * k / (*steps - 1));
    }
    if (w.values.size() < 2 || w.values.size() > kMaxBoards)
        return errors.add(ptr + "/values", "needs 2 to " + std::to_string(kMaxBoards) + " values");
    if (w.fit_inverse)
        for (double v : w.values)
            if (!(std::isfinite(v) && v != 0)) return errors.add(ptr + "/fit", "inverse needs finite, non-zero values");
    if (!doc.contains("board")) {  // the boards given must be the sweep's
        if (s.boards.size() != w.values.size())
            return errors.add(ptr + "/values", "has " + std::to_string(w.values.size()) + " values for " +
                                                  std::to_string(s.boards.size()) + " boards");
        for (std::size_t k = 0; board_field && k < s.boards.size(); ++k)
            if (encode_field(*board_field, s.boards[k]) != json(w.values[k]))
                errors.add(child_pointer("/boards", k) + "/" + w.field, "differs from the sweep's value " + format_number(w.values[k]));
        return;
    }
    json base = doc["board"];
    if (!expect_object(base, ptr + "/board")) return;
    // a board named by the value: R5, R7.5; a run sweep's unnamed board by its key, initial_speed_m_s_2
    const std::string name = base.value("name", board_field ? std::string("board") : key.substr(key.rfind('.') + 1) + "_");
    s.boards.clear();
    std::map<std::string, std::size_t> first_with_name;
    for (std::size_t k = 0; k < w.values.size(); ++k) {
        json one = base;
        if (board_field) one[w.field] = w.values[k];
        one["name"] = name + format_number(w.values[k]);
        BoardDesign b;
        if (!board(one, ptr + "/board", b)) return;
        if (const auto [it, fresh] = first_with_name.emplace(b.name, k); !fresh)
            return errors.add(child_pointer(ptr + "/values", k), "repeats the value at /sweep/values/" + std::to_string(it->second));
        s.boards.push_back(b);
    }
}

/// ["final_lateral_m", ...]: at least one metric key, each once.
void StudyDecoder::decide_on(const json& list, const std::string& ptr, solver::CompareParams& c) {
    if (!expect_array(list, ptr)) return;
    if (list.empty()) return errors.add(ptr, "must name at least one metric");
    std::string keys;
    for (const solver::StudyMetric& m : solver::study_metrics()) keys += (keys.empty() ? "" : ", ") + std::string(m.key);
    std::vector<std::string> names;
    for (std::size_t k = 0; k < list.size(); ++k) {
        const std::string p = child_pointer(ptr, k);
        const auto& metrics = solver::study_metrics();
        if (!list[k].is_string() || std::none_of(metrics.begin(), metrics.end(), [&](const solver::StudyMetric& m) {
                return m.key == list[k].get<std::string>();
            })) {
            errors.add(p, "must be a metric: one of " + keys);
            continue;
        }
        const std::string name = list[k].get<std::string>();
        if (std::find(names.begin(), names.end(), name) != names.end()) errors.add(p, "names " + name + " twice");
        names.push_back(name);
    }
    c.decide_on = std::move(names);
}

void StudyDecoder::compare(const json& doc, solver::CompareParams& c) {
    const std::string ptr = "/compare";
    if (!expect_object(doc, ptr)) return;
    leaves(doc, ptr, compare_fields(), c, {"decide_on", "margins", "pairs"});
    child_leaves(doc, ptr, "margins", margin_fields(), c.margins);
    if (doc.contains("decide_on")) decide_on(doc["decide_on"], ptr + "/decide_on", c);
    const json* list = bounded_array(doc, ptr, "pairs", kMaxComparedPairs, "pairs");
    if (!list) return;
    c.pairs.assign(list->size(), solver::BoardPair{});
    for (std::size_t k = 0; k < list->size(); ++k) {
        const std::string p = child_pointer(ptr + "/pairs", k);
        const json& pair = (*list)[k];
        if (!expect_object(pair, p)) continue;
        leaves(pair, p, pair_fields(), c.pairs[k], {});
        for (const char* key : {"a", "b"})
            if (!pair.contains(key)) errors.add(child_pointer(p, key), "is required: the name of a board of the study");
    }
}

void StudyDecoder::boards(const json& doc, Study& s) {
    if (!doc.contains("boards"))
        return errors.add("/boards", "is required: a list of 1 to " + std::to_string(kMaxBoards) + " boards");
    const json& list = doc["boards"];
    if (!expect_array(list, "/boards")) return;
    if (list.size() < kMinBoards || list.size() > kMaxBoards)
        return errors.add("/boards", "has " + std::to_string(list.size()) + " boards; 1 to " +
                                         std::to_string(kMaxBoards) + " are allowed");
    s.boards.assign(list.size(), BoardDesign{});
    std::map<std::string, std::size_t> first_with_name;
    for (std::size_t k = 0; k < list.size(); ++k) {
        const std::string p = child_pointer("/boards", k);
        board(list[k], p, s.boards[k]);
        const auto [it, fresh] = first_with_name.emplace(s.boards[k].name, k);
        if (!fresh)
            errors.add(p + "/name", "duplicate board name \"" + s.boards[k].name + "\" (also at /boards/" +
                                        std::to_string(it->second) + "/name)");
    }
}
}  // namespace snowdem::schema
