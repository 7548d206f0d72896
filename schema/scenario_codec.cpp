#include "scenario_codec.h"

#include "error_list.h"
#include "field_rules.h"
#include "json_text.h"
#include "profile_codec.h"
#include "value_checks.h"

#include "solver/study_metrics.h"
#include "solver/snow_presets.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string>

namespace snowdem::schema {

namespace {

using nlohmann::json;
using solver::BoardDesign;
using solver::Study;
using solver::TorqueSegment;

constexpr std::string_view kNameRule =
    "must be 1 to 64 letters, digits, '_', '.' or '-' (and not \".\" or \"..\")";

/// Where the parts of a study sit in the document being decoded.
struct Layout {
    std::string scenario;     ///< pointer of the shared settings: "" in a study, "/scenario" in a run request
    bool single_board = false;  ///< the board is at /board (run request), not /boards/k

    std::string board(std::size_t k) const { return single_board ? "/board" : child_pointer("/boards", k); }
};

/// Checks every field of the document against the tables and fills a Study.
class Decoder {
public:
    ErrorList errors;

    bool expect_object(const json& v, const std::string& ptr) {
        if (v.is_object()) return true;
        errors.add(ptr, "expected an object, got " + a_type(v));
        return false;
    }

    bool expect_array(const json& v, const std::string& ptr) {
        if (v.is_array()) return true;
        errors.add(ptr, "expected an array, got " + a_type(v));
        return false;
    }

    /// Decodes the table's keys of `obj` into `out`; keys neither in the table
    /// nor in `structural` (handled by the caller) are errors.
    template <class T>
    void leaves(const json& obj, const std::string& ptr, std::span<const Field<T>> table, T& out,
                std::initializer_list<std::string_view> structural) {
        leaves(obj, ptr, table, out, std::vector<std::string_view>(structural));
    }
    template <class T>
    void leaves(const json& obj, const std::string& ptr, std::span<const Field<T>> table, T& out,
                const std::vector<std::string_view>& structural) {
        for (const auto& [key, value] : obj.items()) {
            const std::string p = child_pointer(ptr, key);
            // a named copy: clang before 16 cannot capture a structured binding
            const std::string& name = key;
            const auto field = std::find_if(table.begin(), table.end(), [&](const auto& f) { return f.rule.key == name; });
            if (field != table.end()) {
                leaf(value, p, *field, out);
            } else if (std::find(structural.begin(), structural.end(), key) == structural.end()) {
                std::string allowed;
                for (const auto& f : table) allowed += (allowed.empty() ? "" : ", ") + std::string(f.rule.key);
                for (auto k : structural) allowed += ", " + std::string(k);
                errors.add(p, "unknown key; allowed keys here: " + allowed);
            }
        }
    }

    void study(const json& doc, const Layout& at, Study& s, bool with_boards) {
        if (!expect_object(doc, at.scenario)) return;
        if (with_boards) leaves(doc, at.scenario, study_fields(), s, {"snow", "bed", "run", "boards", "compare", "sweep"});
        else leaves(doc, at.scenario, study_fields(), s, {"snow", "bed", "run"});
        if (doc.contains("snow") && expect_object(doc["snow"], at.scenario + "/snow"))
            snow(doc["snow"], at.scenario + "/snow", s.snow);
        if (doc.contains("bed") && expect_object(doc["bed"], at.scenario + "/bed"))
            leaves(doc["bed"], at.scenario + "/bed", bed_fields(), s.bed, {});
        if (doc.contains("run") && expect_object(doc["run"], at.scenario + "/run")) run(doc["run"], at, s.run);
        const bool swept_board = with_boards && doc.contains("sweep") && doc["sweep"].is_object() && doc["sweep"].contains("board");
        if (with_boards && swept_board && doc.contains("boards"))
            errors.add("/boards", "a sweep with a board makes the boards: give one or the other");
        else if (with_boards && !swept_board)
            boards(doc, s);
        if (with_boards && doc.contains("sweep")) sweep(doc["sweep"], s);
        if (with_boards && doc.contains("compare")) compare(doc["compare"], s.compare);
    }

    bool board(const json& doc, const std::string& ptr, BoardDesign& b) {
        const std::size_t before = errors.size();
        if (expect_object(doc, ptr)) {
            leaves(doc, ptr, board_fields(), b, {"flex"});
            if (doc.contains("flex")) flex(doc["flex"], ptr + "/flex", b.flex);
        }
        return errors.size() == before;
    }

private:
    // A preset fills every snow field; the keys given beside it override them.
    void snow(const json& doc, const std::string& ptr, solver::SnowParams& out) {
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

    template <class T>
    void leaf(const json& v, const std::string& ptr, const Field<T>& field, T& out) {
        const FieldRule& r = field.rule;
        std::visit(
            [&](auto member) {
                auto& target = out.*member;
                using V = std::decay_t<decltype(target)>;
                if constexpr (std::is_same_v<V, bool>) {
                    if (!v.is_boolean()) return errors.add(ptr, "expected a boolean (true or false), got " + a_type(v));
                    target = v.get<bool>();
                } else if constexpr (std::is_same_v<V, std::string>) {
                    if (!v.is_string()) return errors.add(ptr, "expected a string, got " + a_type(v));
                    if (!valid_name(v.get_ref<const std::string&>()))
                        return errors.add(ptr, describe_value(v) + " " + std::string(kNameRule));
                    target = v.get<std::string>();
                } else if constexpr (std::is_same_v<V, Eigen::Vector3d>) {
                    if (!expect_array(v, ptr)) return;
                    if (v.size() != 3) return errors.add(ptr, "expected 3 numbers [x, y, z], got " + std::to_string(v.size()));
                    Eigen::Vector3d value;
                    bool ok = true;
                    for (int i = 0; i < 3; ++i) {
                        const auto x = number(v[i], child_pointer(ptr, static_cast<std::size_t>(i)), r);
                        ok = ok && x.has_value();
                        if (x) value[i] = *x;
                    }
                    if (ok) target = value;
                } else if constexpr (std::is_same_v<V, double>) {
                    if (r.type == FieldType::number_or_null && v.is_null()) {
                        target = std::numeric_limits<double>::infinity();
                        return;
                    }
                    if (const auto x = number(v, ptr, r)) target = r.unit == FieldUnit::degrees ? to_radians(*x) : *x;
                } else {  // int, std::uint64_t
                    const auto x = number(v, ptr, r);
                    if (!x) return;
                    if (std::floor(*x) != *x) return errors.add(ptr, describe_value(v) + " is not a whole number");
                    target = static_cast<V>(*x);
                }
            },
            field.member);
    }

    std::optional<double> number(const json& v, const std::string& ptr, const FieldRule& r) {
        return checked_number(v, ptr, r, errors);
    }

    void flex(const json& doc, const std::string& ptr, solver::BoardFlex& out) {
        if (!expect_object(doc, ptr)) return;
        std::vector<std::string_view> profiles;
        for (const auto& f : profile_fields()) profiles.push_back(f.values.key);
        leaves(doc, ptr, flex_fields(), out, profiles);
        for (const auto& f : profile_fields())
            if (doc.contains(f.values.key))
                if (auto table = decode_profile(doc[f.values.key], child_pointer(ptr, f.values.key), f.values, errors))
                    out.*f.member = std::move(*table);
    }

    void run(const json& doc, const Layout& at, solver::RunParams& run) {
        const std::string ptr = at.scenario + "/run";
        leaves(doc, ptr, run_fields(), run, {"edge_control", "torques"});
        if (doc.contains("edge_control") && expect_object(doc["edge_control"], ptr + "/edge_control"))
            leaves(doc["edge_control"], ptr + "/edge_control", edge_control_fields(), run.edge_control, {});
        if (!doc.contains("torques")) return;
        const json& list = doc["torques"];
        const std::string list_ptr = ptr + "/torques";
        if (!expect_array(list, list_ptr)) return;
        if (list.size() > kMaxTorqueSegments)
            return errors.add(list_ptr, "has " + std::to_string(list.size()) + " segments; at most " +
                                            std::to_string(kMaxTorqueSegments) + " are allowed");
        std::vector<TorqueSegment> segments(list.size());
        for (std::size_t k = 0; k < list.size(); ++k) {
            const std::string p = child_pointer(list_ptr, k);
            if (expect_object(list[k], p)) leaves(list[k], p, torque_fields(), segments[k], {});
        }
        run.torques = std::move(segments);
    }

    /// {"board", "field", "values" | "from", "to", "steps", "fit"}: with a
    /// board, the study's boards are made from it; without, the boards given
    /// must hold the values (an encoded sweep).
    void sweep(const json& doc, Study& s) {
        const std::string ptr = "/sweep";
        if (!expect_object(doc, ptr)) return;
        for (const auto& item : doc.items())
            if (!std::set<std::string>{"board", "field", "values", "from", "to", "steps", "fit"}.count(item.key()))
                errors.add(child_pointer(ptr, item.key()), "unknown key; allowed keys here: board, field, values, from, to, steps, fit");
        solver::SweepParams& w = s.sweep;
        const auto table = board_fields();
        const auto field = doc.contains("field") && doc["field"].is_string()
                               ? std::find_if(table.begin(), table.end(),
                                              [&](const auto& f) { return f.rule.key == doc["field"].get<std::string>(); })
                               : table.end();
        if (field == table.end() ||
            (field->rule.type != FieldType::number && field->rule.type != FieldType::number_or_null)) {
            std::string numeric;
            for (const auto& f : table)
                if (f.rule.type == FieldType::number || f.rule.type == FieldType::number_or_null)
                    numeric += (numeric.empty() ? "" : ", ") + std::string(f.rule.key);
            return errors.add(ptr + "/field", "is required: a numeric board key (" + numeric + ")");
        }
        w.field = std::string(field->rule.key);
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
                if (const auto x = number(list[k], child_pointer(ptr + "/values", k), field->rule)) w.values.push_back(*x);
        } else {
            const auto from = doc.contains("from") ? number(doc["from"], ptr + "/from", field->rule) : std::nullopt;
            const auto to = doc.contains("to") ? number(doc["to"], ptr + "/to", field->rule) : std::nullopt;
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
            for (std::size_t k = 0; k < s.boards.size(); ++k)
                if (encode_field(*field, s.boards[k]) != json(w.values[k]))
                    errors.add(child_pointer("/boards", k) + "/" + w.field, "differs from the sweep's value " + format_number(w.values[k]));
            return;
        }
        json base = doc["board"];
        if (!expect_object(base, ptr + "/board")) return;
        const std::string name = base.value("name", std::string("board"));
        s.boards.clear();
        for (std::size_t k = 0; k < w.values.size(); ++k) {
            json one = base;
            one[w.field] = w.values[k];
            one["name"] = name + format_number(w.values[k]);
            BoardDesign b;
            if (!board(one, ptr + "/board", b)) return;
            s.boards.push_back(b);
        }
    }

    /// ["final_lateral_m", ...]: at least one metric key, each once.
    void decide_on(const json& list, const std::string& ptr, solver::CompareParams& c) {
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

    void compare(const json& doc, solver::CompareParams& c) {
        const std::string ptr = "/compare";
        if (!expect_object(doc, ptr)) return;
        leaves(doc, ptr, compare_fields(), c, {"decide_on", "margins", "pairs"});
        if (doc.contains("margins") && expect_object(doc["margins"], ptr + "/margins"))
            leaves(doc["margins"], ptr + "/margins", margin_fields(), c.margins, {});
        if (doc.contains("decide_on")) decide_on(doc["decide_on"], ptr + "/decide_on", c);
        if (!doc.contains("pairs")) return;
        const json& list = doc["pairs"];
        const std::string list_ptr = ptr + "/pairs";
        if (!expect_array(list, list_ptr)) return;
        if (list.size() > kMaxComparedPairs)
            return errors.add(list_ptr, "has " + std::to_string(list.size()) + " pairs; at most " +
                                            std::to_string(kMaxComparedPairs) + " are allowed");
        c.pairs.assign(list.size(), solver::BoardPair{});
        for (std::size_t k = 0; k < list.size(); ++k) {
            const std::string p = child_pointer(list_ptr, k);
            if (!expect_object(list[k], p)) continue;
            leaves(list[k], p, pair_fields(), c.pairs[k], {});
            for (const char* key : {"a", "b"})
                if (!list[k].contains(key)) errors.add(child_pointer(p, key), "is required: the name of a board of the study");
        }
    }

    void boards(const json& doc, Study& s) {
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
};

/// "boards[2].sidecut_radius_m" (solver::check's field names) -> JSON pointer in `at`.
std::string pointer_of_check_field(const std::string& field, const Layout& at, std::size_t board_index) {
    std::vector<std::string> tokens;
    std::string token;
    for (char c : field) {
        if (c == '.' || c == '[' || c == ']') {
            if (!token.empty()) tokens.push_back(token);
            token.clear();
        } else {
            token += c;
        }
    }
    if (!token.empty()) tokens.push_back(token);
    std::string ptr;
    std::size_t i = 0;
    if (tokens.size() == 1 && tokens[0] == "boards") {
        ptr = at.single_board ? "/board" : "/boards";
        i = 1;
    } else if (!tokens.empty() && tokens[0] == "boards") {
        ptr = at.board(board_index);
        i = tokens.size() > 1 ? 2 : 1;  // the board's own index in the check copy is replaced
    } else {
        ptr = at.scenario;
    }
    for (; i < tokens.size(); ++i) {
        if (tokens[i] == "slope_angle") ptr = child_pointer(ptr, "slope_angle_deg");
        else if (tokens[i] != "mass") ptr = child_pointer(ptr, tokens[i]);  // "mass" is two keys: name the board
    }
    return ptr;
}

/// Appends " (value: ...)" when `ptr` names a value of the encoded study.
std::string with_value(const std::string& message, const json& encoded, const std::string& ptr_in_study) {
    try {
        const json::json_pointer p(ptr_in_study);
        if (!ptr_in_study.empty() && encoded.contains(p)) {
            const json& v = encoded.at(p);
            if (!v.is_object() && !v.is_array()) return message + " (value: " + describe_value(v) + ")";
        }
    } catch (const std::exception&) {
    }
    return message;
}

/// Cross-field rules: solver::check, per board (so every board's problem is
/// reported, not only the first) and for the shared settings.
void check_study(const Study& s, const Layout& at, ErrorList& errors) {
    const auto report = [&](const std::string& message, std::size_t board_index) {
        const std::size_t colon = message.find(": ");
        const std::string field = colon == std::string::npos ? "" : message.substr(0, colon);
        const std::string text = colon == std::string::npos ? message : message.substr(colon + 2);
        const std::string ptr = pointer_of_check_field(field, at, board_index);
        Layout plain;  // the same pointer in encode_study's document, for the value
        const std::string ptr_in_study = pointer_of_check_field(field, plain, board_index);
        errors.add(ptr, with_value(text, encode_study(s), ptr_in_study));
    };
    Study shared = s;
    shared.boards = {BoardDesign{}};  // a valid board: only the shared settings can fail
    shared.compare.pairs.clear();     // they name boards: checked with the whole study
    if (const std::string m = solver::check(shared); !m.empty()) report(m, 0);
    for (std::size_t k = 0; k < s.boards.size(); ++k) {
        Study one;  // valid shared settings: only this board can fail
        one.boards = {s.boards[k]};
        if (const std::string m = solver::check(one); !m.empty()) report(m, k);
    }
    // the whole study, in case a rule spans both parts
    if (errors.empty())
        if (const std::string m = solver::check(s); !m.empty()) report(m, 0);
}

template <class F>
Decoded<Study> guarded(F&& decode) {
    try {
        return decode();
    } catch (const std::exception& e) {
        return {std::nullopt, {{"", valid_utf8(std::string("internal error while decoding: ") + e.what())}}};
    } catch (...) {
        return {std::nullopt, {{"", "internal error while decoding"}}};
    }
}

Decoded<Study> finish(Study&& s, Decoder& d, const Layout& at) {
    if (d.errors.empty()) check_study(s, at, d.errors);
    if (!d.errors.empty()) return {std::nullopt, d.errors.take()};
    return {std::move(s), {}};
}

}  // namespace

Decoded<Study> decode_study(const json& doc) {
    return guarded([&] {
        Decoder d;
        Study s;
        const Layout at;
        d.study(doc, at, s, true);
        return finish(std::move(s), d, at);
    });
}

Decoded<Study> decode_study_text(std::string_view text) {
    return guarded([&] {
        ParsedJson parsed = parse_json_text(text);
        if (!parsed.ok()) return Decoded<Study>{std::nullopt, std::move(parsed.errors)};
        return decode_study(parsed.value);
    });
}

Decoded<Study> decode_run_request(const json& doc) {
    return guarded([&] {
        Decoder d;
        Study s;
        const Layout at{"/scenario", true};
        if (!d.expect_object(doc, "")) return Decoded<Study>{std::nullopt, d.errors.take()};
        for (const auto& [key, value] : doc.items()) {
            if (key == "boards")
                d.errors.add("/boards", "unknown key: a run request has one board, at /board");
            else if (key != "board" && key != "scenario")
                d.errors.add(child_pointer("", key), "unknown key; allowed keys here: board, scenario");
        }
        if (doc.contains("scenario")) {
            Study shared;
            d.study(doc["scenario"], at, shared, false);
            s = shared;
        }
        BoardDesign b;
        if (!doc.contains("board")) d.errors.add("/board", "is required: the board design to run");
        else d.board(doc["board"], "/board", b);
        s.boards = {b};
        return finish(std::move(s), d, at);
    });
}

Decoded<Study> decode_run_request_text(std::string_view text) {
    return guarded([&] {
        ParsedJson parsed = parse_json_text(text);
        if (!parsed.ok()) return Decoded<Study>{std::nullopt, std::move(parsed.errors)};
        return decode_run_request(parsed.value);
    });
}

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
