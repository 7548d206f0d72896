#include "run_metrics.h"

#include <algorithm>
#include <cmath>

namespace snowdem::bench {

using solver::RunRecord;

double lateral_at(const RunRecord& r, double t_s) {
    const auto& s = r.samples;
    if (s.empty()) return NAN;  // a run not made (--active-only)
    std::size_t best = 0;
    for (std::size_t k = 0; k < s.size(); ++k)
        if (std::abs(s[k].t_s - t_s) < std::abs(s[best].t_s - t_s)) best = k;
    return s[best].position_m.y() - s.front().position_m.y();
}

double max_path_gap(const RunRecord& a, const RunRecord& b) {
    const std::size_t n = std::min(a.samples.size(), b.samples.size());
    double gap = 0;
    for (std::size_t k = 0; k < n; ++k)
        gap = std::max(gap, std::abs((a.samples[k].position_m.y() - a.samples.front().position_m.y()) -
                                     (b.samples[k].position_m.y() - b.samples.front().position_m.y())));
    return gap;
}

std::vector<double> metrics_of(const RunRecord& r) {
    const auto& m = r.summary;
    return {lateral_at(r, 0.6),
            lateral_at(r, 0.8),
            m.final_lateral_m,
            m.max_abs_force_Y_N,
            m.mean_attack_angle_rad * kDeg,
            m.mean_edge_angle_rad * kDeg,
            m.sink_m};
}

}  // namespace snowdem::bench
