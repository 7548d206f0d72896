#pragma once
// Decodes the leaf keys of one JSON object into a struct through its field
// table (field_rules.h): each value's type and range checked, degrees turned
// into radians, every problem added to `errors` under its JSON pointer.
#include "error_list.h"
#include "field_rules.h"
#include "value_checks.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

namespace snowdem::schema {

inline constexpr std::string_view kNameRule =
    "must be 1 to 64 letters, digits, '_', '.' or '-' (and not \".\" or \"..\")";

class FieldDecoder {
public:
    ErrorList errors;

    bool expect_object(const nlohmann::json& v, const std::string& ptr) {
        if (v.is_object()) return true;
        errors.add(ptr, "expected an object, got " + a_type(v));
        return false;
    }

    bool expect_array(const nlohmann::json& v, const std::string& ptr) {
        if (v.is_array()) return true;
        errors.add(ptr, "expected an array, got " + a_type(v));
        return false;
    }

protected:
    /// The object at `key` of `doc`, when there is one, decoded through `table`.
    template <class T>
    void child_leaves(const nlohmann::json& doc, const std::string& ptr, const std::string& key,
                      std::span<const Field<T>> table, T& out) {
        if (!doc.contains(key)) return;
        const std::string p = child_pointer(ptr, key);
        if (expect_object(doc[key], p)) leaves(doc[key], p, table, out, {});
    }

    /// The array at `key` of `doc` when it holds at most `max` `items`; else
    /// (or when there is none) nullptr, and an error unless it is absent.
    const nlohmann::json* bounded_array(const nlohmann::json& doc, const std::string& ptr, const std::string& key,
                                        std::size_t max, const char* items) {
        if (!doc.contains(key)) return nullptr;
        const nlohmann::json& list = doc[key];
        const std::string p = child_pointer(ptr, key);
        if (!expect_array(list, p)) return nullptr;
        if (list.size() <= max) return &list;
        errors.add(p, "has " + std::to_string(list.size()) + " " + items + "; at most " + std::to_string(max) +
                          " are allowed");
        return nullptr;
    }

    /// Decodes the table's keys of `obj` into `out`; keys neither in the table
    /// nor in `structural` (handled by the caller) are errors.
    template <class T>
    void leaves(const nlohmann::json& obj, const std::string& ptr, std::span<const Field<T>> table, T& out,
                std::initializer_list<std::string_view> structural) {
        leaves(obj, ptr, table, out, std::vector<std::string_view>(structural));
    }
    template <class T>
    void leaves(const nlohmann::json& obj, const std::string& ptr, std::span<const Field<T>> table, T& out,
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

    template <class T>
    void leaf(const nlohmann::json& v, const std::string& ptr, const Field<T>& field, T& out) {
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

    std::optional<double> number(const nlohmann::json& v, const std::string& ptr, const FieldRule& r) {
        return checked_number(v, ptr, r, errors);
    }
};

}  // namespace snowdem::schema
