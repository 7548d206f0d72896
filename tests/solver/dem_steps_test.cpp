// dem_steps() leaves each step's particle kick to the next step's predict:
// it must move everything exactly as the same number of dem_step() calls,
// with and without sleeping snow, with the settling's background damping,
// and when a stop condition ends it early.
#include "tests/solver/board_scene.h"

#include "solver/dem_world.h"

#include <gtest/gtest.h>

namespace snowdem {
namespace {

void expect_same_state(const solver::DemState& a, const solver::DemState& b) {
    EXPECT_EQ(a.step, b.step);
    EXPECT_EQ(a.t_s, b.t_s);
    EXPECT_EQ(a.particles.position_m, b.particles.position_m);
    EXPECT_EQ(a.particles.velocity_m_s, b.particles.velocity_m_s);
    EXPECT_EQ(a.particles.angular_velocity_rad_s, b.particles.angular_velocity_rad_s);
    EXPECT_EQ(a.particles.force_N, b.particles.force_N);
    EXPECT_EQ(a.awake, b.awake);
    EXPECT_EQ(a.neighbors.builds, b.neighbors.builds);
    EXPECT_EQ(a.board->state.position_m, b.board->state.position_m);
    EXPECT_EQ(a.board->state.angular_momentum, b.board->state.angular_momentum);
    EXPECT_EQ(a.board->snow_force_N, b.board->snow_force_N);
}

// 400 steps one at a time against chunks of 37 (chunks that straddle the
// active region's updates every 10 steps and the list's rebuilds).
void check_chunks_equal_single_steps(const solver::DemConfig& cfg) {
    ASSERT_LT(test::board_scene_bed().particles.size(), 4096u);  // one thread: one summation order
    solver::DemState single = test::board_on_bed(cfg), fused = test::board_on_bed(cfg);
    for (int k = 0; k < 400; ++k) solver::dem_step(cfg, single);
    long done = 0;
    while (done < 400) done += solver::dem_steps(cfg, fused, std::min(37L, 400 - done));
    EXPECT_GT(single.neighbors.builds, 3);  // the scene rebuilds its list
    EXPECT_GT(single.board->contacts, 10);  // and the board carves
    expect_same_state(single, fused);
}

TEST(DemSteps, FusedKicksGiveTheSingleStepsBitForBit) { check_chunks_equal_single_steps(test::board_scene_config()); }

TEST(DemSteps, FusedKicksGiveTheSingleStepsWithSleepingSnow) {
    check_chunks_equal_single_steps(test::board_scene_sleeping_config());
}

TEST(DemSteps, FusedKicksGiveTheSingleStepsWithBackgroundDamping) {
    check_chunks_equal_single_steps(test::board_scene_damped_config());
}

TEST(DemSteps, AStopConditionEndsThemAtTheStepItHoldsWithTheKickDone) {
    const solver::DemConfig cfg = test::board_scene_config();
    solver::DemState single = test::board_on_bed(cfg), fused = test::board_on_bed(cfg);
    const double x_stop = single.board->state.position_m.x() + 0.05;  // about 50 ms down the slope
    const auto passed = [&](const solver::DemState& s) { return s.board->state.position_m.x() > x_stop; };
    long single_steps = 0;
    while (!passed(single)) {
        solver::dem_step(cfg, single);
        ++single_steps;
        ASSERT_LT(single_steps, 100000);
    }
    const long fused_steps = solver::dem_steps(cfg, fused, 100000, passed);
    EXPECT_GT(single_steps, 100);
    EXPECT_EQ(fused_steps, single_steps);
    expect_same_state(single, fused);
}

}  // namespace
}  // namespace snowdem
