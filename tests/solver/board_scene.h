#pragma once
// A small board scene for the stepping tests: a settled bed of < 4096
// particles (stepped on one thread, so in one summation order) and a short
// edged board sliding down it at 1 m/s.
#include "solver/dem_world.h"
#include "solver/snow_bed.h"
#include "solver/time_step.h"

#include <algorithm>
#include <cmath>

namespace snowdem::test {

// A settled bed small enough (< 4096 particles) to step on one thread.
inline const solver::SnowBed& board_scene_bed() {
    static const solver::SnowBed b = [] {
        solver::SnowParams s;
        s.normal_stiffness_N_m = 1e4;
        solver::BedParams p;
        p.length_m = 1.0;
        p.width_m = 0.5;
        p.layers = 2;
        p.settle_max_time_s = 0.25;
        return solver::build_bed(s, p, 3);
    }();
    return b;
}

// A short board sliding down the bed at 1 m/s, edged about its x axis.
inline solver::DemState board_on_bed(const solver::DemConfig& cfg) {
    const auto& b = board_scene_bed();
    solver::BoardDesign d;
    d.length_m = 0.4;
    d.width_m = 0.15;
    d.effective_edge_m = 0.3;
    d.board_mass_kg = 1.0;
    d.rider_mass_kg = 10.0;
    d.inertia_kg_m2 = {0.01, 0.1, 0.1};
    solver::DemState s;
    s.particles = b.particles;
    s.neighbors = solver::neighbor_list_from_contacts(s.particles.size(), b.contacts);
    const double x0 = 0.3;
    double top = 0;
    for (std::size_t i = 0; i < s.particles.size(); ++i) {
        const double* x = &s.particles.position_m[3 * i];
        if (std::abs(x[0] - x0) < d.length_m / 2 && std::abs(x[1]) < d.width_m / 2)
            top = std::max(top, x[2] + s.particles.radius_m[i]);
    }
    solver::BoardBody body{solver::BoardShape(d), {}, {}, {}, {}, {}, 0, {}, {}, {}};
    body.props.mass_kg = d.board_mass_kg + d.rider_mass_kg;
    body.props.inertia_kg_m2 = d.inertia_kg_m2;
    body.loads = {{0.0, 1e9, Eigen::Vector3d(-2.0, 0, 0)}};
    body.state.position_m = Eigen::Vector3d(x0, 0, top + d.thickness_m / 2 + 1e-4);
    body.state.velocity_m_s = Eigen::Vector3d(1.0, 0, 0);
    s.board = std::move(body);
    solver::dem_initialize(cfg, s);
    return s;
}

// The contact laws, slope and time step of the scene (full stepping).
inline solver::DemConfig board_scene_config() {
    const auto& b = board_scene_bed();
    solver::DemConfig cfg;
    cfg.particle = solver::particle_contact_params(b.snow);
    cfg.board = solver::board_contact_params(b.snow);
    const double theta = b.bed.slope_angle_rad;
    cfg.gravity_m_s2 = 9.81 * Eigen::Vector3d(std::sin(theta), 0, -std::cos(theta));
    cfg.dt_s = solver::shortest_contact_time(b.snow) / 20;
    cfg.skin_m = 0.002;
    return cfg;
}

// The scene with its snow sleeping far from the board (a small margin: most
// of this small bed sleeps).
inline solver::DemConfig board_scene_sleeping_config() {
    solver::DemConfig cfg = board_scene_config();
    cfg.active_region.enabled = true;
    cfg.active_region.board_margin_m = 0.05;
    cfg.active_region.start_s = 0;  // that margin from the start
    return cfg;
}

// The scene with the settling's background damping on.
inline solver::DemConfig board_scene_damped_config() {
    solver::DemConfig cfg = board_scene_config();
    cfg.background_damping_per_s = 30.0;
    return cfg;
}

// A light, short board on the board scene's bed with the active region on
// and a margin small enough for the bed to sleep mostly.
inline solver::Study small_board_on_scene_bed(double duration_s) {
    const solver::SnowBed& bed = board_scene_bed();
    solver::Study study;
    study.snow = bed.snow;
    study.bed = bed.bed;
    study.run.duration_s = duration_s;
    study.run.start_from_uphill_m = 0.3;
    study.run.active_region = true;
    study.run.active_region_margin_m = 0.02;
    solver::BoardDesign& d = study.boards[0];
    d.length_m = 0.4, d.width_m = 0.15, d.effective_edge_m = 0.3;
    d.board_mass_kg = 1.0, d.rider_mass_kg = 10.0, d.inertia_kg_m2 = {0.01, 0.1, 0.1};
    return study;
}

}  // namespace snowdem::test
