#pragma once
// What active_region_validation measures of one run: the judged metrics (the
// paper's, and the lateral path at two instants), the largest gap between two
// runs' paths, and the share of the bed's mobile particles that move.
#include "solver/board_run.h"

#include <cmath>
#include <vector>

namespace snowdem::bench {

inline constexpr double kDeg = 180.0 / 3.14159265358979323846;

/// Lateral displacement Y(t) - Y(0) at the sample nearest t (m); NaN for a run not made.
double lateral_at(const solver::RunRecord& r, double t_s);

/// Largest |Y_a(t) - Y_b(t)| over the samples both runs have (m): how far apart
/// the paths get at any time, not only at the three instants of the table.
double max_path_gap(const solver::RunRecord& a, const solver::RunRecord& b);

// Counts, at every frame, the mobile particles that move at all: a sleeping
// particle has exactly zero velocity and spin, an integrated one practically
// never. The mean over the frames is the awake fraction (1 for full stepping).
struct AwakeMeter {
    double sum = 0;
    int frames = 0;

    solver::Observer observer() {
        solver::Observer o;
        o.frame_interval_s = 0.02;
        o.on_frame = [this](const solver::FrameView& v) {
            const auto& p = *v.particles;
            long mobile = 0, moving = 0;
            for (std::size_t i = 0; i < p.size(); ++i) {
                if (p.flag[i] != solver::kMobile) continue;
                ++mobile;
                bool zero = true;
                for (int d = 0; d < 3; ++d)
                    zero = zero && p.velocity_m_s[3 * i + d] == 0 && p.angular_velocity_rad_s[3 * i + d] == 0;
                moving += !zero;
            }
            if (v.t_s > 0 && mobile > 0) {  // at t = 0 the bed is at rest in both modes
                sum += static_cast<double>(moving) / mobile;
                ++frames;
            }
        };
        return o;
    }
    double mean() const { return frames ? sum / frames : NAN; }
};

// The judged metrics of one run and their absolute tolerances.
inline constexpr int kMetricCount = 7;
struct MetricInfo {
    const char* name;
    double tolerance_abs;  // pass: |diff| <= 2 % of |full| or <= this
};
inline constexpr MetricInfo kMetrics[kMetricCount] = {
    {"Y(0.6 s) (m)", 0.002},          {"Y(0.8 s) (m)", 0.002},        {"final Y (m)", 0.002},
    {"max |F_Y| (N)", 2.0},           {"mean attack angle (deg)", 0.1}, {"mean edge angle (deg)", 0.1},
    {"sink (m)", 0.001},
};

/// The judged metrics of `r`, in the order of kMetrics.
std::vector<double> metrics_of(const solver::RunRecord& r);

}  // namespace snowdem::bench
