#include "solver/board_shape.h"

#include <gtest/gtest.h>

#include <cmath>

namespace snowdem {
namespace {

using Eigen::Vector3d;

solver::BoardDesign design(double radius_m) {
    solver::BoardDesign d;
    d.sidecut_radius_m = radius_m;
    return d;
}

TEST(BoardShape, SidecutDepthAndWaistWidth) {
    // d = R - sqrt(R^2 - (L_e/2)^2), L_e = 1.2 m, w = 0.30 m
    const struct {
        double r, depth;
    } cases[] = {{5, 0.036131}, {10, 0.018016}, {15, 0.012005}};
    for (const auto& c : cases) {
        const solver::BoardShape s(design(c.r));
        EXPECT_NEAR(s.sidecut_depth(), c.depth, 1e-6) << "R" << c.r;
        EXPECT_NEAR(s.waist_width(), 0.30 - 2 * c.depth, 1e-6);
        EXPECT_NEAR(2 * s.half_width(0), s.waist_width(), 1e-12);
        EXPECT_NEAR(s.half_width(0.6), 0.15, 1e-12);  // the arc meets the contact points
    }
    const solver::BoardShape straight(solver::BoardDesign{});
    EXPECT_EQ(straight.sidecut_depth(), 0);
    EXPECT_EQ(straight.half_width(0.3), 0.15);
}

TEST(BoardShape, PlanformEndsInRoundTipsAtHalfLength) {
    const solver::BoardShape s(design(10));
    EXPECT_NEAR(s.half_width(0.75), 0, 1e-12);
    EXPECT_NEAR(s.half_width(-0.75), 0, 1e-12);
    EXPECT_GT(s.half_width(0.7), 0);
    EXPECT_EQ(s.half_width(0.8), 0);
    EXPECT_NEAR(s.kick(0.75), 0.03, 1e-12);
    EXPECT_EQ(s.kick(0.5), 0);
}

TEST(BoardShape, DistanceBelowTheBasePointsDown) {
    const solver::BoardShape s(design(5));
    const auto q = s.query(Vector3d(0.1, 0.02, -0.015));
    EXPECT_NEAR(q.distance_m, 0.010, 1e-12);  // base at z = -t/2 = -0.005
    EXPECT_NEAR(q.normal.z(), -1, 1e-12);
    EXPECT_NEAR(q.closest.z(), -0.005, 1e-12);
}

TEST(BoardShape, DistanceBesideTheEdgeFollowsTheSidecut) {
    const solver::BoardShape s(design(5));
    const double y_edge = s.half_width(0.0);
    const auto q = s.query(Vector3d(0, y_edge + 0.01, 0));
    EXPECT_NEAR(q.distance_m, 0.01, 1e-9);
    EXPECT_NEAR(q.normal.y(), 1, 1e-9);
    // off the waist the arc's normal leans towards the centre of the sidecut circle
    // a point 10 mm across from the edge is 10 mm cos(alpha) from the arc,
    // alpha = asin(x / R) the arc's tilt there
    const auto q2 = s.query(Vector3d(0.4, -(s.half_width(0.4) + 0.01), 0));
    EXPECT_NEAR(q2.distance_m, 0.01 * std::cos(std::asin(0.4 / 5)), 1e-6);
    EXPECT_LT(q2.normal.y(), -0.99);
    EXPECT_LT(q2.normal.x(), 0);  // x = 0.4 > 0: the circle's centre is at x = 0
}

TEST(BoardShape, DistanceBeyondTheNoseIsRadial) {
    const solver::BoardShape s(design(10));
    const auto q = s.query(Vector3d(0.76, 0, 0.03));
    EXPECT_NEAR(q.distance_m, 0.01, 1e-3);
    EXPECT_GT(q.normal.x(), 0.9);
}

TEST(BoardShape, BeyondTheCornerOfAFlatCapTheDistanceIsToTheCorner) {
    // the penetration test's probe: 100 mm square, its ends along x half
    // ellipses 1 mm deep (a = 1 mm, b = 50 mm). 30 mm beyond its side, just
    // past its end, the nearest point is the cap's tip beside the corner
    // (0.049 + 1 mm sqrt(1 - v^2) with v ~ 1, y ~ 0.05): 30.0 to 30.04 mm away
    solver::BoardDesign d;
    d.length_m = d.width_m = 0.1;
    d.effective_edge_m = 0.098;
    d.kick_height_m = 0;
    const solver::BoardShape s(d);
    const auto q = s.query(Vector3d(0.0505, 0.08, 0));
    EXPECT_GT(q.distance_m, 0.0300);
    EXPECT_LT(q.distance_m, 0.03004);
    EXPECT_GT(q.normal.y(), 0.99);
    // and 1 mm beyond its end face, on the centre line, 1 mm away
    EXPECT_NEAR(s.query(Vector3d(0.051, 0.0, 0)).distance_m, 0.001, 1e-12);
}

TEST(BoardShape, InsideIsNegativeAndTheNearerFaceWins) {
    const solver::BoardShape s(solver::BoardDesign{});
    const auto q = s.query(Vector3d(0.2, 0.0, -0.004));
    EXPECT_NEAR(q.distance_m, -0.001, 1e-12);
    EXPECT_NEAR(q.normal.z(), -1, 1e-12);
    const auto e = s.query(Vector3d(0.2, 0.149, 0.0));
    EXPECT_NEAR(e.distance_m, -0.001, 1e-12);
    EXPECT_NEAR(e.normal.y(), 1, 1e-12);
}

TEST(BoardShape, CornerDistanceIsEuclidean) {
    const solver::BoardShape s(solver::BoardDesign{});
    const auto q = s.query(Vector3d(0.0, 0.15 + 0.003, -0.005 - 0.004));
    EXPECT_NEAR(q.distance_m, 0.005, 1e-12);
    EXPECT_NEAR(q.normal.y(), 0.6, 1e-12);
    EXPECT_NEAR(q.normal.z(), -0.8, 1e-12);
}

}  // namespace
}  // namespace snowdem
