#include "scenario.h"

#include "run_sweep.h"
#include "study_metrics.h"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <sstream>

namespace snowdem::solver {

Study paper_study() {
    Study study;
    study.name = "paper_study";
    study.run.duration_s = 1.2;        // the paper's run
    study.run.active_region = false;   // every particle stepped, as the paper's solver does
    study.bed_count = 1;               // one bed, as the paper ran
    study.compare.max_bed_count = 0;
    study.boards.clear();
    const std::pair<const char*, double> boards[] = {
        {"straight", std::numeric_limits<double>::infinity()},
        {"R15", 15.0},
        {"R10", 10.0},
        {"R5", 5.0},
    };
    for (const auto& [name, radius_m] : boards) {
        BoardDesign b;
        b.name = name;
        b.sidecut_radius_m = radius_m;
        study.boards.push_back(b);
    }
    return study;
}

Study one_board_study(const Study& study, const BoardDesign& board) {
    Study one = study;
    const auto it = std::find_if(study.boards.begin(), study.boards.end(),
                                 [&](const BoardDesign& b) { return b.name == board.name; });
    if (it != study.boards.end()) one.run = run_of_board(study, static_cast<std::size_t>(it - study.boards.begin()));
    one.boards = {board};
    one.compare.pairs.clear();
    one.sweep = SweepParams{};
    return one;
}

namespace {

// Appends "field: message" when !ok; returns ok.
bool require(std::ostringstream& out, bool ok, const std::string& field, const std::string& message) {
    if (!ok && out.tellp() == 0) out << field << ": " << message;
    return ok;
}

bool positive(double v) { return std::isfinite(v) && v > 0; }

void check_flex(std::ostringstream& e, const BoardFlex& flex, const std::string& f) {
    require(e, flex.elements >= 2, f + ".elements", "must be >= 2");
    require(e, positive(flex.stiffness_scale), f + ".stiffness_scale", "must be > 0");
    require(e, flex.bending_damping_ratio >= 0 && flex.bending_damping_ratio < 1, f + ".bending_damping_ratio",
            "must be in [0, 1)");
    require(e, flex.torsion_damping_ratio >= 0 && flex.torsion_damping_ratio < 1, f + ".torsion_damping_ratio",
            "must be in [0, 1)");
    const std::tuple<const flex::ProfileTable*, const char*, bool> profiles[] = {
        {&flex.bending_stiffness_Nm2, "bending_stiffness_Nm2", true},
        {&flex.torsional_stiffness_Nm2, "torsional_stiffness_Nm2", true},
        {&flex.mass_distribution, "mass_distribution", true},
        {&flex.camber_m, "camber_m", false},
    };
    for (const auto& [table, name, must_be_positive] : profiles) {
        if (table->x_m.empty() && table->value.empty()) continue;  // derived
        const std::string why = flex::check(*table);
        if (!require(e, why.empty(), f + "." + name, why)) continue;
        require(e, !must_be_positive || std::all_of(table->value.begin(), table->value.end(), positive), f + "." + name,
                "values must be > 0");
    }
}

}  // namespace

std::string check(const Study& s) {
    std::ostringstream e;
    require(e, positive(s.snow.particle_diameter_m), "snow.particle_diameter_m", "must be > 0");
    require(e, s.snow.diameter_spread >= 0 && s.snow.diameter_spread < 0.5, "snow.diameter_spread",
            "must be in [0, 0.5)");
    require(e, positive(s.snow.density_kg_m3), "snow.density_kg_m3", "must be > 0");
    require(e, positive(s.snow.normal_stiffness_N_m), "snow.normal_stiffness_N_m", "must be > 0");
    require(e, positive(s.snow.tangential_stiffness_ratio), "snow.tangential_stiffness_ratio", "must be > 0");
    require(e, s.snow.restitution > 0 && s.snow.restitution <= 1, "snow.restitution", "must be in (0, 1]");
    require(e, s.snow.friction_particle >= 0, "snow.friction_particle", "must be >= 0");
    require(e, s.snow.friction_board >= 0, "snow.friction_board", "must be >= 0");
    require(e, s.snow.rolling_friction >= 0, "snow.rolling_friction", "must be >= 0");
    require(e, s.snow.bond_radius_ratio >= 0 && s.snow.bond_radius_ratio <= 1, "snow.bond_radius_ratio",
            "must be in [0, 1]");
    require(e, positive(s.snow.bond_normal_stiffness_N_m3), "snow.bond_normal_stiffness_N_m3", "must be > 0");
    require(e, positive(s.snow.bond_shear_stiffness_N_m3), "snow.bond_shear_stiffness_N_m3", "must be > 0");
    require(e, positive(s.snow.bond_tensile_strength_Pa), "snow.bond_tensile_strength_Pa", "must be > 0");
    require(e, positive(s.snow.bond_shear_strength_Pa), "snow.bond_shear_strength_Pa", "must be > 0");
    require(e, s.snow.bond_gap_m >= 0, "snow.bond_gap_m", "must be >= 0");
    require(e, s.bed.slope_angle_rad >= 0 && s.bed.slope_angle_rad < 1.2, "bed.slope_angle", "must be in [0, 69) deg");
    require(e, positive(s.bed.length_m), "bed.length_m", "must be > 0");
    require(e, positive(s.bed.width_m), "bed.width_m", "must be > 0");
    require(e, s.bed.layers >= 1, "bed.layers", "must be >= 1");
    require(e, positive(s.bed.settle_max_time_s), "bed.settle_max_time_s", "must be > 0");
    require(e, positive(s.bed.settle_kinetic_energy_J), "bed.settle_kinetic_energy_J", "must be > 0");
    require(e, positive(s.run.duration_s), "run.duration_s", "must be > 0");
    require(e, s.run.dt_s >= 0 && std::isfinite(s.run.dt_s), "run.dt_s", "must be >= 0 (0 = automatic)");
    require(e, positive(s.run.output_interval_s), "run.output_interval_s", "must be > 0");
    require(e, positive(s.run.average_window_s), "run.average_window_s", "must be > 0");
    require(e, std::isfinite(s.run.initial_speed_m_s), "run.initial_speed_m_s", "must be finite");
    require(e, s.run.start_from_uphill_m >= 0 && s.run.start_from_uphill_m <= s.bed.length_m,
            "run.start_from_uphill_m", "must lie on the bed");
    require(e, s.run.skin_m >= 0, "run.skin_m", "must be >= 0 (0 = automatic)");
    require(e, positive(s.run.speed_limit_m_s), "run.speed_limit_m_s", "must be > 0");
    const EdgeControl& ec = s.run.edge_control;
    require(e, std::isfinite(ec.target_edge_angle_deg) && std::abs(ec.target_edge_angle_deg) < 90,
            "run.edge_control.target_edge_angle_deg", "must lie in (-90, 90) deg");
    require(e, ec.start_s >= 0 && ec.ramp_s >= 0, "run.edge_control", "needs start_s >= 0 and ramp_s >= 0");
    require(e, ec.stiffness_Nm_per_rad >= 0 && ec.damping_Nm_s_per_rad >= 0 && ec.integral_Nm_per_rad_s >= 0 &&
                   ec.max_torque_Nm >= 0,
            "run.edge_control", "needs stiffness, damping, integral and max_torque >= 0");
    const RiderParams& rider = s.run.rider;
    require(e, positive(rider.com_height_m) && rider.com_height_m <= 2.5, "run.rider.com_height_m",
            "must lie in (0, 2.5] m");
    for (std::size_t k = 0; k < s.run.torques.size(); ++k) {
        const auto& seg = s.run.torques[k];
        const std::string f = "run.torques[" + std::to_string(k) + "]";
        require(e, seg.start_s >= 0 && seg.end_s > seg.start_s, f, "needs 0 <= start_s < end_s");
        require(e, seg.torque_Nm.allFinite(), f + ".torque_Nm", "must be finite");
    }
    require(e, s.bed_count >= 1, "bed_count", "must be >= 1");
    const CompareParams& c = s.compare;
    require(e, c.max_bed_count >= 0, "compare.max_bed_count", "must be >= 0");
    require(e, c.bed_step >= 1, "compare.bed_step", "must be >= 1");
    require(e, !c.decide_on.empty(), "compare.decide_on", "must name at least one metric");
    for (const std::string& key : c.decide_on) {
        const auto& metrics = study_metrics();
        require(e, std::any_of(metrics.begin(), metrics.end(), [&](const StudyMetric& m) { return m.key == key; }),
                "compare.decide_on", "names '" + key + "', not a metric");
    }
    for (std::size_t k = 0; k < c.pairs.size(); ++k) {
        const auto named = [&](const std::string& n) {
            return std::any_of(s.boards.begin(), s.boards.end(), [&](const BoardDesign& b) { return b.name == n; });
        };
        const std::string f = "compare.pairs[" + std::to_string(k) + "]";
        require(e, named(c.pairs[k].a) && named(c.pairs[k].b), f, "must name two of the study's boards");
        require(e, c.pairs[k].a != c.pairs[k].b, f, "must name two different boards");
    }
    require(e, !s.boards.empty(), "boards", "needs at least one board");
    for (std::size_t k = 0; k < s.boards.size(); ++k) {
        const auto& b = s.boards[k];
        const std::string f = "boards[" + std::to_string(k) + "]";
        require(e, positive(b.length_m), f + ".length_m", "must be > 0");
        require(e, positive(b.width_m), f + ".width_m", "must be > 0");
        require(e, positive(b.effective_edge_m) && b.effective_edge_m < b.length_m, f + ".effective_edge_m",
                "must be in (0, length_m)");
        require(e, b.straight() || b.sidecut_radius_m > b.effective_edge_m / 2, f + ".sidecut_radius_m",
                "must exceed effective_edge_m / 2");
        if (!b.straight()) {
            const double half = b.effective_edge_m / 2;
            const double depth = b.sidecut_radius_m - std::sqrt(b.sidecut_radius_m * b.sidecut_radius_m - half * half);
            require(e, 2 * depth < b.width_m, f + ".sidecut_radius_m", "sidecut deeper than half the width");
        }
        require(e, positive(b.thickness_m), f + ".thickness_m", "must be > 0");
        require(e, b.kick_height_m >= 0, f + ".kick_height_m", "must be >= 0");
        require(e, positive(b.board_mass_kg + b.rider_mass_kg) && b.board_mass_kg >= 0 && b.rider_mass_kg >= 0,
                f + ".mass", "board and rider masses must be >= 0 with a positive total");
        require(e, !s.run.rider.at_height || positive(b.rider_mass_kg), f + ".rider_mass_kg",
                "must be > 0 with the rider at height (run.rider.at_height)");
        require(e, b.inertia_kg_m2.allFinite() && (b.inertia_kg_m2.array() > 0).all(), f + ".inertia_kg_m2",
                "must be > 0");
        // the bindings carry a flexible board's rider (a rigid one's moves with its centre)
        require(e, !b.flex.flexible || (positive(b.stance_width_m) &&
                                        b.stance_width_m / 2 + std::abs(b.stance_setback_m) < b.length_m / 2),
                f + ".stance_width_m", "must be > 0, the bindings (with the setback) on a flexible board");
        check_flex(e, b.flex, f + ".flex");
    }
    return e.str();
}

}  // namespace snowdem::solver
