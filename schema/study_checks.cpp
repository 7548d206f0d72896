#include "study_checks.h"

#include "scenario_codec.h"

#include "solver/run_sweep.h"

#include <nlohmann/json.hpp>

#include <exception>
#include <string>
#include <vector>

namespace snowdem::schema {

namespace {

using nlohmann::json;
using solver::BoardDesign;
using solver::Study;

/// "boards[2].sidecut_radius_m" (solver::check's field names) -> JSON pointer in `at`.
std::string pointer_of_check_field(const std::string& field, const StudyLayout& at, std::size_t board_index) {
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

}  // namespace

void check_study(const Study& s, const StudyLayout& at, ErrorList& errors) {
    const auto report = [&](const std::string& message, std::size_t board_index) {
        const std::size_t colon = message.find(": ");
        const std::string field = colon == std::string::npos ? "" : message.substr(0, colon);
        const std::string text = colon == std::string::npos ? message : message.substr(colon + 2);
        const std::string ptr = pointer_of_check_field(field, at, board_index);
        StudyLayout plain;  // the same pointer in encode_study's document, for the value
        const std::string ptr_in_study = pointer_of_check_field(field, plain, board_index);
        errors.add(ptr, with_value(text, encode_study(s), ptr_in_study));
    };
    Study shared = s;
    shared.boards = {BoardDesign{}};  // a valid board: only the shared settings can fail
    shared.compare.pairs.clear();     // they name boards: checked with the whole study
    if (const std::string m = solver::check(shared); !m.empty()) report(m, 0);
    else if (solver::find_run_sweep_field(s.sweep.field))  // each value of a run sweep, as its board's run sees it
        for (std::size_t k = 0; k < s.sweep.values.size(); ++k) {
            Study swept = shared;
            swept.run = solver::run_of_board(s, k);
            if (const std::string m = solver::check(swept); !m.empty()) errors.add(child_pointer("/sweep/values", k), m);
        }
    for (std::size_t k = 0; k < s.boards.size(); ++k) {
        Study one;  // valid shared settings: only this board can fail
        one.boards = {s.boards[k]};
        if (const std::string m = solver::check(one); !m.empty()) report(m, k);
    }
    // the whole study, in case a rule spans both parts
    if (errors.empty())
        if (const std::string m = solver::check(s); !m.empty()) report(m, 0);
}

}  // namespace snowdem::schema
