#include "field_rules.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace snowdem::schema {

namespace {

using solver::BedParams;
using solver::BoardDesign;
using solver::BoardPair;
using solver::CompareParams;
using solver::ComparisonMargins;
using solver::EdgeControl;
using solver::RiderParams;
using solver::BoardFlex;
using solver::RunParams;
using solver::SnowParams;
using solver::Study;
using solver::TorqueSegment;

/// [minimum, maximum], or (minimum, maximum] with `above`.
struct Range {
    double minimum, maximum;
    bool exclusive_minimum = false;
};
constexpr Range closed(double lo, double hi) { return {lo, hi, false}; }
constexpr Range above(double lo, double hi) { return {lo, hi, true}; }

template <class T, class M>
Field<T> field(std::string_view key, FieldType type, M T::*member, Range r, FieldUnit unit = FieldUnit::same) {
    return {{key, type, r.minimum, r.maximum, r.exclusive_minimum, false, unit}, member};
}

// The bounds are hard limits of what the solver is meant for, not the physics'
// own limits: a cheap first guard against requests that would run for days or
// describe no snowboard. Cross-field rules (effective edge < length, sidecut
// deeper than half the width, start on the bed, torque end after start) are
// solver::check's, run after these.
constexpr FieldType kNum = FieldType::number;
constexpr FieldType kInt = FieldType::integer;

}  // namespace

std::span<const Field<Study>> study_fields() {
    static const Field<Study> fields[] = {
        field("name", FieldType::name, &Study::name, closed(1, kMaxNameLength)),
        field("bed_count", kInt, &Study::bed_count, closed(1, kMaxBedCount)),
    };
    return fields;
}

std::span<const Field<CompareParams>> compare_fields() {
    static const Field<CompareParams> fields[] = {
        field("max_bed_count", kInt, &CompareParams::max_bed_count, closed(0, kMaxBedCount)),
        field("bed_step", kInt, &CompareParams::bed_step, closed(1, kMaxBedCount)),
    };
    return fields;
}

std::span<const Field<ComparisonMargins>> margin_fields() {
    using M = ComparisonMargins;
    static const Field<M> fields[] = {
        field("final_lateral_m", kNum, &M::final_lateral_m, closed(0, 10)),
        field("max_lateral_m", kNum, &M::max_lateral_m, closed(0, 10)),
        field("max_abs_force_Y_N", kNum, &M::max_abs_force_Y_N, closed(0, 1e4)),
        field("mean_attack_angle_deg", kNum, &M::mean_attack_angle_deg, closed(0, 90)),
        field("mean_edge_angle_deg", kNum, &M::mean_edge_angle_deg, closed(0, 90)),
        field("sink_m", kNum, &M::sink_m, closed(0, 1)),
        field("turn_radius_m", kNum, &M::turn_radius_m, closed(0, 1e3)),
    };
    return fields;
}

std::span<const Field<BoardPair>> pair_fields() {
    static const Field<BoardPair> fields[] = {
        field("a", FieldType::name, &BoardPair::a, closed(1, kMaxNameLength)),
        field("b", FieldType::name, &BoardPair::b, closed(1, kMaxNameLength)),
    };
    return fields;
}

std::span<const Field<SnowParams>> snow_fields() {
    static const Field<SnowParams> fields[] = {
        field("particle_diameter_m", kNum, &SnowParams::particle_diameter_m, closed(0.005, 0.1)),
        field("diameter_spread", kNum, &SnowParams::diameter_spread, closed(0, 0.4)),
        field("density_kg_m3", kNum, &SnowParams::density_kg_m3, closed(50, 3000)),
        field("normal_stiffness_N_m", kNum, &SnowParams::normal_stiffness_N_m, closed(100, 1e7)),
        field("tangential_stiffness_ratio", kNum, &SnowParams::tangential_stiffness_ratio, above(0, 1)),
        field("restitution", kNum, &SnowParams::restitution, above(0, 1)),
        field("friction_particle", kNum, &SnowParams::friction_particle, closed(0, 2)),
        field("friction_board", kNum, &SnowParams::friction_board, closed(0, 2)),
        field("rolling_friction", kNum, &SnowParams::rolling_friction, closed(0, 1)),
        field("bond_radius_ratio", kNum, &SnowParams::bond_radius_ratio, closed(0, 1)),
        field("bond_normal_stiffness_N_m3", kNum, &SnowParams::bond_normal_stiffness_N_m3, above(0, 1e13)),
        field("bond_shear_stiffness_N_m3", kNum, &SnowParams::bond_shear_stiffness_N_m3, above(0, 1e13)),
        field("bond_tensile_strength_Pa", kNum, &SnowParams::bond_tensile_strength_Pa, above(0, 1e8)),
        field("bond_shear_strength_Pa", kNum, &SnowParams::bond_shear_strength_Pa, above(0, 1e8)),
        field("bond_gap_m", kNum, &SnowParams::bond_gap_m, closed(0, 0.01)),
    };
    return fields;
}

std::span<const Field<BedParams>> bed_fields() {
    static const Field<BedParams> fields[] = {
        field("slope_angle_deg", kNum, &BedParams::slope_angle_rad, closed(0, 60), FieldUnit::degrees),
        field("length_m", kNum, &BedParams::length_m, closed(0.5, 20)),
        field("width_m", kNum, &BedParams::width_m, closed(0.3, 10)),
        field("layers", kInt, &BedParams::layers, closed(1, 20)),
        field("seed", kInt, &BedParams::seed, closed(0, 4294967295.0)),
        field("settle_max_time_s", kNum, &BedParams::settle_max_time_s, above(0, 10)),
        field("settle_kinetic_energy_J", kNum, &BedParams::settle_kinetic_energy_J, above(0, 1)),
    };
    return fields;
}

std::span<const Field<RunParams>> run_fields() {
    static const Field<RunParams> fields[] = {
        field("duration_s", kNum, &RunParams::duration_s, above(0, 10)),
        field("dt_s", kNum, &RunParams::dt_s, closed(0, 1e-3)),
        field("output_interval_s", kNum, &RunParams::output_interval_s, closed(1e-4, 1)),
        field("average_window_s", kNum, &RunParams::average_window_s, closed(1e-3, 10)),
        field("initial_speed_m_s", kNum, &RunParams::initial_speed_m_s, closed(0, 20)),
        field("start_from_uphill_m", kNum, &RunParams::start_from_uphill_m, closed(0, 20)),
        field("skin_m", kNum, &RunParams::skin_m, closed(0, 0.1)),
        field("speed_limit_m_s", kNum, &RunParams::speed_limit_m_s, closed(1, 1000)),
        field("steering_end_s", kNum, &RunParams::steering_end_s, closed(0, 10)),
        field("skid_threshold_deg", kNum, &RunParams::skid_threshold_deg, closed(0, 90)),
        field("active_region", FieldType::boolean, &RunParams::active_region, closed(0, 0)),
        field("active_region_margin_m", kNum, &RunParams::active_region_margin_m, closed(0, 2)),
        field("active_region_wake_speed_m_s", kNum, &RunParams::active_region_wake_speed_m_s, above(0, 10)),
        field("active_region_start_margin_m", kNum, &RunParams::active_region_start_margin_m, closed(0, 2)),
        field("active_region_start_s", kNum, &RunParams::active_region_start_s, closed(0, 10)),
        field("mixed_precision", FieldType::boolean, &RunParams::mixed_precision, closed(0, 0)),
    };
    return fields;
}

std::span<const Field<EdgeControl>> edge_control_fields() {
    static const Field<EdgeControl> fields[] = {
        field("enabled", FieldType::boolean, &EdgeControl::enabled, closed(0, 0)),
        field("target_edge_angle_deg", kNum, &EdgeControl::target_edge_angle_deg, closed(-80, 80)),
        field("start_s", kNum, &EdgeControl::start_s, closed(0, 10)),
        field("ramp_s", kNum, &EdgeControl::ramp_s, closed(0, 10)),
        field("stiffness_Nm_per_rad", kNum, &EdgeControl::stiffness_Nm_per_rad, closed(0, 1e5)),
        field("damping_Nm_s_per_rad", kNum, &EdgeControl::damping_Nm_s_per_rad, closed(0, 1e3)),
        field("integral_Nm_per_rad_s", kNum, &EdgeControl::integral_Nm_per_rad_s, closed(0, 1e6)),
        field("max_torque_Nm", kNum, &EdgeControl::max_torque_Nm, closed(0, 2000)),
    };
    return fields;
}

std::span<const Field<RiderParams>> rider_fields() {
    static const Field<RiderParams> fields[] = {
        field("at_height", FieldType::boolean, &RiderParams::at_height, closed(0, 0)),
        field("com_height_m", kNum, &RiderParams::com_height_m, closed(0.2, 2)),
    };
    return fields;
}

std::span<const Field<TorqueSegment>> torque_fields() {
    static const Field<TorqueSegment> fields[] = {
        field("start_s", kNum, &TorqueSegment::start_s, closed(0, 10)),
        field("end_s", FieldType::number_or_null, &TorqueSegment::end_s, above(0, 10)),
        field("torque_Nm", FieldType::vector3, &TorqueSegment::torque_Nm, closed(-500, 500)),
    };
    return fields;
}

std::span<const Field<BoardDesign>> board_fields() {
    static const Field<BoardDesign> fields[] = {
        field("name", FieldType::name, &BoardDesign::name, closed(1, kMaxNameLength)),
        field("sidecut_radius_m", FieldType::number_or_null, &BoardDesign::sidecut_radius_m, closed(1, 1000)),
        field("length_m", kNum, &BoardDesign::length_m, closed(0.5, 2.5)),
        field("width_m", kNum, &BoardDesign::width_m, closed(0.1, 0.6)),
        field("effective_edge_m", kNum, &BoardDesign::effective_edge_m, closed(0.2, 2.4)),
        field("thickness_m", kNum, &BoardDesign::thickness_m, closed(0.002, 0.05)),
        field("kick_height_m", kNum, &BoardDesign::kick_height_m, closed(0, 0.2)),
        field("board_mass_kg", kNum, &BoardDesign::board_mass_kg, closed(0.5, 20)),
        field("rider_mass_kg", kNum, &BoardDesign::rider_mass_kg, closed(0, 200)),
        field("stance_width_m", kNum, &BoardDesign::stance_width_m, closed(0.1, 1.5)),
        field("stance_setback_m", kNum, &BoardDesign::stance_setback_m, closed(-0.3, 0.3)),
        field("inertia_kg_m2", FieldType::vector3, &BoardDesign::inertia_kg_m2, closed(0.001, 100)),
    };
    return fields;
}

std::span<const Field<BoardFlex>> flex_fields() {
    static const Field<BoardFlex> fields[] = {
        field("flexible", FieldType::boolean, &BoardFlex::flexible, closed(0, 0)),
        // the beam's step falls as the elements' length squared: 100 is 1.5 cm
        field("elements", kInt, &BoardFlex::elements, closed(4, 100)),
        field("stiffness_scale", kNum, &BoardFlex::stiffness_scale, above(0, 1000)),
        field("bending_damping_ratio", kNum, &BoardFlex::bending_damping_ratio, closed(0, 0.5)),
        field("torsion_damping_ratio", kNum, &BoardFlex::torsion_damping_ratio, closed(0, 0.5)),
    };
    return fields;
}

std::span<const ProfileField> profile_fields() {
    const auto profile = [](std::string_view key, Range r, solver::flex::ProfileTable BoardFlex::* member) {
        return ProfileField{{key, kNum, r.minimum, r.maximum, r.exclusive_minimum, false, FieldUnit::same}, member};
    };
    static const ProfileField fields[] = {
        profile("bending_stiffness_Nm2", above(0, 1e5), &BoardFlex::bending_stiffness_Nm2),
        profile("torsional_stiffness_Nm2", above(0, 1e5), &BoardFlex::torsional_stiffness_Nm2),
        profile("mass_distribution", above(0, 1e3), &BoardFlex::mass_distribution),
        profile("camber_m", closed(-0.1, 0.1), &BoardFlex::camber_m),
    };
    return fields;
}

bool valid_name(std::string_view name) {
    if (name.empty() || name.size() > kMaxNameLength || name == "." || name == "..") return false;
    for (char c : name) {
        const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' ||
                        c == '.' || c == '-';
        if (!ok) return false;
    }
    return true;
}

// Same expression as solver/scenario.h's default (10.0 * pi / 180.0), so 10 degrees
// decodes to exactly the default radians.
double to_radians(double deg) { return deg * 3.14159265358979323846 / 180.0; }

double to_degrees(double rad) {
    const double deg = rad * 180.0 / 3.14159265358979323846;
    if (!std::isfinite(deg)) return deg;
    // The shortest decimal that converts back to the same radians: 10, not 10.000000000000002.
    for (int digits = 1; digits <= 17; ++digits) {
        char text[40];
        std::snprintf(text, sizeof text, "%.*g", digits, deg);
        const double candidate = std::strtod(text, nullptr);
        if (to_radians(candidate) == rad) return candidate;
    }
    // No decimal near rad * 180 / pi maps back exactly: try the neighbouring doubles.
    double below = deg, above_deg = deg;
    for (int step = 0; step < 8; ++step) {
        below = std::nextafter(below, -INFINITY);
        above_deg = std::nextafter(above_deg, INFINITY);
        if (to_radians(below) == rad) return below;
        if (to_radians(above_deg) == rad) return above_deg;
    }
    return deg;
}

}  // namespace snowdem::schema
