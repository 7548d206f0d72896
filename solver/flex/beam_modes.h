#pragma once
// The beam's natural frequencies, free at both ends (as boards are measured,
// hung on soft cords): the generalized eigenproblem K x = omega^2 M x of each
// block (bending, twist), densely; for checks and reports, not in the stepping.
#include "beam_system.h"

#include <vector>

namespace snowdem::solver::flex {

struct BeamFrequencies {
    std::vector<double> bending_Hz;  ///< the first flexural modes, ascending (Hz)
    std::vector<double> torsion_Hz;  ///< the first torsional modes, ascending (Hz)
};

/// The first `count` elastic modes of each kind of an unsupported beam: the
/// rigid modes (translation and pitch in bending, a rigid roll in twist) are
/// the lowest eigenvalues, at zero, and are left out.
BeamFrequencies free_free_frequencies(const BeamSystem& system, int count = 3);

/// Each free-free mode's damping ratio under `damping` (C, 3n x 3n):
/// zeta_n = x^T C x / (2 omega_n x^T M x), the first `count` elastic modes.
struct BeamModalDamping {
    std::vector<double> bending;  ///< (1) in the order of BeamFrequencies::bending_Hz
    std::vector<double> torsion;  ///< (1)
};
BeamModalDamping free_free_damping_ratios(const BeamSystem& system, const Eigen::MatrixXd& damping, int count = 3);

/// Every eigenvalue omega^2 of M^-1 K ((rad/s)^2), ascending (the reference
/// for the power iteration of beam_stability.h).
Eigen::VectorXd beam_eigenvalues(const BeamSystem& system);

}  // namespace snowdem::solver::flex
