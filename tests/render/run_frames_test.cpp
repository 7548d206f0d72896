// A real (tiny) run of the solver with a FrameWriter as its observer: one
// frame at t = 0 and one every frame interval after, each a PNG on disk.
#include "render/frame_writer.h"
#include "solver/board_run.h"
#include "solver/snow_bed.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

namespace snowdem::render {
namespace {

TEST(RunFrames, FrameListMatchesDurationOverInterval) {
    solver::Study study = solver::paper_study();
    study.boards = {study.boards.back()};  // R5
    study.snow.particle_diameter_m = 0.03;
    study.snow.normal_stiffness_N_m = 1e4;
    study.bed.length_m = 1.6;
    study.bed.width_m = 0.5;
    study.bed.layers = 1;
    study.bed.settle_max_time_s = 0.05;
    study.run.start_from_uphill_m = 0.8;
    study.run.duration_s = 0.1;
    const solver::SnowBed bed = solver::build_bed(study.snow, study.bed, study.bed.seed);

    const auto dir = std::filesystem::path(SNOWDEM_RENDER_TEST_OUT) / "tiny_run";
    std::filesystem::remove_all(dir);
    FrameWriterSettings settings;
    settings.renderer.width = 640, settings.renderer.height = 360;
    FrameWriter writer(dir, settings);
    solver::Observer observer;
    observer.frame_interval_s = 0.05;
    observer.on_frame = [&](const solver::FrameView& v) { writer(v); };
    const solver::RunRecord record = solver::run_board(study, study.boards[0], bed, 0, observer);
    writer.finish();
    ASSERT_FALSE(record.summary.left_slope);

    const auto frames = writer.frames();
    const int expected = int(std::floor(study.run.duration_s / observer.frame_interval_s + 1e-9)) + 1;  // t = 0 too
    ASSERT_EQ(int(frames.size()), expected);
    const double dt = record.samples.size() > 1 ? record.samples[1].t_s - record.samples[0].t_s : 1e-3;
    for (int n = 0; n < expected; ++n) {
        EXPECT_EQ(frames[n].index, n);
        EXPECT_NEAR(frames[n].t_s, n * observer.frame_interval_s, dt);
        EXPECT_TRUE(std::filesystem::exists(frames[n].path)) << frames[n].path;
    }
}

}  // namespace
}  // namespace snowdem::render
