// A sweep of a run parameter: each board's run takes its own value (as
// one_board_study gives it to run_board), and nothing else changes.
#include "solver/board_run.h"
#include "solver/run_sweep.h"
#include "tests/solver/test_beds.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace snowdem {
namespace {

// Boards a, b, c, ... alike but for the name, the sweep's `values` of `field`.
solver::Study run_sweep(const std::string& field, const std::vector<double>& values) {
    solver::Study s;
    s.boards.clear();
    for (std::size_t k = 0; k < values.size(); ++k) {
        solver::BoardDesign b;
        b.name = std::string(1, static_cast<char>('a' + k));
        s.boards.push_back(b);
    }
    s.sweep.field = field;
    s.sweep.values = values;
    return s;
}

TEST(RunSweep, OneBoardStudySetsThatBoardsValueInItsRunAndNothingElse) {
    const solver::Study study = run_sweep("run.initial_speed_m_s", {0.5, 2.0, 3.0});
    const solver::RunParams base = study.run;
    for (std::size_t k = 0; k < study.boards.size(); ++k) {
        const solver::Study one = solver::one_board_study(study, study.boards[k]);
        EXPECT_EQ(one.run.initial_speed_m_s, study.sweep.values[k]) << study.boards[k].name;
        ASSERT_EQ(one.boards.size(), 1u);
        EXPECT_EQ(one.boards[0].name, study.boards[k].name);
        EXPECT_TRUE(one.sweep.field.empty());  // the values name the other boards
        EXPECT_EQ(one.run.duration_s, base.duration_s);
        EXPECT_EQ(one.run.dt_s, base.dt_s);
        EXPECT_EQ(one.run.start_from_uphill_m, base.start_from_uphill_m);
        EXPECT_EQ(one.run.edge_control.target_edge_angle_deg, base.edge_control.target_edge_angle_deg);
    }
    EXPECT_EQ(study.run.initial_speed_m_s, solver::RunParams{}.initial_speed_m_s);  // the study is left as it was
}

TEST(RunSweep, AnEdgeAngleSweepSetsTheControllersTarget) {
    solver::Study study = run_sweep("run.edge_control.target_edge_angle_deg", {20.0, 40.0});
    study.run.edge_control.enabled = true;
    const solver::Study second = solver::one_board_study(study, study.boards[1]);
    EXPECT_EQ(second.run.edge_control.target_edge_angle_deg, 40.0);
    EXPECT_TRUE(second.run.edge_control.enabled);
    EXPECT_EQ(second.run.initial_speed_m_s, study.run.initial_speed_m_s);
    EXPECT_EQ(solver::one_board_study(study, study.boards[0]).run.edge_control.target_edge_angle_deg, 20.0);
}

TEST(RunSweep, ABoardSweepOrABoardOutsideTheStudyKeepsTheStudysRun) {
    solver::Study boards = run_sweep("sidecut_radius_m", {10.0, 15.0});
    boards.boards[0].sidecut_radius_m = 10, boards.boards[1].sidecut_radius_m = 15;
    for (const auto& b : boards.boards)
        EXPECT_EQ(solver::one_board_study(boards, b).run.initial_speed_m_s, boards.run.initial_speed_m_s) << b.name;
    const solver::Study runs = run_sweep("run.initial_speed_m_s", {0.5, 2.0});
    solver::BoardDesign stranger;
    stranger.name = "z";
    EXPECT_EQ(solver::one_board_study(runs, stranger).run.initial_speed_m_s, runs.run.initial_speed_m_s);
}

TEST(RunSweep, AnAxisNamesARunParametersUnit) {
    EXPECT_EQ(solver::sweep_axis_label({"run.initial_speed_m_s", {1, 2}, false}), "run.initial_speed_m_s (m/s)");
    EXPECT_EQ(solver::sweep_axis_label({"run.edge_control.target_edge_angle_deg", {1, 2}, false}),
              "run.edge_control.target_edge_angle_deg (deg)");
    EXPECT_EQ(solver::sweep_axis_label({"sidecut_radius_m", {5, 10}, false}), "sidecut_radius_m");
}

// run_board of the whole study, as `snowdem run` and run_study call it: the
// board slides on the rough floor, no torques.
solver::Study sliding(solver::Study s) {
    s.bed.length_m = 2.0;
    s.bed.width_m = 0.4;
    s.run.torques.clear();
    s.run.start_from_uphill_m = 0.9;
    s.run.duration_s = 0.004;
    return s;
}

TEST(RunSweep, EachBoardsRunStartsAtItsSweptSpeed) {
    const solver::Study study = sliding(run_sweep("run.initial_speed_m_s", {0.5, 2.0}));
    const solver::SnowBed bed = test::floor_bed(2.0, 0.4);
    std::vector<double> travelled_m;
    for (std::size_t k = 0; k < study.boards.size(); ++k) {
        const solver::RunRecord r = solver::run_board(study, study.boards[k], bed, 0);
        ASSERT_GE(r.samples.size(), 2u);
        // the first sample is the state before the first step: exactly the value (the slope's rotation aside)
        EXPECT_NEAR(r.samples.front().velocity_m_s.norm(), study.sweep.values[k], 1e-12) << study.boards[k].name;
        travelled_m.push_back((r.samples.back().position_m - r.samples.front().position_m).norm());
    }
    // 4 ms at 0.5 and 2 m/s: 2 and 8 mm; the net pull down the slope adds 6 um, the drop onto the floor 0.1 mm at most
    EXPECT_NEAR(travelled_m[0], 0.5 * 0.004, 0.2 * 0.5 * 0.004);
    EXPECT_NEAR(travelled_m[1], 2.0 * 0.004, 0.2 * 2.0 * 0.004);
}

TEST(RunSweep, EachBoardsRunEndsAtItsSweptDuration) {
    const solver::Study study = sliding(run_sweep("run.duration_s", {0.002, 0.005}));
    const solver::SnowBed bed = test::floor_bed(2.0, 0.4);
    for (std::size_t k = 0; k < study.boards.size(); ++k) {
        const solver::RunRecord r = solver::run_board(study, study.boards[k], bed, 0);
        const double dt_s = solver::choose_time_step(bed.snow, study.boards[k], study.run);
        EXPECT_NEAR(r.samples.back().t_s, study.sweep.values[k], dt_s) << study.boards[k].name;
    }
}

}  // namespace
}  // namespace snowdem
