#include "edge_control.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace snowdem::solver {

using Eigen::Vector3d;

double edge_angle_rad(const Eigen::Quaterniond& attitude) {
    const Vector3d ey = attitude * Vector3d::UnitY();
    return -std::asin(std::clamp(ey.z(), -1.0, 1.0));
}

double edge_angle_rate_rad_s(const Eigen::Quaterniond& attitude, const Vector3d& omega_rad_s) {
    const Vector3d ey = attitude * Vector3d::UnitY();
    const double cos_phi = std::sqrt(std::max(0.0, 1.0 - ey.z() * ey.z()));
    if (cos_phi < 1e-9) return 0.0;  // the board on its edge: phi' is not defined
    return -omega_rad_s.cross(ey).z() / cos_phi;
}

double edge_angle_target_rad(const EdgeControl& c, double t_s) {
    const double target_rad = c.target_edge_angle_deg * std::numbers::pi / 180.0;
    if (t_s < c.start_s) return 0.0;
    if (c.ramp_s <= 0 || t_s >= c.start_s + c.ramp_s) return target_rad;
    return target_rad * (t_s - c.start_s) / c.ramp_s;
}

double edge_angle_target_rate_rad_s(const EdgeControl& c, double t_s) {
    if (c.ramp_s <= 0 || t_s < c.start_s || t_s >= c.start_s + c.ramp_s) return 0.0;
    return c.target_edge_angle_deg * std::numbers::pi / 180.0 / c.ramp_s;
}

Vector3d edge_control_torque_Nm(const EdgeControl& c, const EdgeControlState& memory, const RigidBodyProps& props,
                                const RigidBodyState& state, double t_s) {
    if (!c.enabled) return Vector3d::Zero();
    const double phi = edge_angle_rad(state.attitude);
    const double phi_rate = edge_angle_rate_rad_s(state.attitude, angular_velocity(props, state));
    const double u = c.stiffness_Nm_per_rad * (edge_angle_target_rad(c, t_s) - phi) +
                     c.integral_Nm_per_rad_s * memory.error_integral_rad_s +
                     c.damping_Nm_s_per_rad * (edge_angle_target_rate_rad_s(c, t_s) - phi_rate);
    const double roll_Nm = -std::clamp(u, -c.max_torque_Nm, c.max_torque_Nm);
    return state.attitude * Vector3d(roll_Nm, 0, 0);
}

void advance_edge_control(const EdgeControl& c, EdgeControlState& memory, const Eigen::Quaterniond& attitude,
                          double t_s, double dt_s) {
    // integrated once the target holds: the ramp's lag would wind it up
    if (!c.enabled || c.integral_Nm_per_rad_s <= 0 || t_s < c.start_s + c.ramp_s) return;
    memory.error_integral_rad_s += (edge_angle_target_rad(c, t_s) - edge_angle_rad(attitude)) * dt_s;
    const double bound = c.max_torque_Nm / c.integral_Nm_per_rad_s;
    memory.error_integral_rad_s = std::clamp(memory.error_integral_rad_s, -bound, bound);
}

}  // namespace snowdem::solver
