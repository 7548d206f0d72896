#pragma once
// One JSON value against one field rule, with the messages the codec reports.
#include "error_list.h"
#include "field_rules.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>

namespace snowdem::schema {

/// The JSON type's name with its article, for "expected a number, got a string".
std::string a_type(const nlohmann::json& v);

/// The rule's range as written in messages: "[0, 1]", "(0, 10] or null (infinity)".
std::string allowed_range(const FieldRule& r);

/// The value as a finite number within the rule's range; else an error at
/// `ptr` (the type, or the bound it breaks) and nothing.
std::optional<double> checked_number(const nlohmann::json& v, const std::string& ptr, const FieldRule& r,
                                     ErrorList& errors);

}  // namespace snowdem::schema
