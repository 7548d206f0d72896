#pragma once
// The distance from a point to an ellipse and the outward normal there
// (Eberly, "Distance from a Point to an Ellipse, an Ellipsoid, or a
// Hyperellipsoid", Geometric Tools 2013, §2): the closest point's parameter
// found by bisection, robust for any eccentricity. The board's nose and tail
// are half-ellipses (board_shape.h).
#include <Eigen/Core>

namespace snowdem::solver {

/// The closest point on the ellipse (x/a)^2 + (y/b)^2 = 1 to p, the distance
/// to it (>= 0, inside or out) and the ellipse's outward unit normal there.
struct EllipsePoint {
    Eigen::Vector2d closest;
    double distance_m;
    Eigen::Vector2d normal;
};

/// a, b > 0: the semi-axes along x and y (m); p anywhere (m).
EllipsePoint closest_on_ellipse(double a, double b, const Eigen::Vector2d& p);

}  // namespace snowdem::solver
