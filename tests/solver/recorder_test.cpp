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

// Points along an arc of signed radius r (m, + turning toward +y) from the
// origin, heading +x, over the arc length length_m.
std::vector<solver::PathPoint> arc(double r_m, double length_m, double speed_m_s = 1.3) {
    std::vector<solver::PathPoint> path;
    for (int k = 0; k <= 80; ++k) {
        const double s = length_m * k / 80.0, a = s / r_m;
        path.push_back({Eigen::Vector2d(r_m * std::sin(a), r_m * (1 - std::cos(a))),
                        speed_m_s * Eigen::Vector2d(std::cos(a), std::sin(a))});
    }
    return path;
}

TEST(Recorder, PathCurvatureRecoversASignedTurnRadius) {
    // arc length is summed over chords: relative error (ds / r)^2 / 24, 2e-7 here
    EXPECT_NEAR(solver::turn_radius_from_curvature(solver::mean_path_curvature(arc(7.0, 1.2))), 7.0, 1e-5);
    EXPECT_NEAR(solver::turn_radius_from_curvature(solver::mean_path_curvature(arc(-12.0, 1.2))), -12.0, 1e-5);
}

TEST(Recorder, AStraightOrTooShortPathHasAnInfiniteTurnRadius) {
    std::vector<solver::PathPoint> line;
    for (int k = 0; k < 10; ++k) line.push_back({Eigen::Vector2d(0.1 * k, 0.05 * k), Eigen::Vector2d(1.0, 0.5)});
    EXPECT_TRUE(std::isinf(solver::turn_radius_from_curvature(solver::mean_path_curvature(line))));
    line.resize(2);
    EXPECT_EQ(solver::mean_path_curvature(line), 0.0);
}

// +5 m for 0.6 m, then -5 m for 0.6 m: the heading rises and falls back.
std::vector<solver::PathPoint> s_curve() {
    auto path = arc(5.0, 0.6);
    const double a = 0.6 / 5.0;
    // centre of the second arc: on the -y side of the path where the arcs join
    const Eigen::Vector2d centre = path.back().position_m + 5.0 * Eigen::Vector2d(std::sin(a), -std::cos(a));
    for (int k = 1; k <= 80; ++k) {
        const double s = 0.6 * k / 80.0, b = a - s / 5.0;
        path.push_back({centre + 5.0 * Eigen::Vector2d(-std::sin(b), std::cos(b)),
                        1.3 * Eigen::Vector2d(std::cos(b), std::sin(b))});
    }
    return path;
}

TEST(Recorder, AnSCurveTurnsOnAverageByItsNetCurvature) {
    // a circle through the positions would report a tight turn, the mean
    // curvature is near zero (the S-curve is symmetric about its midpoint)
    const double curvature_1_m = solver::mean_path_curvature(s_curve());
    EXPECT_LT(std::abs(curvature_1_m), 0.02 * (1 / 5.0)) << curvature_1_m;
}

TEST(Recorder, SteadyTurnRadiusOfAnArcIsItsRadius) {
    EXPECT_NEAR(solver::steady_turn_radius(arc(7.0, 1.2)), 7.0, 1e-5);
    EXPECT_NEAR(solver::steady_turn_radius(arc(-12.0, 1.2)), -12.0, 1e-5);
}

TEST(Recorder, SteadyTurnRadiusIsAbsentWhereTheCurvatureIsNotSteady) {
    // a clothoid: curvature rising linearly from 0 to 1/4 1/m over 1.2 m
    std::vector<solver::PathPoint> spiral;
    Eigen::Vector2d p(0, 0);
    const double ds = 1.2 / 80, k_end = 0.25;
    for (int k = 0; k <= 80; ++k) {
        const double s = ds * k, heading = 0.5 * k_end * s * s / 1.2;
        const Eigen::Vector2d dir(std::cos(heading), std::sin(heading));
        spiral.push_back({p, 1.3 * dir});
        p += ds * dir;
    }
    EXPECT_TRUE(std::isnan(solver::steady_turn_radius(spiral)));
    // the S-curve: no radius at all, where the mean curvature would call it straight
    EXPECT_TRUE(std::isnan(solver::steady_turn_radius(s_curve())));
}

TEST(Recorder, SteadyTurnRadiusOfALineIsInfiniteAndOfAFewPointsAbsent) {
    std::vector<solver::PathPoint> line;
    for (int k = 0; k < 40; ++k) line.push_back({Eigen::Vector2d(0.03 * k, 0.01 * k), Eigen::Vector2d(1.0, 1.0 / 3)});
    EXPECT_TRUE(std::isinf(solver::steady_turn_radius(line)));
    line.resize(solver::kSteadyMinPoints - 1);
    EXPECT_TRUE(std::isnan(solver::steady_turn_radius(line)));
}

}  // namespace
}  // namespace snowdem
