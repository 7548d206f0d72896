#pragma once
// Strict JSON text parsing for untrusted bodies: what nlohmann::json::parse
// accepts, minus duplicate keys (parse would keep the last silently) and
// nesting deeper than a bound; NaN/Infinity and numbers beyond double range
// are errors as in the JSON grammar. Never throws.
#include "field_rules.h"
#include "scenario_codec.h"

#include <nlohmann/json.hpp>

#include <string_view>
#include <vector>

namespace snowdem::schema {

struct ParsedJson {
    nlohmann::json value;            ///< the document when errors is empty
    std::vector<FieldError> errors;  ///< syntax errors carry "line L, column C" and pointer ""
    bool ok() const { return errors.empty(); }
};

/// Parses `text`; every duplicate key is reported with its pointer, parsing
/// stops at the first syntax error or at nesting deeper than max_depth.
ParsedJson parse_json_text(std::string_view text, int max_depth = kMaxDepth);

}  // namespace snowdem::schema
