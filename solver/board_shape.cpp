#include "board_shape.h"

#include "ellipse_distance.h"

#include <algorithm>
#include <cmath>

namespace snowdem::solver {

BoardShape::BoardShape(const BoardDesign& design) : design_(design) {
    half_edge_m_ = design.effective_edge_m / 2;
    nose_radius_m_ = design.length_m / 2 - half_edge_m_;
    if (design.straight()) {
        sidecut_depth_m_ = 0;
        arc_centre_y_m_ = 0;
    } else {
        const double r = design.sidecut_radius_m;
        // d = R - sqrt(R^2 - (L_e/2)^2): the arc passes through both contact points.
        sidecut_depth_m_ = r - std::sqrt(r * r - half_edge_m_ * half_edge_m_);
        arc_centre_y_m_ = design.width_m / 2 - sidecut_depth_m_ + r;
    }
    bounding_radius_m_ = std::hypot(design.length_m / 2, design.width_m / 2) + design.kick_height_m + design.thickness_m;
}

double BoardShape::half_width(double x_m) const {
    const double ax = std::abs(x_m);
    const double b = design_.width_m / 2;
    if (ax <= half_edge_m_) {
        if (design_.straight()) return b;
        const double r = design_.sidecut_radius_m;
        return arc_centre_y_m_ - std::sqrt(r * r - x_m * x_m);
    }
    const double u = (ax - half_edge_m_) / nose_radius_m_;
    return u < 1 ? b * std::sqrt(1 - u * u) : 0.0;
}

double BoardShape::kick(double x_m) const {
    const double u = (std::abs(x_m) - half_edge_m_) / nose_radius_m_;
    return u > 0 ? design_.kick_height_m * std::min(u, 1.0) * std::min(u, 1.0) : 0.0;
}

namespace {
// d kick / dx at body x (1/1).
double kick_slope(double x, double half_edge, double nose, double height) {
    const double u = (std::abs(x) - half_edge) / nose;
    if (u <= 0 || u >= 1) return 0;
    return std::copysign(2 * height * u / nose, x);
}
}  // namespace

double BoardShape::planform_distance(double x, double y, Eigen::Vector2d& normal) const {
    const double sx = x < 0 ? -1 : 1, sy = y < 0 ? -1 : 1;
    const double ax = std::abs(x), ay = std::abs(y);
    const double b = design_.width_m / 2, a = nose_radius_m_, h = half_edge_m_;
    const bool inside = ax <= design_.length_m / 2 && ay <= half_width(x);

    // Candidate 1: the edge between the contact points (segment or sidecut arc).
    double best = std::numeric_limits<double>::infinity();
    Eigen::Vector2d best_n(0, 1);
    if (design_.straight()) {
        if (ax <= h) {
            best = std::abs(ay - b);
            best_n = {0, 1};
        }
    } else {
        const Eigen::Vector2d c(0, arc_centre_y_m_), p(ax, ay);
        const Eigen::Vector2d to_p = p - c;
        const double len = to_p.norm();
        const Eigen::Vector2d q = c + design_.sidecut_radius_m * to_p / len;
        if (q.x() <= h) {
            best = std::abs(len - design_.sidecut_radius_m);
            best_n = (c - q) / design_.sidecut_radius_m;  // outward: towards the circle's centre
        }
    }
    // Candidate 2: the contact point itself (the arc's end).
    {
        const double d = std::hypot(ax - h, ay - b);
        if (d < best && ax <= h) {
            best = d;
            best_n = d > 0 ? Eigen::Vector2d((ax - h) / d, (ay - b) / d) : Eigen::Vector2d(0, 1);
        }
    }
    // Candidate 3: the rounded nose, a half ellipse with semi-axes a (along x), b:
    // a circle by its radius, an ellipse by its closest point (a first-order
    // distance would reach far beyond the corners of an elongated cap)
    if (ax >= h && a != b) {
        const EllipsePoint e = closest_on_ellipse(a, b, {ax - h, ay});
        if (e.distance_m < best) {
            best = e.distance_m;
            best_n = e.normal;
        }
    } else if (ax >= h) {
        const double u = (ax - h) / a, v = ay / b;
        const double rho = std::hypot(u, v);
        if (rho > 0) {
            const Eigen::Vector2d grad(u / (a * rho), v / (b * rho));  // grad of rho - 1
            const double d = std::abs(rho - 1) / grad.norm();  // exact for a circle
            if (d < best) {
                best = d;
                best_n = grad.normalized();
            }
        } else if (b < best) {
            best = std::min(a, b);
            best_n = a < b ? Eigen::Vector2d(1, 0) : Eigen::Vector2d(0, 1);
        }
    }
    normal = {sx * best_n.x(), sy * best_n.y()};
    return inside ? -best : best;
}

SurfaceQuery BoardShape::query(const Eigen::Vector3d& p) const {
    Eigen::Vector2d n2;
    const double d2 = planform_distance(p.x(), p.y(), n2);
    const double t = design_.thickness_m;
    const double z_low = -t / 2 + kick(p.x());
    const double z_up = z_low + t;
    const double slope = kick_slope(p.x(), half_edge_m_, nose_radius_m_, design_.kick_height_m);
    const double tilt = 1.0 / std::sqrt(1 + slope * slope);
    const double below = (z_low - p.z()) * tilt, above = (p.z() - z_up) * tilt;
    const bool is_below = below >= above;
    const double dz = is_below ? below : above;
    const Eigen::Vector3d nz = is_below ? Eigen::Vector3d(slope * tilt, 0, -tilt) : Eigen::Vector3d(-slope * tilt, 0, tilt);
    const Eigen::Vector3d nxy(n2.x(), n2.y(), 0);

    SurfaceQuery q;
    if (d2 <= 0 && dz <= 0) {  // inside the board: the nearer face
        q.distance_m = std::max(d2, dz);
        q.normal = d2 > dz ? nxy : nz;
    } else if (dz <= 0) {  // beside an edge
        q.distance_m = d2;
        q.normal = nxy;
    } else if (d2 <= 0) {  // above or below a face
        q.distance_m = dz;
        q.normal = nz;
    } else {  // beyond an edge's corner
        q.distance_m = std::hypot(d2, dz);
        q.normal = (d2 * nxy + dz * nz).normalized();
    }
    q.closest = p - q.distance_m * q.normal;
    return q;
}

}  // namespace snowdem::solver
