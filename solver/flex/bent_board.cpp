#include "bent_board.h"

#include <cmath>

namespace snowdem::solver::flex {

namespace {

// The section at x: its axis' height z0 + w, its slope and its twist.
struct Section {
    double axis_m, slope, twist_rad;
};

Section section(const BeamSystem& s, const Eigen::VectorXd& u, double x) {
    const BeamPoint p = beam_point(s, u, x);
    return {p.base_height_m, p.slope, p.twist_rad};
}

// bent -> unbent: lower by the axis, turn by -phi about x, shift x by the tilt
Eigen::Vector3d unbend(const Section& c, const Eigen::Vector3d& p) {
    const double cs = std::cos(c.twist_rad), sn = std::sin(c.twist_rad);
    const double z = p.z() - c.axis_m;
    const double y1 = cs * p.y() + sn * z, z1 = cs * z - sn * p.y();
    return {p.x() + c.slope * z1, y1, z1};
}

// unbent -> bent, the inverse to first order in the slope
Eigen::Vector3d bend(const Section& c, const Eigen::Vector3d& q) {
    const double cs = std::cos(c.twist_rad), sn = std::sin(c.twist_rad);
    return {q.x() - c.slope * q.z(), cs * q.y() - sn * q.z(), sn * q.y() + cs * q.z() + c.axis_m};
}

// a direction unbent -> bent: tilt about y by the slope, then turn about x
Eigen::Vector3d bend_direction(const Section& c, const Eigen::Vector3d& n) {
    const double cs = std::cos(c.twist_rad), sn = std::sin(c.twist_rad);
    const Eigen::Vector3d tilted(n.x() - c.slope * n.z(), n.y(), n.z() + c.slope * n.x());
    return Eigen::Vector3d(tilted.x(), cs * tilted.y() - sn * tilted.z(), sn * tilted.y() + cs * tilted.z()).normalized();
}

}  // namespace

SurfaceQuery bent_query(const BoardShape& shape, const BeamSystem& system, const Eigen::VectorXd& u,
                        const Eigen::Vector3d& p) {
    const Section at_p = section(system, u, p.x());
    const SurfaceQuery q = shape.query(unbend(at_p, p));
    SurfaceQuery out;
    out.distance_m = q.distance_m;
    const Section at_closest = section(system, u, q.closest.x());
    out.closest = bend(at_closest, q.closest);
    out.normal = bend_direction(at_closest, q.normal);
    return out;
}

Eigen::Vector3d bent_point(const BeamSystem& system, const Eigen::VectorXd& u, const Eigen::Vector3d& q) {
    return bend(section(system, u, q.x()), q);
}

void add_contact_load(const BeamSystem& system, const Eigen::VectorXd& u, const Eigen::Vector3d& point,
                      const Eigen::Vector3d& force, Eigen::VectorXd& loads) {
    const Section c = section(system, u, point.x());
    // the work conjugates of w (along z) and phi: F_z, and the torque
    // about the axis through (0, z0 + w), (r x F) along x
    const double torque_Nm = point.y() * force.z() - (point.z() - c.axis_m) * force.y();
    add_point_load(system, point.x(), force.z(), torque_Nm, loads);
}

}  // namespace snowdem::solver::flex
