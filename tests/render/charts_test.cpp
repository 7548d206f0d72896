// Study charts through gnuplot: they exist, decode, and carry real content.
#include "render/charts.h"

#include <gtest/gtest.h>
#include <stb_image.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>

namespace snowdem::render {
namespace {

/// A fake study: four boards curving to +Y by different amounts, 1 ms samples.
std::vector<solver::RunRecord> fake_study() {
    std::vector<solver::RunRecord> runs;
    const char* names[] = {"straight", "R15", "R10", "R5"};
    for (int b = 0; b < 4; ++b) {
        solver::RunRecord r;
        r.board_name = names[b];
        const double k = 0.2 + 0.03 * b;  // lateral m/s^2-ish
        for (int i = 0; i <= 1200; ++i) {
            solver::Sample s;
            s.t_s = i * 1e-3;
            s.position_m = Eigen::Vector3d(1.0 + 1.3 * s.t_s, k * s.t_s * s.t_s, 0.1);
            s.snow_force_N = Eigen::Vector3d(-50, 60 * k * std::sin(3 * s.t_s) + 20, 600);
            s.snow_force_board_N = Eigen::Vector3d(-40, 55 * k * std::sin(3 * s.t_s) + 25, 610);
            s.attack_angle_rad = -0.02 * (b + 1) * std::min(1.0, s.t_s / 0.4);
            r.samples.push_back(s);
        }
        for (int j = 0; j < 12; ++j) {
            solver::AverageBin bin;
            bin.t_start_s = 0.1 * j, bin.t_end_s = 0.1 * (j + 1);
            const auto& s = r.samples[100 * j + 50];
            bin.snow_force_N = s.snow_force_N;
            bin.snow_force_board_N = s.snow_force_board_N;
            bin.attack_angle_rad = s.attack_angle_rad;
            bin.samples = 100;
            r.averages.push_back(bin);
        }
        runs.push_back(std::move(r));
    }
    return runs;
}

TEST(StudyCharts, WritesThreeDecodablePngsWithContent) {
    const auto dir = std::filesystem::path(SNOWDEM_RENDER_TEST_OUT) / "charts";  // kept to look at
    std::filesystem::remove_all(dir);
    const auto paths = write_study_charts(fake_study(), dir);
    ASSERT_EQ(paths.size(), 3u);
    EXPECT_EQ(paths[0].filename(), "trajectory.png");
    EXPECT_EQ(paths[1].filename(), "lateral_force.png");
    EXPECT_EQ(paths[2].filename(), "attack_angle.png");
    for (const auto& p : paths) {
        ASSERT_TRUE(std::filesystem::exists(p)) << p;
        int w = 0, h = 0, c = 0;
        unsigned char* data = stbi_load(p.c_str(), &w, &h, &c, 3);
        ASSERT_NE(data, nullptr) << p;
        EXPECT_EQ(w, 1280);
        EXPECT_EQ(h, 720);
        std::set<int> colours;
        long non_white = 0;
        for (long i = 0; i < long(w) * h; ++i) {
            const int rgb = data[3 * i] << 16 | data[3 * i + 1] << 8 | data[3 * i + 2];
            colours.insert(rgb);
            non_white += rgb != 0xffffff;
        }
        stbi_image_free(data);
        EXPECT_GT(colours.size(), 100u) << p;  // four board colours, anti-aliased text and lines
        EXPECT_GT(non_white, long(w) * h / 50) << p;
    }
}

// runs with a pressure profile add pressure_profile.png, each board's colour on it
TEST(StudyCharts, PressureProfilesAddAFourthChart) {
    const auto dir = std::filesystem::path(SNOWDEM_RENDER_TEST_OUT) / "charts_pressure";
    std::filesystem::remove_all(dir);
    auto runs = fake_study();
    for (std::size_t b = 0; b < runs.size(); ++b) {
        solver::PressureProfile& p = runs[b].pressure;
        for (int k = 0; k < 30; ++k) {
            p.x_m.push_back(-0.75 + (k + 0.5) * 0.05);
            p.base_N_m.push_back(400 + 100 * b * std::cos(p.x_m.back() * 4));
            p.edge_N_m.push_back(50.0 * b);
        }
        p.samples = 200;
    }
    const auto paths = write_study_charts(runs, dir);
    ASSERT_EQ(paths.size(), 4u);
    EXPECT_EQ(paths[3].filename(), "pressure_profile.png");
    int w = 0, h = 0, c = 0;
    unsigned char* data = stbi_load(paths[3].c_str(), &w, &h, &c, 3);
    ASSERT_NE(data, nullptr);
    std::set<int> colours;
    for (long i = 0; i < long(w) * h; ++i) colours.insert(data[3 * i] << 16 | data[3 * i + 1] << 8 | data[3 * i + 2]);
    stbi_image_free(data);
    for (const int board_colour : {0x0072B2, 0xE69F00, 0x009E73, 0xD55E00}) EXPECT_TRUE(colours.count(board_colour)) << std::hex << board_colour;
    // and a run without one is no fourth chart
    EXPECT_EQ(write_study_charts(fake_study(), dir).size(), 3u);
}

TEST(StudyCharts, NothingToPlotIsAnError) {
    EXPECT_THROW(write_study_charts({}, std::filesystem::temp_directory_path() / "snowdem_charts_empty"),
                 std::invalid_argument);
}

/// Pixels of exactly this colour (the points' and the fit's own colours).
long pixels_of(const std::filesystem::path& png, int rgb_wanted) {
    int w = 0, h = 0, c = 0;
    unsigned char* data = stbi_load(png.c_str(), &w, &h, &c, 3);
    if (!data) return -1;
    long n = 0;
    for (long i = 0; i < long(w) * h; ++i) n += (data[3 * i] << 16 | data[3 * i + 1] << 8 | data[3 * i + 2]) == rgb_wanted;
    stbi_image_free(data);
    return n;
}

/// A sweep of the sidecut radius over four values, each metric linear in 1/R.
std::vector<solver::SweepResponse> fake_sweep() {
    std::vector<solver::SweepResponse> out;
    for (const char* key : {"final_lateral_m", "max_lateral_m", "max_abs_force_Y_N", "mean_attack_angle_deg"}) {
        solver::SweepResponse r;
        r.metric = key;
        for (double radius_m : {5.0, 10.0, 15.0, 20.0}) {
            const double mean = 0.3 + 1.0 / radius_m;
            r.points.push_back({radius_m, 1 / radius_m, {mean, 0.01, 4, mean - 0.02, mean + 0.02}});
        }
        r.fit.n = 16, r.fit.intercept = 0.3, r.fit.slope = 1.0, r.fit.slope_ci_low = 0.9, r.fit.slope_ci_high = 1.1;
        out.push_back(std::move(r));
    }
    return out;
}

TEST(StudyCharts, SweepChartShowsEachStepAndTheFit) {
    const auto dir = std::filesystem::path(SNOWDEM_RENDER_TEST_OUT) / "sweep";  // kept to look at
    std::filesystem::remove_all(dir);
    solver::SweepParams sweep;
    sweep.field = "sidecut_radius_m";
    sweep.values = {5, 10, 15, 20};
    sweep.fit_inverse = true;
    const auto png = write_sweep_chart(fake_sweep(), sweep, dir);
    EXPECT_EQ(png.filename(), "sweep.png");
    EXPECT_GT(pixels_of(png, 0x0072B2), 500);  // the points and their bars
    EXPECT_GT(pixels_of(png, 0xD55E00), 300);  // the fitted curves
    // the data beside it: one line a step in each of the three panels
    std::ifstream data(dir / "sweep.dat");
    std::string line;
    int rows = 0;
    while (std::getline(data, line)) rows += !line.empty() && line[0] != '#';
    EXPECT_EQ(rows, 12);
}

TEST(StudyCharts, ARunSweepsChartLabelsItsAxisWithTheFieldAndItsUnit) {
    const auto dir = std::filesystem::path(SNOWDEM_RENDER_TEST_OUT) / "sweep_run";  // kept to look at
    std::filesystem::remove_all(dir);
    solver::SweepParams sweep;
    sweep.field = "run.initial_speed_m_s";
    sweep.values = {5, 10, 15, 20};  // fake_sweep's values: the chart only draws them
    write_sweep_chart(fake_sweep(), sweep, dir);
    std::ifstream script(dir / "sweep.gp");
    const std::string text{std::istreambuf_iterator<char>(script), {}};
    EXPECT_NE(text.find("set xlabel 'run.initial_speed_m_s (m/s)'"), std::string::npos) << text;
}

TEST(StudyCharts, SweepChartWithoutASweepIsAnError) {
    EXPECT_THROW(write_sweep_chart({}, {}, std::filesystem::temp_directory_path() / "snowdem_sweep_empty"),
                 std::invalid_argument);
}

}  // namespace
}  // namespace snowdem::render
