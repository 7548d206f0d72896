#pragma once
// The beam's static deflection under loads, with supports: K u = f on the
// free coordinates (dense Cholesky; the beam has a few dozen nodes).
#include "beam_system.h"

#include <Eigen/Core>

#include <vector>

namespace snowdem::solver::flex {

/// u with K u = loads on the coordinates not in `fixed_dofs`, 0 on those.
/// Throws std::invalid_argument when the supports leave a rigid motion free
/// (K on the free coordinates is not positive definite).
Eigen::VectorXd solve_static(const BeamSystem& system, const Eigen::VectorXd& loads, const std::vector<int>& fixed_dofs);

}  // namespace snowdem::solver::flex
