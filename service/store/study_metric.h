#pragma once
// The metrics the study list can show and sort by: the mean of one summary
// column over a study's succeeded runs (every board and bed), in the unit and
// under the key of the study's table (schema/results_codec.cpp).
#include <optional>
#include <string_view>

namespace snowdem::service {

struct StudyMetric {
    std::string_view key;  ///< the table's key: "final_lateral_m", "mean_attack_angle_deg"
    std::string_view sql;  ///< its value from a row `su` of summaries
};

inline constexpr StudyMetric kStudyMetrics[] = {
    {"final_lateral_m", "su.final_lateral_m"},
    {"max_lateral_m", "su.max_lateral_m"},
    {"max_abs_force_Y_N", "su.max_abs_force_Y_N"},
    {"mean_attack_angle_deg", "su.mean_attack_angle_rad * 57.295779513082323"},  // 180 / pi
    {"mean_edge_angle_deg", "su.mean_edge_angle_rad * 57.295779513082323"},
    {"sink_m", "su.sink_m"},
    {"turn_radius_m", "su.turn_radius_m"},  // NULL (left out of the mean) for a straight path
};

/// The metric of `key`, nothing when the list has no such metric.
inline std::optional<StudyMetric> find_study_metric(std::string_view key) {
    for (const StudyMetric& m : kStudyMetrics)
        if (m.key == key) return m;
    return std::nullopt;
}

}  // namespace snowdem::service
