#pragma once
// Shared helpers of the schema tests: reading the committed files, finding an
// error by pointer, and comparing studies field by field.
#include "schema/scenario_codec.h"
#include "solver/scenario.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace snowdem::schema::test {

/// A file under schema/ (SNOWDEM_SCHEMA_DIR), e.g. "examples/paper_study.json".
inline std::string schema_file(const std::string& relative) {
    std::ifstream in(std::string(SNOWDEM_SCHEMA_DIR) + "/" + relative, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

/// The first error at exactly `pointer`, or nullptr.
inline const FieldError* error_at(const std::vector<FieldError>& errors, const std::string& pointer) {
    for (const auto& e : errors)
        if (e.pointer == pointer) return &e;
    return nullptr;
}

/// A valid document of one board, for the bad-input tests to spoil.
inline nlohmann::json one_board() {
    return nlohmann::json::parse(R"({"boards": [{"name": "R5", "sidecut_radius_m": 5}]})");
}

/// Decodes `doc`, expecting it to fail; returns the errors.
inline std::vector<FieldError> errors_of(const nlohmann::json& doc) {
    const auto d = decode_study(doc);
    EXPECT_FALSE(d.ok()) << "decoded although it should not: " << doc.dump();
    EXPECT_FALSE(d.value.has_value());
    return d.errors;
}

/// All errors, for failure messages.
inline std::string listed(const std::vector<FieldError>& errors) { return format_errors(errors); }

/// Names of the fields where a and b differ; written out field by field (not
/// from the codec's table) so that a field the table forgot shows up here.
inline std::vector<std::string> differences(const solver::Study& a, const solver::Study& b) {
    std::vector<std::string> d;
    const auto cmp = [&](bool same, const std::string& what) {
        if (!same) d.push_back(what);
    };
    cmp(a.name == b.name, "name");
    cmp(a.bed_count == b.bed_count, "bed_count");
    cmp(a.snow.particle_diameter_m == b.snow.particle_diameter_m, "snow.particle_diameter_m");
    cmp(a.snow.diameter_spread == b.snow.diameter_spread, "snow.diameter_spread");
    cmp(a.snow.density_kg_m3 == b.snow.density_kg_m3, "snow.density_kg_m3");
    cmp(a.snow.normal_stiffness_N_m == b.snow.normal_stiffness_N_m, "snow.normal_stiffness_N_m");
    cmp(a.snow.tangential_stiffness_ratio == b.snow.tangential_stiffness_ratio, "snow.tangential_stiffness_ratio");
    cmp(a.snow.restitution == b.snow.restitution, "snow.restitution");
    cmp(a.snow.friction_particle == b.snow.friction_particle, "snow.friction_particle");
    cmp(a.snow.friction_board == b.snow.friction_board, "snow.friction_board");
    cmp(a.snow.rolling_friction == b.snow.rolling_friction, "snow.rolling_friction");
    cmp(a.bed.slope_angle_rad == b.bed.slope_angle_rad, "bed.slope_angle_rad");
    cmp(a.bed.length_m == b.bed.length_m, "bed.length_m");
    cmp(a.bed.width_m == b.bed.width_m, "bed.width_m");
    cmp(a.bed.layers == b.bed.layers, "bed.layers");
    cmp(a.bed.seed == b.bed.seed, "bed.seed");
    cmp(a.bed.settle_max_time_s == b.bed.settle_max_time_s, "bed.settle_max_time_s");
    cmp(a.bed.settle_kinetic_energy_J == b.bed.settle_kinetic_energy_J, "bed.settle_kinetic_energy_J");
    cmp(a.run.duration_s == b.run.duration_s, "run.duration_s");
    cmp(a.run.dt_s == b.run.dt_s, "run.dt_s");
    cmp(a.run.output_interval_s == b.run.output_interval_s, "run.output_interval_s");
    cmp(a.run.average_window_s == b.run.average_window_s, "run.average_window_s");
    cmp(a.run.initial_speed_m_s == b.run.initial_speed_m_s, "run.initial_speed_m_s");
    cmp(a.run.start_from_uphill_m == b.run.start_from_uphill_m, "run.start_from_uphill_m");
    cmp(a.run.skin_m == b.run.skin_m, "run.skin_m");
    cmp(a.run.speed_limit_m_s == b.run.speed_limit_m_s, "run.speed_limit_m_s");
    cmp(a.run.steering_end_s == b.run.steering_end_s, "run.steering_end_s");
    cmp(a.run.skid_threshold_deg == b.run.skid_threshold_deg, "run.skid_threshold_deg");
    cmp(a.run.active_region == b.run.active_region, "run.active_region");
    cmp(a.run.active_region_margin_m == b.run.active_region_margin_m, "run.active_region_margin_m");
    cmp(a.run.active_region_wake_speed_m_s == b.run.active_region_wake_speed_m_s, "run.active_region_wake_speed_m_s");
    cmp(a.run.active_region_start_margin_m == b.run.active_region_start_margin_m, "run.active_region_start_margin_m");
    cmp(a.run.active_region_start_s == b.run.active_region_start_s, "run.active_region_start_s");
    cmp(a.run.mixed_precision == b.run.mixed_precision, "run.mixed_precision");
    const solver::EdgeControl &ea = a.run.edge_control, &eb = b.run.edge_control;
    cmp(ea.enabled == eb.enabled, "run.edge_control.enabled");
    cmp(ea.target_edge_angle_deg == eb.target_edge_angle_deg, "run.edge_control.target_edge_angle_deg");
    cmp(ea.start_s == eb.start_s, "run.edge_control.start_s");
    cmp(ea.ramp_s == eb.ramp_s, "run.edge_control.ramp_s");
    cmp(ea.stiffness_Nm_per_rad == eb.stiffness_Nm_per_rad, "run.edge_control.stiffness_Nm_per_rad");
    cmp(ea.damping_Nm_s_per_rad == eb.damping_Nm_s_per_rad, "run.edge_control.damping_Nm_s_per_rad");
    cmp(ea.integral_Nm_per_rad_s == eb.integral_Nm_per_rad_s, "run.edge_control.integral_Nm_per_rad_s");
    cmp(ea.max_torque_Nm == eb.max_torque_Nm, "run.edge_control.max_torque_Nm");
    const solver::RiderParams &ra = a.run.rider, &rb = b.run.rider;
    cmp(ra.at_height == rb.at_height, "run.rider.at_height");
    cmp(ra.com_height_m == rb.com_height_m, "run.rider.com_height_m");
    cmp(a.run.torques.size() == b.run.torques.size(), "run.torques.size");
    for (std::size_t k = 0; k < std::min(a.run.torques.size(), b.run.torques.size()); ++k) {
        const auto &x = a.run.torques[k], &y = b.run.torques[k];
        const std::string f = "run.torques[" + std::to_string(k) + "].";
        cmp(x.start_s == y.start_s, f + "start_s");
        cmp(x.end_s == y.end_s, f + "end_s");
        cmp(x.torque_Nm == y.torque_Nm, f + "torque_Nm");
    }
    cmp(a.sweep.field == b.sweep.field, "sweep.field");
    cmp(a.sweep.values == b.sweep.values, "sweep.values");
    cmp(a.sweep.fit_inverse == b.sweep.fit_inverse, "sweep.fit_inverse");
    cmp(a.boards.size() == b.boards.size(), "boards.size");
    for (std::size_t k = 0; k < std::min(a.boards.size(), b.boards.size()); ++k) {
        const auto &x = a.boards[k], &y = b.boards[k];
        const std::string f = "boards[" + std::to_string(k) + "].";
        cmp(x.name == y.name, f + "name");
        cmp(x.length_m == y.length_m, f + "length_m");
        cmp(x.width_m == y.width_m, f + "width_m");
        cmp(x.effective_edge_m == y.effective_edge_m, f + "effective_edge_m");
        cmp(x.sidecut_radius_m == y.sidecut_radius_m, f + "sidecut_radius_m");
        cmp(x.thickness_m == y.thickness_m, f + "thickness_m");
        cmp(x.kick_height_m == y.kick_height_m, f + "kick_height_m");
        cmp(x.board_mass_kg == y.board_mass_kg, f + "board_mass_kg");
        cmp(x.rider_mass_kg == y.rider_mass_kg, f + "rider_mass_kg");
        cmp(x.stance_width_m == y.stance_width_m, f + "stance_width_m");
        cmp(x.stance_setback_m == y.stance_setback_m, f + "stance_setback_m");
        cmp(x.inertia_kg_m2 == y.inertia_kg_m2, f + "inertia_kg_m2");
        cmp(x.flex.flexible == y.flex.flexible, f + "flex.flexible");
        cmp(x.flex.elements == y.flex.elements, f + "flex.elements");
        cmp(x.flex.stiffness_scale == y.flex.stiffness_scale, f + "flex.stiffness_scale");
        cmp(x.flex.bending_damping_ratio == y.flex.bending_damping_ratio, f + "flex.bending_damping_ratio");
        cmp(x.flex.torsion_damping_ratio == y.flex.torsion_damping_ratio, f + "flex.torsion_damping_ratio");
        const auto same_profile = [](const solver::flex::ProfileTable& p, const solver::flex::ProfileTable& q) {
            return p.x_m == q.x_m && p.value == q.value;
        };
        cmp(same_profile(x.flex.bending_stiffness_Nm2, y.flex.bending_stiffness_Nm2), f + "flex.bending_stiffness_Nm2");
        cmp(same_profile(x.flex.torsional_stiffness_Nm2, y.flex.torsional_stiffness_Nm2), f + "flex.torsional_stiffness_Nm2");
        cmp(same_profile(x.flex.mass_distribution, y.flex.mass_distribution), f + "flex.mass_distribution");
        cmp(same_profile(x.flex.camber_m, y.flex.camber_m), f + "flex.camber_m");
    }
    return d;
}

inline std::string joined(const std::vector<std::string>& names) {
    std::string s;
    for (const auto& n : names) s += n + " ";
    return s;
}

}  // namespace snowdem::schema::test
