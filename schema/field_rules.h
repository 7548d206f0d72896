#pragma once
// The one table of scenario field rules: JSON key, type, range and the member of
// the solver struct it fills. The codec validates with it and encodes with it;
// tests/schema/schema_agreement_test.cpp checks that scenario.schema.json states
// the same keys, ranges and defaults (the defaults are read from the solver
// structs' initialisers, so solver/scenario.h stays their only source).
#include "solver/scenario.h"

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>

namespace snowdem::schema {

/// The JSON type of a leaf field.
enum class FieldType {
    number,          ///< a finite number
    number_or_null,  ///< a finite number, or null (= infinity, also the meaning when omitted if the default is infinite)
    integer,         ///< a whole number (1.0 counts, as in JSON Schema)
    vector3,         ///< an array of exactly three numbers, each within the range
    name,            ///< a string matching kNamePattern, not "." or ".."
    boolean,         ///< true or false (the range is unused)
};

/// How the JSON value maps to the member.
enum class FieldUnit {
    same,     ///< stored as written
    degrees,  ///< degrees in JSON, radians in the struct
};

/// Range and type of one key, independent of the struct it fills.
struct FieldRule {
    std::string_view key;
    FieldType type = FieldType::number;
    double minimum = 0, maximum = 0;  ///< in JSON units (degrees for FieldUnit::degrees)
    bool exclusive_minimum = false, exclusive_maximum = false;
    FieldUnit unit = FieldUnit::same;
};

/// One key of struct T: its rule and the member it reads and writes.
template <class T>
struct Field {
    FieldRule rule;
    std::variant<double T::*, int T::*, std::uint64_t T::*, Eigen::Vector3d T::*, std::string T::*, bool T::*> member;
};

/// Names of boards and studies; safe as a directory name.
inline constexpr std::string_view kNamePattern = "^[A-Za-z0-9_.-]{1,64}$";
inline constexpr std::size_t kMaxNameLength = 64;
inline constexpr std::size_t kMinBoards = 1, kMaxBoards = 64;
inline constexpr std::size_t kMaxTorqueSegments = 16;
inline constexpr std::size_t kMaxComparedPairs = 64;
/// Most beds a study may run (its members).
inline constexpr int kMaxBedCount = 64;
/// Deepest nesting decode_*_text accepts (a study document needs 4).
inline constexpr int kMaxDepth = 64;
/// At most this many errors are reported; one more entry says how many were left out.
inline constexpr std::size_t kMaxErrors = 100;

/// Leaf fields of each object of the study document. Structural keys (snow, bed,
/// run, edge_control, rider, boards, torques, compare, margins, pairs) are not in these tables; the
/// codec handles them.
std::span<const Field<solver::Study>> study_fields();  // name, bed_count
std::span<const Field<solver::SnowParams>> snow_fields();
std::span<const Field<solver::BedParams>> bed_fields();
std::span<const Field<solver::RunParams>> run_fields();  // all but edge_control, rider and torques
std::span<const Field<solver::EdgeControl>> edge_control_fields();
std::span<const Field<solver::RiderParams>> rider_fields();
std::span<const Field<solver::TorqueSegment>> torque_fields();
std::span<const Field<solver::BoardDesign>> board_fields();  // all but flex
std::span<const Field<solver::BoardFlex>> flex_fields();     // all but the profiles
std::span<const Field<solver::CompareParams>> compare_fields();  // all but margins and pairs
std::span<const Field<solver::ComparisonMargins>> margin_fields();
std::span<const Field<solver::BoardPair>> pair_fields();

/// A profile along the length in a board's flex. JSON: null (derived from
/// the design) or {"x_m": [...], "value": [...]}, kMinProfileStations to
/// kMaxProfileStations stations with |x_m| <= kProfileReach_m.
struct ProfileField {
    FieldRule values;  ///< the key, and the range of each value
    solver::flex::ProfileTable solver::BoardFlex::* member;
};
inline constexpr std::size_t kMinProfileStations = 1, kMaxProfileStations = 101;
inline constexpr double kProfileReach_m = 1.25;  ///< half the longest board (m)
std::span<const ProfileField> profile_fields();

/// True when `name` matches kNamePattern and is neither "." nor "..".
bool valid_name(std::string_view name);

/// Degrees <-> radians as the codec converts them. to_degrees picks the
/// shortest decimal whose to_radians is exactly `rad`, so a round trip is exact.
double to_radians(double deg);
double to_degrees(double rad);

/// The member's value in the schema's form: a number (degrees where the unit
/// says so), null for an infinite number_or_null, an integer, [x, y, z], a string, a boolean.
template <class T>
nlohmann::json encode_field(const Field<T>& field, const T& object) {
    return std::visit(
        [&](auto member) -> nlohmann::json {
            const auto& value = object.*member;
            using V = std::decay_t<decltype(value)>;
            if constexpr (std::is_same_v<V, double>) {
                if (field.rule.type == FieldType::number_or_null && !std::isfinite(value)) return nullptr;
                return field.rule.unit == FieldUnit::degrees ? to_degrees(value) : value;
            } else if constexpr (std::is_same_v<V, Eigen::Vector3d>) {
                return nlohmann::json::array({value.x(), value.y(), value.z()});
            } else {
                return value;  // int, std::uint64_t, std::string, bool
            }
        },
        field.member);
}

}  // namespace snowdem::schema
