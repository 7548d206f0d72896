#include "study_metrics.h"

#include <numbers>

namespace snowdem::solver {

namespace {
constexpr double kDegPerRad = 180 / std::numbers::pi;
}

const std::array<StudyMetric, 7>& study_metrics() {
    using M = ComparisonMargins;
    // final Y, the peak lateral force and the attack angle are the paper's
    // three figures of a turn: they decide when a study has members enough
    static const std::array<StudyMetric, 7> metrics = {{
        {"final_lateral_m", "final Y (m)", [](const RunSummary& s) { return s.final_lateral_m; }, &M::final_lateral_m},
        {"max_lateral_m", "max |Y| (m)", [](const RunSummary& s) { return s.max_lateral_m; }, &M::max_lateral_m},
        {"max_abs_force_Y_N", "max |F_Y| (N)", [](const RunSummary& s) { return s.max_abs_force_Y_N; },
         &M::max_abs_force_Y_N},
        {"mean_attack_angle_deg", "attack (deg)",
         [](const RunSummary& s) { return s.mean_attack_angle_rad * kDegPerRad; }, &M::mean_attack_angle_deg},
        {"mean_edge_angle_deg", "edge (deg)", [](const RunSummary& s) { return s.mean_edge_angle_rad * kDegPerRad; },
         &M::mean_edge_angle_deg},
        {"sink_m", "sink (m)", [](const RunSummary& s) { return s.sink_m; }, &M::sink_m},
        {"turn_radius_m", "turn radius (m)", [](const RunSummary& s) { return s.turn_radius_m; }, &M::turn_radius_m},
    }};
    return metrics;
}

}  // namespace snowdem::solver
