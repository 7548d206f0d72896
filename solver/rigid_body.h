#pragma once
// A rigid body with six degrees of freedom: translation by
// velocity Verlet, rotation by a leapfrog on the world-frame angular momentum
// with a midpoint quaternion update (as Yade's leapfrogAsphericalRotate).
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace snowdem::solver {

/// Constant properties of a body.
struct RigidBodyProps {
    double mass_kg = 1;                                      ///< (kg)
    Eigen::Vector3d inertia_kg_m2 = Eigen::Vector3d::Ones();  ///< body-frame principal inertia (kg m^2)
};

/// Mutable state, world frame.
struct RigidBodyState {
    Eigen::Vector3d position_m = Eigen::Vector3d::Zero();            ///< centre of mass (m)
    Eigen::Vector3d velocity_m_s = Eigen::Vector3d::Zero();          ///< (m/s)
    Eigen::Quaterniond attitude = Eigen::Quaterniond::Identity();    ///< body -> world
    Eigen::Vector3d angular_momentum = Eigen::Vector3d::Zero();      ///< world frame (kg m^2/s)
};

/// World-frame angular velocity omega = R I^-1 R^T L (rad/s).
Eigen::Vector3d angular_velocity(const RigidBodyProps& props, const RigidBodyState& s);

/// Sets L from a world-frame angular velocity.
void set_angular_velocity(const RigidBodyProps& props, RigidBodyState& s, const Eigen::Vector3d& omega_rad_s);

/// Half kick: v += F/m h, L += tau h.
void kick(const RigidBodyProps& props, RigidBodyState& s, const Eigen::Vector3d& force_N,
          const Eigen::Vector3d& torque_Nm, double h_s);

/// Drift over dt with the current (mid-step) v and L: x += v dt; the attitude
/// by the midpoint rule q' = q + dt qdot(omega(q_half), q_half), renormalised.
void drift(const RigidBodyProps& props, RigidBodyState& s, double dt_s);

/// Kinetic energy 1/2 m v^2 + 1/2 omega . L (J).
double kinetic_energy(const RigidBodyProps& props, const RigidBodyState& s);

}  // namespace snowdem::solver
