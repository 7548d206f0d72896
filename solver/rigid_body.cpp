#include "rigid_body.h"

namespace snowdem::solver {

namespace {

Eigen::Vector3d body_rate(const RigidBodyProps& props, const Eigen::Quaterniond& q, const Eigen::Vector3d& l_world) {
    return (q.conjugate() * l_world).cwiseQuotient(props.inertia_kg_m2);
}

// dq/dt = 1/2 q (0, omega_body)
Eigen::Quaterniond attitude_rate(const Eigen::Quaterniond& q, const Eigen::Vector3d& omega_body) {
    const Eigen::Quaterniond w(0, omega_body.x(), omega_body.y(), omega_body.z());
    Eigen::Quaterniond d = q * w;
    d.coeffs() *= 0.5;
    return d;
}

}  // namespace

Eigen::Vector3d angular_velocity(const RigidBodyProps& props, const RigidBodyState& s) {
    return s.attitude * body_rate(props, s.attitude, s.angular_momentum);
}

void set_angular_velocity(const RigidBodyProps& props, RigidBodyState& s, const Eigen::Vector3d& omega) {
    const Eigen::Vector3d body = s.attitude.conjugate() * omega;
    s.angular_momentum = s.attitude * body.cwiseProduct(props.inertia_kg_m2);
}

void kick(const RigidBodyProps& props, RigidBodyState& s, const Eigen::Vector3d& force_N,
          const Eigen::Vector3d& torque_Nm, double h_s) {
    s.velocity_m_s += force_N * (h_s / props.mass_kg);
    s.angular_momentum += torque_Nm * h_s;
}

void drift(const RigidBodyProps& props, RigidBodyState& s, double dt_s) {
    s.position_m += s.velocity_m_s * dt_s;
    const Eigen::Quaterniond q = s.attitude;
    // predict the half-step attitude, then advance with the rate there
    Eigen::Quaterniond q_half;
    q_half.coeffs() = q.coeffs() + 0.5 * dt_s * attitude_rate(q, body_rate(props, q, s.angular_momentum)).coeffs();
    q_half.normalize();
    Eigen::Quaterniond q_next;
    q_next.coeffs() = q.coeffs() + dt_s * attitude_rate(q_half, body_rate(props, q_half, s.angular_momentum)).coeffs();
    s.attitude = q_next.normalized();
}

double kinetic_energy(const RigidBodyProps& props, const RigidBodyState& s) {
    return 0.5 * props.mass_kg * s.velocity_m_s.squaredNorm() + 0.5 * angular_velocity(props, s).dot(s.angular_momentum);
}

}  // namespace snowdem::solver
