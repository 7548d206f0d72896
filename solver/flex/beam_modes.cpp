#include "beam_modes.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace snowdem::solver::flex {

namespace {

Eigen::VectorXd block_eigenvalues(const Eigen::MatrixXd& k, const Eigen::MatrixXd& m) {
    const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(k, m, Eigen::EigenvaluesOnly);
    return solver.eigenvalues();
}

std::vector<double> elastic_Hz(const Eigen::VectorXd& omega2, int rigid, int count) {
    std::vector<double> f;
    for (int i = rigid; i < omega2.size() && static_cast<int>(f.size()) < count; ++i)
        f.push_back(std::sqrt(std::max(omega2[i], 0.0)) / (2 * std::numbers::pi));
    return f;
}

std::vector<double> ratios(const Eigen::MatrixXd& k, const Eigen::MatrixXd& m, const Eigen::MatrixXd& c, int rigid,
                           int count) {
    const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(k, m);
    std::vector<double> zeta;
    for (int i = rigid; i < k.rows() && static_cast<int>(zeta.size()) < count; ++i) {
        const Eigen::VectorXd x = solver.eigenvectors().col(i);
        const double omega = std::sqrt(std::max(solver.eigenvalues()[i], 0.0));
        zeta.push_back(x.dot(c * x) / (2 * omega * x.dot(m * x)));
    }
    return zeta;
}

}  // namespace

BeamModalDamping free_free_damping_ratios(const BeamSystem& s, const Eigen::MatrixXd& c, int count) {
    const int nb = s.bending_dofs(), nt = s.nodes();
    return {ratios(s.stiffness.topLeftCorner(nb, nb), s.mass.topLeftCorner(nb, nb), c.topLeftCorner(nb, nb), 2, count),
            ratios(s.stiffness.bottomRightCorner(nt, nt), s.mass.bottomRightCorner(nt, nt), c.bottomRightCorner(nt, nt), 1,
                   count)};
}

BeamFrequencies free_free_frequencies(const BeamSystem& s, int count) {
    const int nb = s.bending_dofs(), nt = s.nodes();
    BeamFrequencies f;
    f.bending_Hz = elastic_Hz(block_eigenvalues(s.stiffness.topLeftCorner(nb, nb), s.mass.topLeftCorner(nb, nb)), 2, count);
    f.torsion_Hz = elastic_Hz(block_eigenvalues(s.stiffness.bottomRightCorner(nt, nt), s.mass.bottomRightCorner(nt, nt)), 1, count);
    return f;
}

Eigen::VectorXd beam_eigenvalues(const BeamSystem& s) { return block_eigenvalues(s.stiffness, s.mass); }

}  // namespace snowdem::solver::flex
