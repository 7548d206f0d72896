#pragma once
// The board's surface bent and twisted by its beam, for the contacts: a
// body-frame point is taken back into the unbent board (the section at its
// x lifted by the camber and deflection, z0 + w, and turned by the twist phi
// about the length axis through it, tilted by the slope), queried against the
// rigid shape there, and the closest point and normal taken forward again.
// First order in the slope (|dw/dx| << 1: the board bends by degrees); the
// section's own x of the closest point is used for its way back, so a point
// and its closest point may lie in sections of different deflection.
#include "beam_system.h"
#include "solver/board_shape.h"

#include <Eigen/Core>

namespace snowdem::solver::flex {

/// Closest-surface query against the bent board, body frame (u: the beam's
/// coordinates, beam_system.h). With u = 0 and no camber it is shape.query(p):
/// the distance and closest point to the bit, the normal to rounding.
SurfaceQuery bent_query(const BoardShape& shape, const BeamSystem& system, const Eigen::VectorXd& u,
                        const Eigen::Vector3d& p_body);

/// The unbent board's body-frame point `q_unbent_m` carried onto the bent
/// board (the map bent_query takes its closest points forward by): lifted by
/// the section's z0 + w, turned by phi about the length axis, tilted by the
/// slope. The identity with u = 0 and no camber, to the bit.
Eigen::Vector3d bent_point(const BeamSystem& system, const Eigen::VectorXd& u, const Eigen::Vector3d& q_unbent_m);

/// Adds to the beam's loads those of a force (N, body frame) on the bent
/// board's surface at `point_m` (body frame): its z component (the
/// deflection's direction) and its torque about the section's axis (the
/// twist's load), the loads that do its work on the beam's coordinates. The in-plane force's moment about y through the base's offset from
/// the axis (half the thickness) is left out.
void add_contact_load(const BeamSystem& system, const Eigen::VectorXd& u, const Eigen::Vector3d& point_m,
                      const Eigen::Vector3d& force_N, Eigen::VectorXd& loads);

}  // namespace snowdem::solver::flex
