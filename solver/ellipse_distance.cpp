#include "ellipse_distance.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace snowdem::solver {

namespace {

// Eberly's GetRoot: the root s of (r0 z0 / (s + r0))^2 + (z1 / (s + 1))^2 = 1
// by bisection, r0 = (e0 / e1)^2, g its value at s = 0 (sign: outside > 0).
double root(double r0, double z0, double z1, double g) {
    const double n0 = r0 * z0;
    double s0 = z1 - 1, s1 = g < 0 ? 0 : std::hypot(n0, z1) - 1, s = 0;
    for (int k = 0; k < 1100; ++k) {  // bisection of double's range, then it stops moving
        s = 0.5 * (s0 + s1);
        if (s == s0 || s == s1) break;
        const double ratio0 = n0 / (s + r0), ratio1 = z1 / (s + 1);
        const double value = ratio0 * ratio0 + ratio1 * ratio1 - 1;
        if (value > 0) s0 = s;
        else if (value < 0) s1 = s;
        else break;
    }
    return s;
}

// Eberly's DistancePointEllipse in the first quadrant: e0 >= e1 > 0, y >= 0.
Eigen::Vector2d closest_first_quadrant(double e0, double e1, double y0, double y1) {
    if (y1 > 0) {
        if (y0 > 0) {
            const double z0 = y0 / e0, z1 = y1 / e1, g = z0 * z0 + z1 * z1 - 1;
            if (g == 0) return {y0, y1};
            const double r0 = (e0 / e1) * (e0 / e1);
            const double s = root(r0, z0, z1, g);
            return {r0 * y0 / (s + r0), y1 / (s + 1)};
        }
        return {0, e1};
    }
    // on the long axis: the closest point leaves the axis while y0 < e0 - e1^2 / e0
    const double numer0 = e0 * y0, denom0 = e0 * e0 - e1 * e1;
    if (numer0 < denom0) {
        const double xde0 = numer0 / denom0;
        return {e0 * xde0, e1 * std::sqrt(std::max(0.0, 1 - xde0 * xde0))};
    }
    return {e0, 0};
}

}  // namespace

EllipsePoint closest_on_ellipse(double a, double b, const Eigen::Vector2d& p) {
    const double sx = p.x() < 0 ? -1 : 1, sy = p.y() < 0 ? -1 : 1;
    const bool swap = a < b;  // Eberly's form wants the long axis first
    const double e0 = swap ? b : a, e1 = swap ? a : b;
    const double y0 = swap ? std::abs(p.y()) : std::abs(p.x()), y1 = swap ? std::abs(p.x()) : std::abs(p.y());
    Eigen::Vector2d c = closest_first_quadrant(e0, e1, y0, y1);
    if (swap) std::swap(c.x(), c.y());
    EllipsePoint out;
    out.closest = {sx * c.x(), sy * c.y()};
    out.distance_m = (p - out.closest).norm();
    // the gradient of (x/a)^2 + (y/b)^2 points outwards
    out.normal = Eigen::Vector2d(out.closest.x() / (a * a), out.closest.y() / (b * b)).normalized();
    return out;
}

}  // namespace snowdem::solver
