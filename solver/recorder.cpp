#include "recorder.h"

#include "edge_control.h"

#include <Eigen/Dense>

#include <cmath>
#include <limits>
#include <numbers>

namespace snowdem::solver {

using Eigen::Vector3d;

Eigen::Quaterniond slope_to_global(double slope_angle_rad) {
    return Eigen::Quaterniond(Eigen::AngleAxisd(slope_angle_rad, Vector3d::UnitY()));
}

namespace {

double wrap_angle(double a) {
    while (a > std::numbers::pi) a -= 2 * std::numbers::pi;
    while (a < -std::numbers::pi) a += 2 * std::numbers::pi;
    return a;
}

}  // namespace

Sample make_sample(const BoardBody& b, double t_s, double slope_angle_rad) {
    const Eigen::Quaterniond g = slope_to_global(slope_angle_rad);
    const Eigen::Matrix3d r = b.state.attitude.toRotationMatrix();  // body -> slope
    Sample s;
    s.t_s = t_s;
    s.position_m = g * b.state.position_m;
    s.velocity_m_s = g * b.state.velocity_m_s;
    s.attitude = (g * b.state.attitude).normalized();
    // Z-Y-X angles of the board relative to the slope frame
    s.roll_pitch_yaw_rad = {std::atan2(r(2, 1), r(2, 2)), std::asin(std::clamp(-r(2, 0), -1.0, 1.0)),
                            std::atan2(r(1, 0), r(0, 0))};
    s.angular_velocity_rad_s = g * angular_velocity(b.props, b.state);
    s.snow_force_N = g * b.snow_force_N;
    s.snow_force_board_N = b.state.attitude.conjugate() * b.snow_force_N;
    s.snow_torque_Nm = g * b.snow_torque_Nm;
    // attack angle: heading of the board's x axis minus the direction of
    // travel, both projected onto the slope plane (+ : nose further to +Y)
    const Vector3d v = b.state.velocity_m_s;
    const Vector3d ex = r.col(0);
    const double heading = std::atan2(ex.y(), ex.x());
    const double travel = std::atan2(v.y(), v.x());
    s.attack_angle_rad = v.head<2>().norm() > 1e-6 ? wrap_angle(heading - travel) : 0.0;
    // edge angle: board y axis against the slope plane (+ : the +y edge is down)
    s.edge_angle_rad = edge_angle_rad(b.state.attitude);
    s.contacts = b.contacts;
    if (b.flex) {
        const flex::BoardBend bend = flex::board_bend(*b.flex);
        s.bend_m = bend.centre_deflection_m;
        s.twist_rad = bend.twist_rad;
    }
    if (b.rider) {
        s.rider_position_m = g * b.rider->position_m;
        s.rider_lean_rad = b.rider->lean_rad;
    }
    return s;
}

void add_to_profile(const BoardBody& b, PressureProfile& profile) {
    const double length_m = b.shape.design().length_m, bin_m = length_m / kProfileBins;
    if (profile.x_m.empty()) {
        for (int k = 0; k < kProfileBins; ++k) profile.x_m.push_back(-length_m / 2 + (k + 0.5) * bin_m);
        profile.base_N_m.assign(kProfileBins, 0.0);
        profile.edge_N_m.assign(kProfileBins, 0.0);
    }
    for (std::size_t k = 0; k < b.profile_base_N.size(); ++k) {
        profile.base_N_m[k] += b.profile_base_N[k] / bin_m;
        profile.edge_N_m[k] += b.profile_edge_N[k] / bin_m;
    }
    ++profile.samples;
}

void finish_profile(PressureProfile& profile) {
    if (profile.samples == 0) return;
    for (double* v : {profile.base_N_m.data(), profile.edge_N_m.data()})
        for (std::size_t k = 0; k < profile.x_m.size(); ++k) v[k] /= profile.samples;
}

std::vector<AverageBin> bin_averages(const std::vector<Sample>& samples, double window_s) {
    std::vector<AverageBin> bins;
    for (const Sample& s : samples) {
        const auto k = static_cast<std::size_t>(std::floor(s.t_s / window_s + 1e-9));
        while (bins.size() <= k) {
            AverageBin b;
            b.t_start_s = bins.size() * window_s;
            b.t_end_s = b.t_start_s + window_s;
            bins.push_back(b);
        }
        AverageBin& b = bins[k];
        b.snow_force_N += s.snow_force_N;
        b.snow_force_board_N += s.snow_force_board_N;
        b.attack_angle_rad += s.attack_angle_rad;
        b.edge_angle_rad += s.edge_angle_rad;
        b.y_m += s.position_m.y();
        ++b.samples;
    }
    for (AverageBin& b : bins)
        if (b.samples) {
            const double inv = 1.0 / b.samples;
            b.snow_force_N *= inv;
            b.snow_force_board_N *= inv;
            b.attack_angle_rad *= inv;
            b.edge_angle_rad *= inv;
            b.y_m *= inv;
        }
    return bins;
}

namespace {

/// Arc length s (m) and unwrapped velocity heading psi (rad) along a path.
struct HeadingProfile {
    std::vector<double> s, psi;
};

HeadingProfile heading_profile(const std::vector<PathPoint>& path) {
    HeadingProfile h{std::vector<double>(path.size(), 0.0), std::vector<double>(path.size(), 0.0)};
    if (path.empty()) return h;
    h.psi[0] = std::atan2(path[0].velocity_m_s.y(), path[0].velocity_m_s.x());
    for (std::size_t k = 1; k < path.size(); ++k) {
        h.s[k] = h.s[k - 1] + (path[k].position_m - path[k - 1].position_m).norm();
        const double heading = std::atan2(path[k].velocity_m_s.y(), path[k].velocity_m_s.x());
        h.psi[k] = h.psi[k - 1] + wrap_angle(heading - h.psi[k - 1]);
    }
    return h;
}

}  // namespace

double mean_path_curvature(const std::vector<PathPoint>& path) {
    if (path.size() < 3) return 0;
    const auto [s, psi] = heading_profile(path);
    // least-squares slope d psi / d s
    const double n = static_cast<double>(path.size());
    double s_mean = 0, psi_mean = 0;
    for (std::size_t k = 0; k < path.size(); ++k) s_mean += s[k], psi_mean += psi[k];
    s_mean /= n;
    psi_mean /= n;
    double sxx = 0, sxy = 0;
    for (std::size_t k = 0; k < path.size(); ++k) {
        sxx += (s[k] - s_mean) * (s[k] - s_mean);
        sxy += (s[k] - s_mean) * (psi[k] - psi_mean);
    }
    return sxx > 0 ? sxy / sxx : 0;
}

double turn_radius_from_curvature(double curvature_1_m) {
    constexpr double kStraight_1_m = 1e-3;  // below this (R > 1 km) the path counts as straight
    if (!(std::abs(curvature_1_m) >= kStraight_1_m)) return std::numeric_limits<double>::infinity();
    return 1.0 / curvature_1_m;
}

double steady_turn_radius(const std::vector<PathPoint>& path) {
    constexpr double kAbsent = std::numeric_limits<double>::quiet_NaN();
    if (path.size() < kSteadyMinPoints) return kAbsent;
    const double mean_1_m = mean_path_curvature(path);
    const auto [s, psi] = heading_profile(path);
    // psi = c0 + c1 u + c2 u^2 in u = s - s_mid (centred for conditioning):
    // the curvature d psi / d s = c1 + 2 c2 u runs from c1 - c2 S to c1 + c2 S
    const double s_mid = 0.5 * (s.front() + s.back()), span_m = s.back() - s.front();
    if (!(span_m > 0)) return kAbsent;
    Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
    Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
    for (std::size_t k = 0; k < s.size(); ++k) {
        const double u = s[k] - s_mid;
        const Vector3d basis(1, u, u * u);
        normal += basis * basis.transpose();
        rhs += basis * psi[k];
    }
    const Vector3d c = normal.ldlt().solve(rhs);
    const double change_1_m = std::abs(2 * c(2) * span_m);
    const double radius_m = turn_radius_from_curvature(mean_1_m);
    if (std::isinf(radius_m)) return change_1_m < 1e-3 ? radius_m : kAbsent;  // straight, unless it bends both ways
    return change_1_m <= kSteadyCurvatureChange * std::abs(mean_1_m) ? radius_m : kAbsent;
}

RunSummary summarize(const std::vector<Sample>& samples, const std::vector<AverageBin>& averages, const RunParams& run,
                     double slope_angle_rad, double surface_height_m, double thickness_m) {
    RunSummary sum;
    if (samples.empty()) return sum;
    const double y0 = samples.front().position_m.y();
    sum.final_lateral_m = samples.back().position_m.y() - y0;
    for (const Sample& s : samples) sum.max_lateral_m = std::max(sum.max_lateral_m, std::abs(s.position_m.y() - y0));
    for (const AverageBin& b : averages)
        if (b.samples) sum.max_abs_force_Y_N = std::max(sum.max_abs_force_Y_N, std::abs(b.snow_force_N.y()));
    const Eigen::Quaterniond to_slope = slope_to_global(slope_angle_rad).conjugate();
    std::vector<PathPoint> path;
    double attack = 0, edge = 0, sink = 0;
    for (const Sample& s : samples) {
        if (s.t_s < run.steering_end_s) continue;
        const Vector3d p = to_slope * s.position_m;
        const Vector3d v = to_slope * s.velocity_m_s;
        path.push_back({p.head<2>(), v.head<2>()});
        attack += s.attack_angle_rad;
        edge += s.edge_angle_rad;
        sink += surface_height_m - (p.z() - thickness_m / 2);
    }
    if (!path.empty()) {
        const double inv = 1.0 / static_cast<double>(path.size());
        sum.mean_attack_angle_rad = attack * inv;
        sum.mean_edge_angle_rad = edge * inv;
        sum.sink_m = sink * inv;
    }
    sum.turn_radius_m = steady_turn_radius(path);
    sum.skid = std::abs(sum.mean_attack_angle_rad) > run.skid_threshold_deg * std::numbers::pi / 180;
    return sum;
}

}  // namespace snowdem::solver
