// The active region's compact stepping (only the rows of awake snow, and
// rebuilds that copy the rows nothing near has moved) against the sweep of
// every row that skips sleeping pairs: the same motion bit for bit. And the
// stepped rows hold every pair an awake particle is in.
#include "solver/active_region.h"
#include "solver/dem_world.h"
#include "solver/snow_bed.h"
#include "solver/time_step.h"

#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>

namespace snowdem {
namespace {

// A settled bed small enough (< 4096 particles) to step on one thread.
const solver::SnowBed& bed() {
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
solver::DemState board_on_bed(const solver::DemConfig& cfg) {
    const auto& b = bed();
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

solver::DemConfig config(bool compact) {
    const auto& b = bed();
    solver::DemConfig cfg;
    cfg.particle = solver::particle_contact_params(b.snow);
    cfg.board = solver::board_contact_params(b.snow);
    const double theta = b.bed.slope_angle_rad;
    cfg.gravity_m_s2 = 9.81 * Eigen::Vector3d(std::sin(theta), 0, -std::cos(theta));
    cfg.dt_s = solver::shortest_contact_time(b.snow) / 20;
    cfg.skin_m = 0.002;
    cfg.active_region.enabled = true;
    cfg.active_region.compact = compact;
    cfg.active_region.board_margin_m = 0.05;  // a small bed: keep most of it asleep
    return cfg;
}

TEST(ActiveRegion, CompactSteppingMovesEverythingAsTheFullSweepBitForBit) {
    ASSERT_LT(bed().particles.size(), 4096u);  // one thread: the same summation order
    const solver::DemConfig full_cfg = config(false), compact_cfg = config(true);
    solver::DemState full = board_on_bed(full_cfg), compact = board_on_bed(compact_cfg);
    const long mobile = static_cast<long>(full.particles.count(solver::kMobile));
    long stepped_rows_min = static_cast<long>(full.particles.size());
    for (int k = 0; k < 600; ++k) {
        solver::dem_step(full_cfg, full);
        solver::dem_step(compact_cfg, compact);
        long rows = 0;
        for (std::size_t r = 0; r < compact.active_rows.size(); r += 2)
            rows += compact.active_rows[r + 1] - compact.active_rows[r];
        stepped_rows_min = std::min(stepped_rows_min, rows);
    }
    // the scene sleeps most snow, rebuilds the list, and the board carves
    EXPECT_LT(compact.awake_count, mobile / 2);
    EXPECT_GT(compact.awake_count, 50);
    EXPECT_LT(stepped_rows_min, static_cast<long>(compact.particles.size()) / 2);
    EXPECT_GT(compact.neighbors.builds, 3);
    EXPECT_GT(compact.board->contacts, 10);
    EXPECT_EQ(full.awake_count, compact.awake_count);
    EXPECT_EQ(full.awake, compact.awake);
    EXPECT_EQ(full.particles.position_m, compact.particles.position_m);
    EXPECT_EQ(full.particles.velocity_m_s, compact.particles.velocity_m_s);
    EXPECT_EQ(full.particles.angular_velocity_rad_s, compact.particles.angular_velocity_rad_s);
    EXPECT_EQ(full.board->state.position_m, compact.board->state.position_m);
    EXPECT_EQ(full.board->state.angular_momentum, compact.board->state.angular_momentum);
    EXPECT_EQ(full.board->snow_force_N, compact.board->snow_force_N);
    EXPECT_EQ(full.neighbors.builds, compact.neighbors.builds);
}

TEST(ActiveRegion, SteppedRowsHoldEveryPairOfAnAwakeParticle) {
    const solver::DemConfig cfg = config(true);
    solver::DemState s = board_on_bed(cfg);
    for (int k = 0; k < 100; ++k) solver::dem_step(cfg, s);
    const auto& runs = s.active_rows;
    ASSERT_FALSE(runs.empty());
    std::vector<std::uint8_t> stepped(s.particles.size(), 0);
    for (std::size_t r = 0; r < runs.size(); r += 2) {
        ASSERT_LT(runs[r], runs[r + 1]);
        if (r > 0) {
            ASSERT_LT(runs[r - 1], runs[r]);  // ascending, apart
        }
        for (std::uint32_t i = runs[r]; i < runs[r + 1]; ++i) stepped[i] = 1;
    }
    long pairs_with_awake = 0;
    for (std::uint32_t i = 0; i < s.particles.size(); ++i) {
        if (s.awake[i] != solver::kAsleep) {
            EXPECT_TRUE(stepped[i]) << "awake particle " << i;
        }
        for (std::uint32_t k = s.neighbors.row_start[i]; k < s.neighbors.row_start[i + 1]; ++k)
            if (s.awake[s.neighbors.neighbor[k]] != solver::kAsleep) {
                ++pairs_with_awake;
                EXPECT_TRUE(stepped[i]) << "row " << i << " lists awake " << s.neighbors.neighbor[k];
            }
    }
    EXPECT_GT(pairs_with_awake, 100);
}

}  // namespace
}  // namespace snowdem
