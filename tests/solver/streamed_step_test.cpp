// A streamed step (the predict and the force pass in one sweep,
// FastPaths::streamed_steps) must give the bits of the two passes apart: on a
// tumbling box of snow that rebuilds its list (so some steps must not be
// streamed), on one thread and on two (blocks whose predict runs ahead into
// the next block's rows), and with the settling's damping. It must never be
// taken with a board, and its bound must hold a free particle's real move.
#include "tests/solver/board_scene.h"
#include "tests/solver/test_scenes.h"

#include "solver/dem_world.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace snowdem {
namespace {

// 8192 spheres of 20 mm on a lattice 21 mm apart (more than the parallel
// passes' minimum) over a fixed floor, thrown about at up to 1 m/s a component under
// gravity: contacts, rebuilds every few tens of steps.
solver::DemState tumbling_box(const solver::DemConfig& cfg) {
    const solver::SnowParams s = test::snow();
    solver::DemState st;
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const double r = 0.01, a = 0.021;
    for (int i = 0; i < 24; ++i)
        for (int j = 0; j < 24; ++j) test::add_sphere(st.particles, s, {i * a, j * a, 0}, {0, 0, 0}, r, solver::kFixed);
    for (int k = 1; k <= 13; ++k)
        for (int i = 0; i < 24; ++i)
            for (int j = 0; j < 24; ++j)
                test::add_sphere(st.particles, s, {i * a, j * a, k * a}, {u(rng), u(rng), u(rng)}, r);
    solver::dem_initialize(cfg, st);
    return st;
}

solver::DemConfig box_config() {
    solver::DemConfig cfg = test::config(test::snow());
    cfg.gravity_m_s2 = Eigen::Vector3d(1.7, 0, -9.66);  // a 10 degree slope's
    return cfg;
}

void expect_same_state(const solver::DemState& a, const solver::DemState& b) {
    EXPECT_EQ(a.step, b.step);
    EXPECT_EQ(a.particles.position_m, b.particles.position_m);
    EXPECT_EQ(a.particles.velocity_m_s, b.particles.velocity_m_s);
    EXPECT_EQ(a.particles.angular_velocity_rad_s, b.particles.angular_velocity_rad_s);
    EXPECT_EQ(a.particles.force_N, b.particles.force_N);
    EXPECT_EQ(a.particles.torque_Nm, b.particles.torque_Nm);
    EXPECT_EQ(a.neighbors.builds, b.neighbors.builds);
    EXPECT_EQ(a.neighbors.neighbor, b.neighbors.neighbor);
    EXPECT_EQ(a.neighbors.spring_m, b.neighbors.spring_m);
}

// 400 steps in chunks of 37 (each chunk's last step kicks apart) on `threads` threads.
void check_streamed_equals_apart(solver::DemConfig cfg, int threads) {
    const int before = omp_get_max_threads();
    omp_set_num_threads(threads);
    cfg.fast.streamed_steps = true;
    solver::DemState streamed = tumbling_box(cfg);
    solver::DemConfig apart_cfg = cfg;
    apart_cfg.fast.streamed_steps = false;
    solver::DemState apart = tumbling_box(apart_cfg);
    const long builds0 = apart.neighbors.builds;
    for (long done = 0; done < 400;) done += solver::dem_steps(cfg, streamed, std::min(37L, 400 - done));
    for (long done = 0; done < 400;) done += solver::dem_steps(apart_cfg, apart, std::min(37L, 400 - done));
    omp_set_num_threads(before);
    EXPECT_EQ(apart.streamed_steps, 0);
    EXPECT_GT(apart.neighbors.builds - builds0, 4);  // the box tumbles: its list is rebuilt
    EXPECT_GT(streamed.streamed_steps, 200);         // most steps streamed,
    EXPECT_LT(streamed.streamed_steps, 400);         // those that might rebuild not
    EXPECT_GT(test::pairs_with_spring(streamed.neighbors), 200);  // and the snow collides
    expect_same_state(streamed, apart);
    ::testing::Test::RecordProperty("builds", static_cast<int>(apart.neighbors.builds - builds0));
    ::testing::Test::RecordProperty("streamed_steps", static_cast<int>(streamed.streamed_steps));
}

TEST(StreamedSteps, GiveTheBitsOfThePassesApartOnOneThread) { check_streamed_equals_apart(box_config(), 1); }

TEST(StreamedSteps, GiveTheBitsOfThePassesApartOnTwoThreads) { check_streamed_equals_apart(box_config(), 2); }

TEST(StreamedSteps, GiveTheBitsOfThePassesApartWithBackgroundDamping) {
    solver::DemConfig cfg = box_config();
    cfg.background_damping_per_s = 30;
    check_streamed_equals_apart(cfg, 2);
}

TEST(StreamedSteps, AreNotTakenWithABoard) {
    const solver::DemConfig cfg = test::board_scene_config();
    ASSERT_TRUE(cfg.fast.streamed_steps);
    solver::DemState s = test::board_on_bed(cfg);
    solver::dem_steps(cfg, s, 100);
    EXPECT_EQ(s.streamed_steps, 0);
    EXPECT_EQ(s.work.next_move_bound_m, std::numeric_limits<double>::infinity());
}

// One free sphere under a force: the bound of its next step, made from the
// velocity and both steps' forces, is at least the move the step makes, and
// within the sqrt(3) of its component norms (plus the kick's terms) of it.
TEST(StreamedSteps, BoundTheNextMoveOfAFreeParticle) {
    const solver::SnowParams snow = test::snow();
    solver::DemConfig cfg = test::config(snow);
    cfg.gravity_m_s2 = Eigen::Vector3d(3, -2, -9.81);
    solver::DemState s;
    test::add_sphere(s.particles, snow, {0, 0, 0}, {0.4, 0.3, -0.2}, 0.01);
    solver::dem_initialize(cfg, s);
    for (int k = 0; k < 30; ++k) {
        solver::dem_step(cfg, s);
        ASSERT_TRUE(std::isfinite(s.work.next_move_bound_m));
        const Eigen::Vector3d before = test::position(s.particles, 0);
        const double bound = s.work.next_move_bound_m;
        solver::dem_step(cfg, s);
        const double moved = (test::position(s.particles, 0) - before).norm();
        EXPECT_GE(bound, moved);
        EXPECT_LT(bound, 2.0 * std::sqrt(3.0) * moved);
    }
}

}  // namespace
}  // namespace snowdem
