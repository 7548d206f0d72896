#include "beam_static.h"

#include <Eigen/Cholesky>

#include <stdexcept>

namespace snowdem::solver::flex {

Eigen::VectorXd solve_static(const BeamSystem& s, const Eigen::VectorXd& loads, const std::vector<int>& fixed) {
    std::vector<bool> is_fixed(s.dofs(), false);
    for (const int d : fixed) is_fixed.at(d) = true;
    std::vector<int> free;
    for (int d = 0; d < s.dofs(); ++d)
        if (!is_fixed[d]) free.push_back(d);
    const int n = static_cast<int>(free.size());
    Eigen::MatrixXd k(n, n);
    Eigen::VectorXd f(n);
    for (int a = 0; a < n; ++a) {
        f[a] = loads[free[a]];
        for (int b = 0; b < n; ++b) k(a, b) = s.stiffness(free[a], free[b]);
    }
    const Eigen::LLT<Eigen::MatrixXd> llt(k);
    // a free rigid motion makes K singular: LLT fails, or its pivot falls to rounding
    const double smallest_pivot = llt.matrixLLT().diagonal().minCoeff();
    const double largest_pivot = llt.matrixLLT().diagonal().maxCoeff();
    if (llt.info() != Eigen::Success || !(smallest_pivot > 1e-7 * largest_pivot))
        throw std::invalid_argument("beam: the supports leave a rigid motion free");
    const Eigen::VectorXd uf = llt.solve(f);
    Eigen::VectorXd u = Eigen::VectorXd::Zero(s.dofs());
    for (int a = 0; a < n; ++a) u[free[a]] = uf[a];
    return u;
}

}  // namespace snowdem::solver::flex
