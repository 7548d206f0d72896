#pragma once
// The rider's centre of mass at its height (docs/model.md, The rider at
// height): a point mass m_r on a massless leg of length h from the bindings'
// midpoint H, moving with the board's centre. Its load on the board is its
// weight and inertial force, m_r (g - a) = -(m_r / m) F_snow (a the board's
// acceleration, m board and rider), acting at its centre of mass
// P = H + h leg(psi): through the bindings with the moment (P - H) x F. The
// leg stands along the load reversed (up: the rider's apparent vertical) and
// leans from it by psi about the board's long axis e_x, toward the +y edge.
// The lean is quasi-static: the reaction of its own angular acceleration is
// left out (with it the roll loop turns non-minimum-phase, docs/model.md).
//
// The lean makes the edge controller's roll torque tau_x (edge_control.h):
// the load at the leg's end has the moment -|F_perp| h sin(psi) about e_x,
// so psi = asin(-tau_x / (|F_perp| h)), the sine held within +/- 1. Without
// the controller tau_x = 0: the rider stands up.
#include "rigid_body.h"
#include "scenario.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace snowdem::solver {

/// The rider at height: constants, then its last load (simulation frame).
struct RiderLeg {
    double mass_kg = 0;     ///< m_r (kg)
    double height_m = 0;    ///< h, the leg's length (m)
    Eigen::Vector3d hinge_body_m = Eigen::Vector3d::Zero();  ///< H, the bindings' midpoint on the base's top, body frame (m)
    // the last load computation
    Eigen::Vector3d position_m = Eigen::Vector3d::Zero();    ///< P, the rider's centre of mass (m)
    double lean_rad = 0;                                     ///< psi (rad)
    Eigen::Vector3d force_N = Eigen::Vector3d::Zero();       ///< m_r (g - a), on the board at P (N)
    Eigen::Vector3d torque_Nm = Eigen::Vector3d::Zero();     ///< (P - x_board) x force_N (N m)
};

/// The rider of `design` (its mass, the stance's midpoint) at the height of `params`.
RiderLeg make_rider_leg(const RiderParams& params, const BoardDesign& design);

/// The leg's direction (unit) at lean psi: up = -load / |load|, turned by
/// psi about the board's x axis (e_x from `attitude`) toward the +y edge:
/// cos(psi) up + sin(psi) q, q = (up x e_x) / |up x e_x|.
Eigen::Vector3d leg_direction(const Eigen::Quaterniond& attitude, const Eigen::Vector3d& load_N, double lean_rad);

/// The lean whose load has the board-frame roll torque tau_x about the
/// board's axis through the bindings: asin(-tau_x / (load_normal h)),
/// load_normal the load's part normal to that axis (N), the sine held
/// within +/- 1 (rad).
double lean_for_roll_torque(double roll_torque_Nm, double load_normal_N, double height_m);

/// Sets the rider's load for the snow's force F_snow on board and rider
/// together (their mass `total_mass_kg`) and the roll torque tau_x (board
/// frame) asked of the lean: force m_r (g - a) = -(m_r / m) F_snow, the lean,
/// where it puts the centre of mass, and the load's torque about the
/// board's centre. A load of zero (no contact: free fall) leans nowhere.
void set_rider_load(RiderLeg& rider, const RigidBodyState& board, const Eigen::Vector3d& snow_force_N,
                    double total_mass_kg, double roll_torque_Nm);

}  // namespace snowdem::solver
