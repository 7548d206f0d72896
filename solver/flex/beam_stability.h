#pragma once
// The explicit step's limit: the central difference is stable for
// omega_max dt <= 2, with omega_max^2 the largest eigenvalue of M^-1 K (with
// any positive semi-definite damping taken centrally, as BeamStepper does,
// the limit does not move). On the board it is the bending's zigzag mode over
// the elements: omega_max = 59.9 sqrt(EI / (rho A l^4)) on a uniform beam of
// elements l with consistent mass (the element bound, sqrt(8400), is 1.5x
// looser), so the step falls as l^2; the twist's top mode, ~2 sqrt(3 GJ /
// (rho J l^2)), is ~40x lower on the default board.
#include "beam_system.h"

namespace snowdem::solver::flex {

/// omega_max (rad/s) by power iteration on M^-1 K with the Rayleigh quotient
/// (which approaches omega_max^2 from below; `iterations` of them).
double highest_frequency_rad_s(const BeamSystem& system, int iterations = 400);

/// The largest stable step 2 / omega_max (s).
inline double critical_step_s(double highest_frequency_rad_s) { return 2.0 / highest_frequency_rad_s; }

/// The fraction of the critical step the beam steps at: covers the power
/// iteration's estimate from below (FlexBeam.StableBelowTheEstimatedLimit*).
inline constexpr double kBeamStepSafety = 0.9;

/// The beam's sub-steps in one step of dt_s: the fewest equal ones no longer
/// than safety * critical_step_s.
int beam_sub_steps(double dt_s, double critical_step_s, double safety = kBeamStepSafety);

}  // namespace snowdem::solver::flex
