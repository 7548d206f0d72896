#pragma once
// The rider's edge-angle controller: a proportional-integral-derivative roll
// torque that holds the board at a target edge angle however the snow answers.
#include "rigid_body.h"
#include "scenario.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace snowdem::solver {

/// Edge angle of a board whose attitude is given in the slope frame: its y
/// axis against the slope plane, phi = -asin(e_y . z) (+ : the +y edge down) (rad).
double edge_angle_rad(const Eigen::Quaterniond& attitude);

/// d phi / dt from the world-frame angular velocity: e_y' = omega x e_y, so
/// phi' = -(omega x e_y).z / cos(phi) (rad/s).
double edge_angle_rate_rad_s(const Eigen::Quaterniond& attitude, const Eigen::Vector3d& omega_rad_s);

/// The controller's target at time t: 0 before start_s, then a linear ramp
/// over ramp_s to the target (rad).
double edge_angle_target_rad(const EdgeControl& c, double t_s);

/// d phi* / dt: the ramp's slope while it ramps, else 0 (rad/s).
double edge_angle_target_rate_rad_s(const EdgeControl& c, double t_s);

/// What the controller remembers: the integrated edge-angle error.
struct EdgeControlState {
    double error_integral_rad_s = 0;  ///< int (phi* - phi) dt (rad s)
};

/// The controller's torque on the board, slope frame (N m): about the board's
/// x axis, -clamp(k_p e + k_i int e dt + k_d e', +/- max), e = phi* - phi
/// (a negative roll torque raises phi). Zero when the controller is off.
Eigen::Vector3d edge_control_torque_Nm(const EdgeControl& c, const EdgeControlState& memory,
                                       const RigidBodyProps& props, const RigidBodyState& state, double t_s);

/// Adds the error at t to the integral over one step dt once the ramp is
/// over; the integral term is held within +/- max_torque_Nm (no wind-up
/// while the torque saturates).
void advance_edge_control(const EdgeControl& c, EdgeControlState& memory, const Eigen::Quaterniond& attitude,
                          double t_s, double dt_s);

}  // namespace snowdem::solver
