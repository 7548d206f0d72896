#pragma once
// The beam's damping matrix C from damping ratios, block by block (bending,
// twist). Stiffness-proportional, C = beta K: zeta(f) = zeta_ref f / f_ref.
// With a second frequency, Rayleigh, C = alpha M_e + beta K, the ratio zeta
// at both frequencies and below it between them:
//   zeta(omega) = alpha / (2 omega) + beta omega / 2,
//   beta = 2 zeta / (omega_1 + omega_2), alpha = omega_1 omega_2 beta.
// M_e = M - M R (R^T M R)^-1 R^T M is the mass with the free beam's rigid
// motions R (translation and pitch in bending, roll in twist) taken out, so
// they stay undamped; for a free beam only (on supports R is not rigid).
#include "beam_system.h"

#include <Eigen/Core>

namespace snowdem::solver::flex {

/// Damping ratios of the bending and the twist, each zeta at a frequency
/// f_ref and, where second_Hz > 0, at second_Hz as well.
struct BeamDamping {
    double bending_ratio = 0.0;            ///< zeta of the bending at bending_reference_Hz (1)
    double bending_reference_Hz = 16.0;    ///< (Hz)
    double torsion_ratio = 0.0;            ///< zeta of the twist at torsion_reference_Hz (1)
    double torsion_reference_Hz = 30.0;    ///< (Hz)
    double bending_second_Hz = 0.0;        ///< a second frequency of the same ratio (Hz); 0: C = beta K
    double torsion_second_Hz = 0.0;        ///< the same for the twist (Hz)
};

/// C (3n x 3n), block diagonal like K; symmetric, positive semi-definite.
Eigen::MatrixXd damping_matrix(const BeamSystem& system, const BeamDamping& damping);

}  // namespace snowdem::solver::flex
