#pragma once
// The contract between JSON (HTTP bodies, study files) and the solver's
// Scenario types: validate every field against schema/scenario.schema.json's
// rules, fill defaults, and report every error with its JSON pointer.
#include "solver/scenario.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace snowdem::schema {

/// One validation error, RFC 6901 pointer into the request body.
struct FieldError {
    std::string pointer;  ///< e.g. "/boards/2/sidecut_radius_m"; "" for the whole document
    std::string message;  ///< e.g. "-3 is below the minimum 1"
};

/// Result of decoding: a value when errors is empty.
template <class T>
struct Decoded {
    std::optional<T> value;
    std::vector<FieldError> errors;
    bool ok() const { return errors.empty() && value.has_value(); }
};

/// Decodes a study document (the CLI's study file, the body of POST /v1/studies).
/// Unknown keys, wrong types, out-of-range values are errors.
Decoded<solver::Study> decode_study(const nlohmann::json& doc);
/// Parses text first (syntax errors, duplicate keys, NaN/Infinity are errors), then decodes.
Decoded<solver::Study> decode_study_text(std::string_view text);

/// Decodes the body of POST /v1/runs: {"board": {...}, "scenario": {...optional, a study without boards...}}
/// into a study of exactly one board.
Decoded<solver::Study> decode_run_request(const nlohmann::json& doc);
Decoded<solver::Study> decode_run_request_text(std::string_view text);

/// The fully resolved study (every default filled), in the schema's form:
/// decode_study(encode_study(s)) gives s back, exactly for any study that was
/// decoded and for the solver's defaults (angles are written as the shortest
/// degrees that convert back to the same radians); a slope angle set directly
/// in radians that no degree value maps to comes back within one ulp.
nlohmann::json encode_study(const solver::Study& study);
/// One board in the schema's form.
nlohmann::json encode_board(const solver::BoardDesign& board);

/// Errors as a JSON array of {"pointer", "message"}.
nlohmann::json encode_errors(const std::vector<FieldError>& errors);
/// Errors as text, one "pointer: message" a line ("(document)" for the empty pointer).
std::string format_errors(const std::vector<FieldError>& errors);

}  // namespace snowdem::schema
