#include "profile_codec.h"

#include "value_checks.h"

namespace snowdem::schema {

using nlohmann::json;

namespace {

// doc[key]: an array of kMinProfileStations to kMaxProfileStations numbers within `rule`
bool numbers(const json& doc, const std::string& ptr, const char* key, const FieldRule& rule, ErrorList& errors,
             std::vector<double>& out) {
    const std::string p = child_pointer(ptr, key);
    const std::string sizes = std::to_string(kMinProfileStations) + " to " + std::to_string(kMaxProfileStations);
    if (!doc.contains(key)) {
        errors.add(p, "is required: an array of " + sizes + " numbers");
        return false;
    }
    const json& list = doc[key];
    if (!list.is_array()) {
        errors.add(p, "expected an array, got " + a_type(list));
        return false;
    }
    if (list.size() < kMinProfileStations || list.size() > kMaxProfileStations) {
        errors.add(p, "has " + std::to_string(list.size()) + " numbers; " + sizes + " are allowed");
        return false;
    }
    bool ok = true;
    for (std::size_t k = 0; k < list.size(); ++k) {
        const auto x = checked_number(list[k], child_pointer(p, k), rule, errors);
        ok = ok && x.has_value();
        if (x) out.push_back(*x);
    }
    return ok;
}

}  // namespace

std::optional<solver::flex::ProfileTable> decode_profile(const json& doc, const std::string& ptr,
                                                         const FieldRule& values, ErrorList& errors) {
    if (doc.is_null()) return solver::flex::ProfileTable{};
    if (!doc.is_object()) {
        errors.add(ptr, "expected an object {\"x_m\": [...], \"value\": [...]} or null, got " + a_type(doc));
        return std::nullopt;
    }
    bool ok = true;
    for (const auto& item : doc.items())
        if (item.key() != "x_m" && item.key() != "value") {
            errors.add(child_pointer(ptr, item.key()), "unknown key; allowed keys here: x_m, value");
            ok = false;
        }
    const FieldRule station{"x_m", FieldType::number, -kProfileReach_m, kProfileReach_m};
    solver::flex::ProfileTable table;
    // both lists checked, so both lists' errors are reported
    const bool x_ok = numbers(doc, ptr, "x_m", station, errors, table.x_m);
    const bool values_ok = numbers(doc, ptr, "value", values, errors, table.value);
    if (!ok || !x_ok || !values_ok) return std::nullopt;
    if (table.x_m.size() != table.value.size()) {
        errors.add(ptr, "x_m has " + std::to_string(table.x_m.size()) + " stations, value " +
                            std::to_string(table.value.size()) + "; they must match");
        return std::nullopt;
    }
    return table;
}

json encode_profile(const solver::flex::ProfileTable& t) {
    if (t.x_m.empty()) return nullptr;
    return {{"x_m", t.x_m}, {"value", t.value}};
}

}  // namespace snowdem::schema
