#pragma once
// The beam inside a board run (co-rotational, mean axes): the rigid body
// carries the board's and rider's mean motion, the beam's coordinates u the
// bending and twist in the body frame about it. Each contact's force goes to
// the rigid body whole and to the beam as its nodal loads (add_contact_load);
// the rider loads the beam at the two bindings with the force that moves
// the rider with the body, m_r (g - a); of the sum the beam takes the
// elastic part (rigid_modes.h), so the rigid body keeps the resultants and
// the beam gains no rigid momentum. The beam steps inside each DEM step at
// its own limit (beam_stability.h), with the loads of the step's start held.
#include "beam_stepper.h"
#include "beam_system.h"
#include "solver/board_shape.h"
#include "solver/scenario.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <utility>
#include <memory>

namespace snowdem::solver::flex {

/// What does not change over a run: the beam, its stepper at the sub-step
/// that fits the DEM step, the rigid projection's pieces and the bindings.
struct FlexModel {
    BeamSystem system;
    BeamStepper stepper;
    int sub_steps = 1;                        ///< beam steps per DEM step
    /// The sub_steps steps composed: (u, v)' = state_map (u, v) + load_map f
    /// (2 x 3n x 3n, 2 x 3n x 3n): the stepper's own map, built by stepping
    /// unit states and loads, so one DEM step's beam is one product whatever
    /// the sub-steps (each of them 4 dense products).
    Eigen::MatrixXd state_map = {};
    Eigen::MatrixXd load_map = {};
    Eigen::MatrixXd rigid = {};               ///< R (3n x 3): translation, pitch, roll
    Eigen::MatrixXd mass_rigid = {};          ///< M R (3n x 3)
    Eigen::Matrix3d rigid_mass_inverse = Eigen::Matrix3d::Zero();  ///< (R^T M R)^-1
    std::array<double, 2> binding_x_m{};      ///< the bindings' stations, tail then nose (m)
    double rider_share = 0;                   ///< m_r / (m_board + m_rider) (1)
    double binding_height_m = 0;              ///< the base's top above the beam's axis, t/2 (m)
    double chord_half_m = 0;                  ///< half the effective edge: the chord's ends (m)
    double largest_camber_m = 0;              ///< max |z0(x)| (m)
    double section_radius_m = 0;              ///< farthest board point from the axis in a section (m)
    double tip_height_m = 0;                  ///< t/2 + kick: the largest |z| off the axis (m)
};

/// The model of `design` for DEM steps of dt_s. Throws std::invalid_argument
/// on invalid flex properties.
std::shared_ptr<const FlexModel> make_flex_model(const BoardDesign& design, double dt_s);

/// The beam's state in a run and the loads it steps with.
struct FlexBody {
    std::shared_ptr<const FlexModel> model;
    BeamState beam;                   ///< u, v (beam_system.h's layout)
    Eigen::VectorXd contact_loads;    ///< (3n) the last force pass's contacts' nodal loads
    Eigen::VectorXd loads;            ///< (3n) the elastic loads the next sub-steps hold
    double reach_at_build_m = 0;      ///< the candidates' extra reach for the bend (m)
};

/// A body at rest, undeformed, its loads zero.
FlexBody flex_at_rest(std::shared_ptr<const FlexModel> model);

/// What the rider puts on the bindings (tail, nose), body frame: a force
/// at each binding's top and a torque about x.
struct BindingLoads {
    std::array<Eigen::Vector3d, 2> force_N{};  ///< (N)
    std::array<double, 2> roll_torque_Nm{};    ///< (N m)
};

/// Sets body.loads: the contacts' loads plus the rider's at the bindings,
/// less their rigid part.
void set_beam_loads(FlexBody& body, const BindingLoads& rider);

/// Sets body.loads with the rider a point mass moving with the body:
/// m_r (g - a) = -(m_r / m) F_snow (body frame, split evenly) with the
/// rider's roll torque `rider_torque_body_Nm.x()` split likewise.
void set_beam_loads(FlexBody& body, const Eigen::Vector3d& snow_force_body_N, const Eigen::Vector3d& rider_torque_body_Nm);

/// The rider at height's loads: its leg's force F on the board (body frame)
/// acting `arm_m` from the bindings' midpoint (body frame): F/2 at each
/// binding, the moment arm x F's pitch as normal forces -+M_y/s at the tail
/// and nose (s the stance width), its roll and `roll_torque_Nm` split evenly.
BindingLoads leg_binding_loads(const FlexModel& model, const Eigen::Vector3d& force_body_N,
                               const Eigen::Vector3d& arm_m, double roll_torque_Nm);

/// The map of `count` steps of `stepper` with the loads held:
/// returns {A^count, (I + A + ... + A^(count-1)) B} for one step's
/// (u, v)' = A (u, v) + B f.
std::pair<Eigen::MatrixXd, Eigen::MatrixXd> composed_steps(const BeamStepper& stepper, int dofs, int count);

/// One DEM step of the beam: sub_steps steps with body.loads held (the
/// composed map: the same to rounding).
void advance_beam(FlexBody& body);

/// The velocity (body frame, m/s) of the bent surface's point p (body
/// frame) relative to the rigid body: the deflection rate along z and the
/// twist rate about the section's axis.
Eigen::Vector3d bend_velocity(const FlexBody& body, const Eigen::Vector3d& p_body);

/// A bound on how far the bent surface lies from the unbent board (m):
/// camber and deflection (a Hermite cubic exceeds its nodal values by at
/// most 8/27 l max|slope|), the twist's turn of the farthest section point
/// and the slope's tilt of the tips' height.
double bend_reach_m(const FlexBody& body);

/// The board's bend for the time series: the centre's deflection from the
/// chord between the contact points (+: camber-like, the centre up) and the
/// twist of the nose contact point against the tail's (rad).
struct BoardBend {
    double centre_deflection_m = 0;  ///< w(0) - (w(-L_e/2) + w(L_e/2)) / 2 (m)
    double twist_rad = 0;            ///< phi(L_e/2) - phi(-L_e/2) (rad)
};
BoardBend board_bend(const FlexBody& body);

}  // namespace snowdem::solver::flex
