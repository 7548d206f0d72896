#include "value_checks.h"

#include <cmath>

namespace snowdem::schema {

using nlohmann::json;

std::string allowed_range(const FieldRule& r) {
    // appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "(" + string
    std::string s(r.exclusive_minimum ? "(" : "[");
    s += format_number(r.minimum);
    s += ", ";
    s += format_number(r.maximum);
    s += r.exclusive_maximum ? ")" : "]";
    if (r.type == FieldType::number_or_null) s += " or null (infinity)";
    return s;
}

std::string a_type(const json& v) {
    switch (v.type()) {
        case json::value_t::object: return "an object";
        case json::value_t::array: return "an array";
        case json::value_t::null: return "null";
        case json::value_t::boolean: return "a boolean";
        case json::value_t::string: return "a string";
        case json::value_t::number_integer:
        case json::value_t::number_unsigned:
        case json::value_t::number_float: return "a number";
        default: return "something else";
    }
}

std::optional<double> checked_number(const json& v, const std::string& ptr, const FieldRule& r, ErrorList& errors) {
    if (!v.is_number()) {
        const char* expected = r.type == FieldType::integer         ? "a whole number"
                               : r.type == FieldType::number_or_null ? "a number or null"
                                                                     : "a number";
        errors.add(ptr, std::string("expected ") + expected + ", got " + a_type(v));
        return std::nullopt;
    }
    const double x = v.get<double>();
    const std::string shown = describe_value(v);
    const std::string range = " (allowed " + allowed_range(r) + ")";
    if (!std::isfinite(x)) errors.add(ptr, shown + " is not a finite number" + range);
    else if (r.exclusive_minimum && !(x > r.minimum))
        errors.add(ptr, shown + " is not above the exclusive minimum " + format_number(r.minimum) + range);
    else if (!r.exclusive_minimum && x < r.minimum)
        errors.add(ptr, shown + " is below the minimum " + format_number(r.minimum) + range);
    else if (r.exclusive_maximum && !(x < r.maximum))
        errors.add(ptr, shown + " is not below the exclusive maximum " + format_number(r.maximum) + range);
    else if (!r.exclusive_maximum && x > r.maximum)
        errors.add(ptr, shown + " is above the maximum " + format_number(r.maximum) + range);
    else return x;
    return std::nullopt;
}

}  // namespace snowdem::schema
