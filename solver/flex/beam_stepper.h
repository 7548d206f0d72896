#pragma once
// The beam's free motion under nodal loads by the explicit central difference
// (velocity Verlet: half kick, drift, half kick), with consistent mass and
// damping C (beam_damping.h) taken centrally: the first half
// kick uses v at the step's start, the second solves for v at its end,
// (M + h C) v' = M v_half + h (f - K u'), which together are the classical
// central difference M a + C (v+ + v-)/2 + K u = f on the half-step
// velocities: no step limit from the damping, omega_max dt <= 2 still.
#include "beam_damping.h"
#include "beam_system.h"

#include <Eigen/Core>

namespace snowdem::solver::flex {

/// The beam's state: coordinates and their rates (beam_system.h's layout).
struct BeamState {
    Eigen::VectorXd u;  ///< (3n) deflections (m), slopes (1), twists (rad)
    Eigen::VectorXd v;  ///< (3n) their time derivatives (m/s, 1/s, rad/s)
};

/// A state at rest, undeformed.
BeamState beam_at_rest(const BeamSystem& system);

/// The constant part of the integration for one sub-step dt, h = dt / 2:
/// the two half kicks' matrices formed once (dense: four matrix-vector
/// products a sub-step, no solve).
class BeamStepper {
public:
    BeamStepper(const BeamSystem& system, const BeamDamping& damping, double step_s);

    /// `count` sub-steps with the generalized loads (3n) held constant.
    void step(BeamState& state, const Eigen::VectorXd& loads, int count) const;

    double step_s() const { return step_s_; }
    /// C (3n x 3n), in the coordinates' loads per rate
    const Eigen::MatrixXd& damping() const { return damping_; }

private:
    Eigen::MatrixXd damping_;
    // the opening half kick, v += h M^-1 (f - K u - C v)
    Eigen::MatrixXd open_f_, open_u_, open_v_;   ///< h M^-1, h M^-1 K, h M^-1 C
    // the closing one, v = (M + h C)^-1 (M v + h (f - K u))
    Eigen::MatrixXd close_f_, close_u_, close_v_;  ///< h P, h P K, P M with P = (M + h C)^-1
    double step_s_;
};

}  // namespace snowdem::solver::flex
