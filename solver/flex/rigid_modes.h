#pragma once
// The free beam's rigid motions and the loads that leave them alone. On the
// board the rigid body carries the mean motion and the beam the bending and
// twist about it (mean axes: the beam's own momentum R^T M v stays zero), so
// of the snow's nodal loads f the beam takes only the elastic part
//   f_e = f - M R (R^T M R)^-1 R^T f,
// f less the inertial load of the rigid acceleration that f gives; R^T f
// (the force, the pitch moment and the roll torque) is the rigid body's.
#include "beam_system.h"

#include <Eigen/Core>

namespace snowdem::solver::flex {

/// (3n x 3) the rigid translation along z (w = 1), the pitch (w = x,
/// dw/dx = 1) and the roll (phi = 1): K R = 0 on a free beam.
Eigen::MatrixXd rigid_modes(const BeamSystem& system);

/// f_e: the loads with their rigid resultants taken out (R^T f_e = 0).
Eigen::VectorXd elastic_loads(const BeamSystem& system, const Eigen::VectorXd& loads);

/// A mass matrix with rigid motions `r` (columns) taken out:
/// M - M R (R^T M R)^-1 R^T M (beam_damping.h's mass part).
Eigen::MatrixXd elastic_mass(const Eigen::MatrixXd& mass, const Eigen::MatrixXd& r);

}  // namespace snowdem::solver::flex
