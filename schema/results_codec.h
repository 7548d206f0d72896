#pragma once
// Results of runs as JSON and CSV, with unit-suffixed names (README.md, "Where the results go").
// The CLI writes these files and the service serves the same text.
#include "solver/run_record.h"
#include "solver/study.h"
#include "solver/sweep_response.h"

#include <nlohmann/json.hpp>

#include <string>

namespace snowdem::schema {

/// Header of the time-series CSV: t_s,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps,roll_deg,pitch_deg,yaw_deg,
/// F_X_N,F_Y_N,F_Z_N,f_x_N,f_y_N,f_z_N,attack_angle_deg,edge_angle_deg,contacts, then
/// qw,qx,qy,qz,wx_radps,wy_radps,wz_radps,T_X_Nm,T_Y_Nm,T_Z_Nm, then a flexible board's
/// bend_m,twist_deg (0 on a rigid board).
std::string timeseries_csv(const solver::RunRecord& run);
/// The pressure profile over the summary's window, a row a length bin, tail
/// first. Header: x_m,base_N_m,edge_N_m,total_N_m (normal force per length, N/m).
std::string pressure_profile_csv(const solver::RunRecord& run);
/// The same as JSON: {"x_m": [...], "base_N_m": [...], "edge_N_m": [...], "samples": n}.
nlohmann::json encode_pressure_profile(const solver::PressureProfile& profile);
/// Header: t_start_s,t_end_s,F_X_N,F_Y_N,F_Z_N,f_x_N,f_y_N,f_z_N,attack_angle_deg,edge_angle_deg,y_m,samples.
std::string averages_csv(const solver::RunRecord& run);

/// The same rows as JSON: {"columns": [...], "rows": [[...], ...]}.
nlohmann::json timeseries_json(const solver::RunRecord& run);
nlohmann::json averages_json(const solver::RunRecord& run);

/// Summary of one run: final_lateral_m, max_lateral_m, max_abs_force_Y_N, mean_attack_angle_deg,
/// mean_edge_angle_deg, sink_m, turn_radius_m (null when straight), skid ("skid"|"carve"),
/// left_slope, left_slope_t_s, steps, particles, wall_s, particle_steps_per_s, seed, version.
nlohmann::json encode_summary(const solver::RunSummary& summary);
/// The study table: [{"board": name, "<metric>": {"mean", "stddev", "ci95": [lo, hi], "n"}, ...}, ...]
/// (ci95: the mean's interval over the beds, null ends with fewer than two).
nlohmann::json encode_table(const std::vector<solver::BoardStats>& table);
/// The study table as fixed-width text for a terminal: mean +- the half-width
/// of its interval.
std::string format_table(const std::vector<solver::BoardStats>& table);

/// [{"a", "b", "metric", "difference", "ci95": [lo, hi], "verdict", "members", "n", "effect_size"}]:
/// a - b bed by bed; members: the beds a power estimate says would resolve an
/// unresolved comparison (null: no count would), the beds used when resolved.
nlohmann::json encode_comparisons(const std::vector<solver::MetricComparison>& comparisons);
/// {"field", "fit": "linear"|"inverse", "metrics": {key: {"value": [...], "mean": [...], "ci95": [[lo, hi], ...],
/// "slope", "slope_ci95": [lo, hi], "intercept", "r_squared"}}}: null without a sweep.
nlohmann::json encode_sweep(const solver::Study& study, const std::vector<solver::SweepResponse>& responses);
/// The fitted slopes of a sweep as fixed-width text ("" without a sweep).
std::string format_sweep(const solver::Study& study, const std::vector<solver::SweepResponse>& responses);
/// The comparisons as fixed-width text; "members" in parentheses: resolved with these.
std::string format_comparisons(const std::vector<solver::MetricComparison>& comparisons);

}  // namespace snowdem::schema
