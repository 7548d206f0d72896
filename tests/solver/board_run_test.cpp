#include "solver/board_run.h"
#include "solver/errors.h"
#include "solver/time_step.h"
#include "tests/solver/board_scene.h"
#include "tests/solver/test_beds.h"

#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>
#include <numbers>

namespace snowdem {
namespace {

using test::floor_bed;
using test::loose_layer_bed;

constexpr double kDeg = std::numbers::pi / 180;

solver::Study sliding_study(double duration_s) {
    solver::Study s;
    s.bed.length_m = 2.0;
    s.bed.width_m = 0.4;
    s.run.duration_s = duration_s;
    s.run.torques.clear();
    s.run.start_from_uphill_m = 0.9;
    return s;
}

// Least-squares slope of v_x(t) over [t0, t1] in the slope frame.
double acceleration(const solver::RunRecord& r, double theta, double t0, double t1) {
    double st = 0, sv = 0, stt = 0, stv = 0;
    int n = 0;
    for (const auto& s : r.samples) {
        if (s.t_s < t0 || s.t_s > t1) continue;
        const Eigen::Vector3d v = Eigen::AngleAxisd(-theta, Eigen::Vector3d::UnitY()) * s.velocity_m_s;
        st += s.t_s, sv += v.x(), stt += s.t_s * s.t_s, stv += s.t_s * v.x();
        ++n;
    }
    return (n * stv - st * sv) / (n * stt - st * st);
}

TEST(BoardRun, BoardSlidesDownTheInclineAtGSinMinusMuCos) {
    // a = g (sin theta - mu cos theta): 0.7386 m/s^2 at 10 deg, mu_pb = 0.1
    const solver::Study study = sliding_study(0.3);
    const solver::SnowBed bed = floor_bed(2.0, 0.4);
    const double theta = bed.bed.slope_angle_rad;
    const double expected = 9.81 * (std::sin(theta) - study.snow.friction_board * std::cos(theta));
    for (double dt_fraction : {20.0, 40.0}) {
        solver::Study s = study;
        s.run.dt_s = solver::shortest_contact_time(s.snow) / dt_fraction;
        const solver::RunRecord r = solver::run_board(s, s.boards[0], bed, 0);
        EXPECT_NEAR(acceleration(r, theta, 0.1, 0.3), expected, 0.02 * expected) << "dt = t_c/" << dt_fraction;
        EXPECT_NEAR(r.samples.back().position_m.y(), 0, 1e-6);  // no sideways drift
        EXPECT_GT(r.samples.back().contacts, 100);
    }
}

TEST(BoardRun, StudysComparedPairsDoNotStopOneBoardsRun) {
    // compare.pairs names the study's other boards, which one board's run does not carry
    solver::Study study = sliding_study(0.01);
    study.boards = {solver::BoardDesign{}, solver::BoardDesign{}};
    study.boards[0].name = "R15", study.boards[0].sidecut_radius_m = 15;
    study.boards[1].name = "R10", study.boards[1].sidecut_radius_m = 10;
    study.compare.pairs = {{"R10", "R15"}};
    ASSERT_EQ(solver::check(study), "");
    const solver::SnowBed bed = floor_bed(2.0, 0.4);
    for (const solver::BoardDesign& b : study.boards)
        EXPECT_NO_THROW(solver::run_board(study, b, bed, 0)) << b.name;
}

// The pressure profile sums to the snow's normal reaction: sliding on the
// level floor the board has no normal acceleration, so over the summary's
// window its base carries M g cos(theta) (the samples' bounce averages out
// to well within 1 %), the edges nothing, centred within the friction's
// shift of the centre of pressure (mu t / 2 = 0.5 mm) and the bins' spread.
TEST(BoardRun, PressureProfileCarriesTheBoardsWeightOnItsBase) {
    solver::Study study = sliding_study(0.6);
    const solver::SnowBed bed = floor_bed(2.0, 0.4);
    const solver::BoardDesign& board = study.boards[0];
    const solver::RunRecord r = solver::run_board(study, board, bed, 0);
    const solver::PressureProfile& p = r.pressure;
    ASSERT_EQ(p.x_m.size(), static_cast<std::size_t>(solver::kProfileBins));
    EXPECT_NEAR(p.samples, 201, 1);  // 0.4 s to 0.6 s at 1 ms, and the last step's
    const double bin_m = board.length_m / solver::kProfileBins;
    double base_N = 0, edge_N = 0, moment_Nm = 0;
    for (std::size_t k = 0; k < p.x_m.size(); ++k) {
        base_N += p.base_N_m[k] * bin_m;
        edge_N += p.edge_N_m[k] * bin_m;
        moment_Nm += p.x_m[k] * p.base_N_m[k] * bin_m;
    }
    const double weight_N = (board.board_mass_kg + board.rider_mass_kg) * 9.81 * std::cos(bed.bed.slope_angle_rad);
    EXPECT_NEAR(base_N, weight_N, 0.01 * weight_N);
    EXPECT_EQ(edge_N, 0.0);
    EXPECT_NEAR(moment_Nm / base_N, 0.0, 0.005);
}

TEST(BoardRun, RerunIsBitIdentical) {
    const solver::Study study = sliding_study(0.05);
    const solver::SnowBed bed = floor_bed(2.0, 0.4);
    const auto a = solver::run_board(study, study.boards[0], bed, 0);
    const auto b = solver::run_board(study, study.boards[0], bed, 0);
    ASSERT_EQ(a.samples.size(), b.samples.size());
    for (std::size_t k = 0; k < a.samples.size(); ++k) {
        EXPECT_EQ(a.samples[k].position_m, b.samples[k].position_m);
        EXPECT_EQ(a.samples[k].snow_force_N, b.samples[k].snow_force_N);
    }
}

// A run's bits do not depend on its threads (kRunForceBlocks): on one thread,
// on two, on three, and on one that gets a second part way (as the last run
// of a study does when the other workers end) it gives the same record, with
// full stepping and with the active region (whose splits of the predict and
// of a partial rebuild's search follow the awake snow).
TEST(BoardRun, ThreadCountChangesNoBit) {
    solver::Study study = sliding_study(0.03);
    study.bed.width_m = 0.6;
    study.run.start_from_uphill_m = 1.0;
    const solver::SnowBed bed = loose_layer_bed(2.0, 0.6);
    ASSERT_GT(bed.particles.count(solver::kMobile), 2000u);
    ASSERT_GE(bed.particles.size(), 4096u);  // stepped in blocks
    const int before = omp_get_max_threads();
    const auto run_on = [&](int threads, const solver::Observer& observer = {}) {
        omp_set_num_threads(threads);
        return solver::run_board(study, study.boards[0], bed, 0, observer);
    };
    for (const bool active : {false, true}) {
        study.run.active_region = active;
        const solver::RunRecord one = run_on(1), two = run_on(2), three = run_on(3);
        int asked = 0, threads_at_end = 0;
        solver::Observer more;
        more.threads = [&] {
            threads_at_end = omp_get_max_threads();
            return ++asked > 60 ? 2 : 0;
        };
        const solver::RunRecord switched = run_on(1, more);
        const int after = omp_get_max_threads();
        omp_set_num_threads(before);
        EXPECT_EQ(after, 1) << "active " << active;  // the caller's count again
        EXPECT_GT(asked, 100);
        EXPECT_EQ(threads_at_end, 2);
        EXPECT_GT(one.samples.back().contacts, 100);  // the board is on the loose layer
        for (const solver::RunRecord* r : {&two, &three, &switched}) {
            ASSERT_EQ(r->samples.size(), one.samples.size());
            for (std::size_t k = 0; k < one.samples.size(); ++k) {
                ASSERT_EQ(r->samples[k].position_m, one.samples[k].position_m) << "active " << active << ", sample " << k;
                ASSERT_EQ(r->samples[k].snow_force_N, one.samples[k].snow_force_N) << "active " << active << ", sample " << k;
            }
        }
    }
}

TEST(BoardRun, BoardThatLeavesTheBedEndsItsRun) {
    solver::Study study = sliding_study(2.0);
    study.run.start_from_uphill_m = 1.7;
    const solver::SnowBed bed = floor_bed(2.0, 0.4);
    const auto r = solver::run_board(study, study.boards[0], bed, 0);
    EXPECT_TRUE(r.summary.left_slope);
    EXPECT_GT(r.summary.left_slope_t_s, 0.2);
    EXPECT_LT(r.summary.left_slope_t_s, 0.4);  // 0.3 m at ~1.1 m/s
    EXPECT_LT(r.samples.back().t_s, 0.5);
}

// run.active_region_wake_speed_m_s reaches the solver: with a lower wake
// speed, more of the snow the board disturbs stays awake (moves at all).
TEST(BoardRun, LowerWakeSpeedKeepsMoreSnowAwake) {
    const solver::SnowBed& bed = test::board_scene_bed();
    solver::Study study = test::small_board_on_scene_bed(0.03);
    const auto moving_at_end = [&](double wake_m_s) {
        study.run.active_region_wake_speed_m_s = wake_m_s;
        long moving = 0;
        solver::Observer watch;
        watch.frame_interval_s = study.run.duration_s;
        watch.on_frame = [&](const solver::FrameView& f) {
            moving = 0;
            const solver::Particles& p = *f.particles;
            for (std::size_t i = 0; i < p.size(); ++i)
                moving += p.flag[i] == solver::kMobile &&
                          (p.velocity_m_s[3 * i] != 0 || p.velocity_m_s[3 * i + 1] != 0 || p.velocity_m_s[3 * i + 2] != 0);
        };
        solver::run_board(study, study.boards[0], bed, 0, watch);
        return moving;
    };
    const long fast = moving_at_end(0.02), slow = moving_at_end(1e-4);
    const long mobile = static_cast<long>(bed.particles.count(solver::kMobile));
    EXPECT_GT(fast, 20);
    EXPECT_LT(fast, mobile);
    EXPECT_GT(slow, fast + fast / 10);
}

// run.active_region_start_margin_m holds while t < run.active_region_start_s
// and only then: a start that outlasts the run is that margin throughout, a
// start of 0 s is no start margin, and the margin matters on this bed.
TEST(BoardRun, StartMarginHoldsForItsTimeOnly) {
    const solver::SnowBed& bed = test::board_scene_bed();
    solver::Study study = test::small_board_on_scene_bed(0.02);
    const auto run = [&](double margin_m, double start_margin_m, double start_s) {
        study.run.active_region_margin_m = margin_m;
        study.run.active_region_start_margin_m = start_margin_m;
        study.run.active_region_start_s = start_s;
        return solver::run_board(study, study.boards[0], bed, 0);
    };
    const auto same = [](const solver::RunRecord& a, const solver::RunRecord& b) {
        if (a.samples.size() != b.samples.size()) return false;
        for (std::size_t k = 0; k < a.samples.size(); ++k)
            if (a.samples[k].position_m != b.samples[k].position_m ||
                a.samples[k].snow_force_N != b.samples[k].snow_force_N)
                return false;
        return true;
    };
    const solver::RunRecord narrow = run(0.02, 0.02, 0.0), wide = run(0.08, 0.08, 0.0);
    ASSERT_FALSE(same(narrow, wide));  // the margin matters here
    EXPECT_TRUE(same(run(0.02, 0.08, 0.0), narrow));  // no start: the start margin is not used
    EXPECT_TRUE(same(run(0.02, 0.08, 1.0), wide));    // a start longer than the run
    const solver::RunRecord started = run(0.02, 0.08, 0.01);  // half the run
    EXPECT_FALSE(same(started, narrow));
    EXPECT_FALSE(same(started, wide));
}

TEST(BoardRun, TimeStepAboveATenthOfTheContactTimeIsRefused) {
    solver::Study study = sliding_study(0.01);
    const double t_c = solver::shortest_contact_time(study.snow);
    EXPECT_NEAR(solver::choose_time_step(study.snow, study.boards[0], study.run), t_c / 20, 1e-15);
    study.run.dt_s = t_c / 9;
    EXPECT_THROW(solver::choose_time_step(study.snow, study.boards[0], study.run), solver::InvalidScenario);
    EXPECT_THROW(solver::run_board(study, study.boards[0], floor_bed(2.0, 0.4), 0), solver::InvalidScenario);
}

TEST(BoardRun, DivergenceStopsWithAnErrorNamingStepAndTime) {
    solver::Study study = sliding_study(0.05);
    study.run.speed_limit_m_s = 0.5;  // the board starts at 1 m/s
    try {
        solver::run_board(study, study.boards[0], floor_bed(2.0, 0.4), 0);
        FAIL() << "no NumericalFailure";
    } catch (const solver::NumericalFailure& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("step 1"), std::string::npos) << what;
        EXPECT_NE(what.find("t = "), std::string::npos) << what;
        EXPECT_NE(what.find("board"), std::string::npos) << what;
    }
}

TEST(BoardRun, EdgingTorqueTipsTheBoardOnlyBeyondTheWeightsRestoringTorque) {
    // On a hard floor the board pivots about its edge only when |tau_x| exceeds
    // the weight's moment m g cos(theta) w/2 = 92 N m: -30 N m leaves it flat,
    // -150 N m tips it with the +y edge going down (roll < 0).
    const solver::SnowBed floor = floor_bed(2.0, 0.4);
    solver::Study study = sliding_study(0.05);
    study.run.torques = {{0, 1, Eigen::Vector3d(-30, 0, 0)}};
    const auto flat = solver::run_board(study, study.boards[0], floor, 0);
    EXPECT_LT(std::abs(flat.samples.back().edge_angle_rad), 0.05 * kDeg);
    study.run.torques = {{0, 1, Eigen::Vector3d(-150, 0, 0)}};
    const auto tipped = solver::run_board(study, study.boards[0], floor, 0);
    EXPECT_GT(tipped.samples.back().edge_angle_rad, 1.0 * kDeg);
    EXPECT_LT(tipped.samples.back().roll_pitch_yaw_rad.x(), 0);
}

}  // namespace
}  // namespace snowdem
