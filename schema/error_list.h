#pragma once
// Collects validation errors: at most kMaxErrors of them, each made safe to
// serialise (valid UTF-8, values quoted briefly), so a hostile document cannot
// make the error report itself huge or unprintable.
#include "field_rules.h"
#include "scenario_codec.h"

#include <nlohmann/json.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace snowdem::schema {

class ErrorList {
public:
    /// Adds "pointer: message"; past kMaxErrors only counts it.
    void add(std::string pointer, std::string message);
    bool empty() const { return errors_.empty(); }
    std::size_t size() const { return errors_.size() + dropped_; }
    /// The errors, with a last entry naming how many were left out, if any.
    std::vector<FieldError> take();

private:
    std::vector<FieldError> errors_;
    std::size_t dropped_ = 0;
};

/// RFC 6901: `parent` + "/" + token with "~" -> "~0" and "/" -> "~1".
std::string child_pointer(std::string_view parent, std::string_view token);
std::string child_pointer(std::string_view parent, std::size_t index);

/// A JSON value as it appears in a message: scalars in JSON form, strings cut to
/// 40 characters, containers by their type ("an object").
std::string describe_value(const nlohmann::json& value);
/// A number as people write it: 1, 0.3, 1e-07.
std::string format_number(double value);
/// Replaces ill-formed UTF-8 with U+FFFD.
std::string valid_utf8(std::string_view text);

}  // namespace snowdem::schema
