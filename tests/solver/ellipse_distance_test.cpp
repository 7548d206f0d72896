#include "solver/ellipse_distance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace snowdem {
namespace {

using Eigen::Vector2d;

// The reference: the nearest of n points spaced evenly in the ellipse's parameter.
double brute_force_distance(double a, double b, const Vector2d& p, int n = 2000000) {
    double best = INFINITY;
    for (int k = 0; k < n; ++k) {
        const double t = 2 * std::numbers::pi * k / n;
        best = std::min(best, (p - Vector2d(a * std::cos(t), b * std::sin(t))).norm());
    }
    return best;
}

TEST(EllipseDistance, MatchesTheNearestOfTwoMillionPointsInsideAndOut) {
    // the points' spacing is at most 2 pi max(a, b) / 2e6 = 0.16 um: the
    // reference is within (spacing)^2 / (8 r_curvature) of the true distance,
    // far below the 1 nm asked
    const struct {
        double a, b;
        Vector2d p;
    } cases[] = {
        {0.001, 0.05, {0.0015, 0.08}},   // beyond the corner of a flat cap: near its tip
        {0.001, 0.05, {0.003, 0.01}},    // beyond the flat cap's face
        {0.001, 0.05, {0.0002, 0.02}},   // inside the flat cap
        {0.05, 0.001, {0.08, -0.0015}},  // the same turned: the long axis along x
        {1e-5, 0.05, {1.5e-5, 0.06}},    // a cap 10 um deep (the probe's), beyond its corner
        {1e-5, 0.05, {0.003, 0.02}},     // and beyond its face
        {0.2, 0.15, {-0.1, 0.3}},        // a nose longer than wide
        {0.15, 0.15, {0.3, 0.1}},        // a circle
        {0.2, 0.15, {0.1, 0.0}},         // inside, on the long axis (the closest point leaves it)
    };
    for (const auto& c : cases) {
        const solver::EllipsePoint e = solver::closest_on_ellipse(c.a, c.b, c.p);
        EXPECT_NEAR(e.distance_m, brute_force_distance(c.a, c.b, c.p), 1e-9) << c.a << " " << c.b << " " << c.p.transpose();
        // the closest point lies on the ellipse, and the point on its normal there
        EXPECT_NEAR(std::pow(e.closest.x() / c.a, 2) + std::pow(e.closest.y() / c.b, 2), 1.0, 1e-9);
        const Vector2d off = c.p - e.closest;
        EXPECT_NEAR(std::abs(off.x() * e.normal.y() - off.y() * e.normal.x()), 0.0, 1e-12);
    }
}

TEST(EllipseDistance, NormalPointsOutwards) {
    const solver::EllipsePoint out = solver::closest_on_ellipse(0.001, 0.05, {0.002, 0.0});
    EXPECT_NEAR(out.normal.x(), 1.0, 1e-12);
    EXPECT_NEAR(out.distance_m, 0.001, 1e-15);
    const solver::EllipsePoint tip = solver::closest_on_ellipse(0.001, 0.05, {0.0, 0.07});
    EXPECT_NEAR(tip.normal.y(), 1.0, 1e-12);
    EXPECT_NEAR(tip.distance_m, 0.02, 1e-15);
}

}  // namespace
}  // namespace snowdem
