// The rider at height in a run: on a level rigid floor the leaning rider
// holds 40 deg where the point-mass rider's edging torque cartwheels the
// board; off, its settings change no bit; and its bits do not depend on the
// threads.
#include "solver/board_run.h"
#include "tests/solver/test_beds.h"

#include <gtest/gtest.h>

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace snowdem {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

// The leaning rider holding 40 deg on a level floor of fixed spheres, at
// rest, the edge ramped in over 0.6 s, no open-loop torque. The rate gain is
// near critical for the roll about the edge, which carries board and rider
// (m (w/2)^2 = 1.4 kg m^2: 2 sqrt(k_p 1.4) = 75 N m s/rad); the default 10 is
// the board's own (0.02 kg m^2), and with it the edge chatters off the floor.
solver::Study leaning_on_floor(const solver::SnowBed& bed) {
    solver::Study s;
    s.bed = bed.bed;
    s.run.duration_s = 1.2;
    s.run.torques.clear();
    s.run.initial_speed_m_s = 0;
    s.run.start_from_uphill_m = 1.0;
    s.run.rider.at_height = true;
    s.run.edge_control.enabled = true;
    s.run.edge_control.target_edge_angle_deg = 40;
    s.run.edge_control.ramp_s = 0.6;
    s.run.edge_control.damping_Nm_s_per_rad = 50;
    return s;
}

solver::SnowBed level_floor() {
    solver::SnowBed bed = test::floor_bed(2.0, 0.8);
    bed.bed.slope_angle_rad = 0;
    return bed;
}

struct EdgeHeld {
    double mean_deg = 0, min_deg = 1e9, max_deg = -1e9, largest_deg = 0;  // largest: over the whole run
};

EdgeHeld edge_after(const solver::RunRecord& r, double t0_s) {
    EdgeHeld h;
    int n = 0;
    for (const auto& s : r.samples) {
        const double deg = s.edge_angle_rad / kDeg;
        h.largest_deg = std::max(h.largest_deg, std::abs(deg));
        if (s.t_s < t0_s) continue;
        h.mean_deg += deg, ++n;
        h.min_deg = std::min(h.min_deg, deg), h.max_deg = std::max(h.max_deg, deg);
    }
    h.mean_deg /= n;
    return h;
}

// On a level floor of fixed spheres the point-mass rider's edging torque of -100 N m (past
// the weight's restoring moment m g w/2 = 93 N m) cartwheels the board past
// 80 deg; the leaning rider holds 40 deg once the ramp is over: every sample
// within 1.5 deg (the residual rocking on the floor's spheres) and never past 45.
TEST(RiderRun, LeaningRiderHoldsFortyDegreesWhereThePointMassCartwheels) {
    const solver::SnowBed bed = level_floor();
    solver::Study point = leaning_on_floor(bed);
    const solver::Study leaning = point;
    point.run.rider.at_height = false;
    point.run.edge_control.enabled = false;
    point.run.torques = {{0.0, 1e9, Eigen::Vector3d(-100, 0, 0)}};
    const EdgeHeld cartwheel = edge_after(solver::run_board(point, point.boards[0], bed, 0), 0.8);
    const solver::RunRecord lean_run = solver::run_board(leaning, leaning.boards[0], bed, 0);
    const EdgeHeld held = edge_after(lean_run, 0.8);
    for (const auto& s : lean_run.samples)
        if (s.t_s >= 0.8) ASSERT_GT(s.contacts, 0) << s.t_s;  // on the floor throughout the hold
    std::printf("point mass at -100 N m: largest edge %.1f deg; leaning rider: %.2f deg (%.2f to %.2f), largest %.1f\n",
                cartwheel.largest_deg, held.mean_deg, held.min_deg, held.max_deg, held.largest_deg);
    EXPECT_GT(cartwheel.largest_deg, 80);
    EXPECT_GT(held.min_deg, 38.5);
    EXPECT_LT(held.max_deg, 41.5);
    EXPECT_LT(held.largest_deg, 45);
}

// With the rider at height off, its other settings change no bit.
TEST(RiderRun, OffItsSettingsChangeNoBit) {
    const solver::SnowBed bed = test::loose_layer_bed(1.7, 0.45);
    solver::Study study;
    study.snow = bed.snow;
    study.bed = bed.bed;
    study.run.duration_s = 0.02;
    study.run.start_from_uphill_m = 0.8;
    const solver::RunRecord base = solver::run_board(study, study.boards[0], bed, 0);
    study.run.rider = {false, 0.5};
    const solver::RunRecord other = solver::run_board(study, study.boards[0], bed, 0);
    ASSERT_EQ(base.samples.size(), other.samples.size());
    for (std::size_t k = 0; k < base.samples.size(); ++k) {
        ASSERT_EQ(base.samples[k].position_m, other.samples[k].position_m) << k;
        ASSERT_EQ(base.samples[k].attitude.coeffs(), other.samples[k].attitude.coeffs()) << k;
        ASSERT_EQ(other.samples[k].rider_position_m, Eigen::Vector3d::Zero()) << k;
    }
}

// The leaning rider on a flexible board gives the same bits on one thread
// and on two (the leg and the beam are stepped by one thread).
TEST(RiderRun, ThreadCountChangesNoBit) {
    const solver::SnowBed bed = test::loose_layer_bed(1.7, 0.45);
    solver::Study study;
    study.bed = bed.bed;
    study.run.duration_s = 0.03;
    study.run.rider.at_height = true;
    study.run.edge_control.enabled = true;
    study.run.start_from_uphill_m = 0.8;
    solver::BoardDesign board;
    board.flex.flexible = true;
    const int before = omp_get_max_threads();
    omp_set_num_threads(1);
    const solver::RunRecord one = solver::run_board(study, board, bed, 0);
    omp_set_num_threads(2);
    const solver::RunRecord two = solver::run_board(study, board, bed, 0);
    omp_set_num_threads(before);
    ASSERT_EQ(one.samples.size(), two.samples.size());
    EXPECT_NE(one.samples.back().rider_lean_rad, 0.0);
    for (std::size_t k = 0; k < one.samples.size(); ++k) {
        ASSERT_EQ(one.samples[k].position_m, two.samples[k].position_m) << k;
        ASSERT_EQ(one.samples[k].rider_position_m, two.samples[k].rider_position_m) << k;
        ASSERT_EQ(one.samples[k].bend_m, two.samples[k].bend_m) << k;
    }
}

}  // namespace
}  // namespace snowdem
