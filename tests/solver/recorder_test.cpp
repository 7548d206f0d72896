#include "solver/recorder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace snowdem {
namespace {

using Eigen::Vector3d;

solver::BoardBody body_with(const Vector3d& velocity, double yaw_rad) {
    solver::BoardBody b{solver::BoardShape(solver::BoardDesign{}), {63.3, Vector3d(0.02, 0.62, 0.65)}, {}, {}, {}, {}, 0, {}, {}, {}};
    b.state.velocity_m_s = velocity;
    b.state.attitude = Eigen::AngleAxisd(yaw_rad, Vector3d::UnitZ());
    return b;
}

TEST(Recorder, AttackAngleIsPositiveWhenTheNosePointsFurtherIntoTheTurn) {
    // travelling straight down the fall line, nose yawed 5 deg to +y
    const auto s = solver::make_sample(body_with(Vector3d(1, 0, 0), 5 * std::numbers::pi / 180), 0, 0.1745);
    EXPECT_NEAR(s.attack_angle_rad, 5 * std::numbers::pi / 180, 1e-12);
    // velocity turned further to +y than the nose: negative
    const auto t = solver::make_sample(body_with(Vector3d(1, 0.2, 0), 5 * std::numbers::pi / 180), 0, 0.1745);
    EXPECT_LT(t.attack_angle_rad, 0);
}

TEST(Recorder, SlopeFrameMapsToGlobalByTheSlopeAngle) {
    const double theta = 10 * std::numbers::pi / 180;
    auto b = body_with(Vector3d(1, 0, 0), 0);
    b.state.position_m = Vector3d(1, 0, 0);
    b.snow_force_N = Vector3d(0, 0, 600);
    const auto s = solver::make_sample(b, 0, theta);
    // down the fall line: X grows, Z drops by sin(theta)
    EXPECT_NEAR(s.position_m.x(), std::cos(theta), 1e-12);
    EXPECT_NEAR(s.position_m.z(), -std::sin(theta), 1e-12);
    EXPECT_NEAR(s.velocity_m_s.z(), -std::sin(theta), 1e-12);
    // the slope's normal force has a +X component in the global frame
    EXPECT_NEAR(s.snow_force_N.x(), 600 * std::sin(theta), 1e-9);
    EXPECT_NEAR(s.snow_force_board_N.z(), 600, 1e-9);
    // the board lies parallel to the slope: rotated +theta about global y
    EXPECT_NEAR(Eigen::AngleAxisd(s.attitude).angle(), theta, 1e-12);
}

TEST(Recorder, AveragesBinByWindow) {
    std::vector<solver::Sample> samples;
    for (int k = 0; k <= 200; ++k) {
        solver::Sample s;
        s.t_s = k * 1e-3;
        s.snow_force_N = Vector3d(0, k < 100 ? 1.0 : 3.0, 0);
        samples.push_back(s);
    }
    const auto bins = solver::bin_averages(samples, 0.1);
    ASSERT_EQ(bins.size(), 3u);
    EXPECT_EQ(bins[0].samples, 100);
    EXPECT_DOUBLE_EQ(bins[0].snow_force_N.y(), 1.0);
    EXPECT_DOUBLE_EQ(bins[1].snow_force_N.y(), 3.0);
    EXPECT_EQ(bins[2].samples, 1);
}

TEST(Recorder, CircleFitRecoversTheRadius) {
    std::vector<Eigen::Vector2d> pts;
    for (int k = 0; k < 50; ++k) {
        const double a = 0.3 * k / 50.0;
        pts.emplace_back(3.0 + 7.0 * std::sin(a), -2.0 + 7.0 * (1 - std::cos(a)));
    }
    EXPECT_NEAR(solver::fit_circle_radius(pts), 7.0, 1e-9);
    std::vector<Eigen::Vector2d> line = {{0, 0}, {1, 0}, {2, 0}, {3, 0}};
    EXPECT_TRUE(std::isinf(solver::fit_circle_radius(line)));
}

}  // namespace
}  // namespace snowdem
