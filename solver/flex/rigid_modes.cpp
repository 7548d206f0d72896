#include "rigid_modes.h"

#include <Eigen/Cholesky>

namespace snowdem::solver::flex {

Eigen::MatrixXd rigid_modes(const BeamSystem& s) {
    Eigen::MatrixXd r = Eigen::MatrixXd::Zero(s.dofs(), 3);
    for (int i = 0; i < s.nodes(); ++i) {
        r(s.deflection_dof(i), 0) = 1;
        r(s.deflection_dof(i), 1) = s.node_x_m[i];
        r(s.slope_dof(i), 1) = 1;
        r(s.twist_dof(i), 2) = 1;
    }
    return r;
}

Eigen::VectorXd elastic_loads(const BeamSystem& s, const Eigen::VectorXd& loads) {
    const Eigen::MatrixXd r = rigid_modes(s), mr = s.mass * r;
    return loads - mr * (r.transpose() * mr).llt().solve(r.transpose() * loads);
}

Eigen::MatrixXd elastic_mass(const Eigen::MatrixXd& m, const Eigen::MatrixXd& r) {
    const Eigen::MatrixXd mr = m * r;
    return m - mr * (r.transpose() * mr).llt().solve(mr.transpose());
}

}  // namespace snowdem::solver::flex
