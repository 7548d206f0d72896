#pragma once
// The columns of a run's result tables, in the order both backends write and
// read them (schema/sql: samples, averages, summaries, pressure_profiles).

namespace snowdem::service {

inline constexpr const char* kSampleColumns =
    "t_s, x_m, y_m, z_m, vx_m_s, vy_m_s, vz_m_s, qw, qx, qy, qz, roll_rad, pitch_rad, yaw_rad, "
    "wx_rad_s, wy_rad_s, wz_rad_s, force_X_N, force_Y_N, force_Z_N, force_bx_N, force_by_N, force_bz_N, "
    "torque_X_Nm, torque_Y_Nm, torque_Z_Nm, attack_angle_rad, edge_angle_rad, contacts, bend_m, twist_rad";
inline constexpr int kSampleValues = 31;

inline constexpr const char* kAverageColumns =
    "t_start_s, t_end_s, force_X_N, force_Y_N, force_Z_N, force_bx_N, force_by_N, force_bz_N, "
    "attack_angle_rad, edge_angle_rad, y_m, samples";

inline constexpr const char* kSummaryColumns =
    "final_lateral_m, max_lateral_m, max_abs_force_Y_N, mean_attack_angle_rad, mean_edge_angle_rad, sink_m, "
    "turn_radius_m, skid, left_slope, left_slope_t_s, steps, particles, wall_s, particle_steps_per_s, seed, "
    "version";

/// A pressure profile's bin, after run_id.
inline constexpr const char* kProfileColumns = "bin, x_m, base_N_m, edge_N_m, samples";

inline constexpr int kAverageValues = 12;
inline constexpr int kSummaryValues = 16;

}  // namespace snowdem::service
