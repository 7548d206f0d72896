#include "beam_damping.h"

#include "rigid_modes.h"

#include <numbers>

namespace snowdem::solver::flex {

namespace {

// (alpha, beta) of one block from zeta at f_1 (and f_2 if > 0)
std::pair<double, double> rayleigh(double zeta, double f1_Hz, double f2_Hz) {
    const double w1 = 2 * std::numbers::pi * f1_Hz;
    if (!(f2_Hz > 0)) return {0.0, 2 * zeta / w1};
    const double w2 = 2 * std::numbers::pi * f2_Hz;
    const double beta = 2 * zeta / (w1 + w2);
    return {w1 * w2 * beta, beta};
}

}  // namespace

Eigen::MatrixXd damping_matrix(const BeamSystem& s, const BeamDamping& d) {
    const int n = s.nodes(), nb = s.bending_dofs();
    Eigen::MatrixXd c = Eigen::MatrixXd::Zero(s.dofs(), s.dofs());
    const auto [alpha_b, beta_b] = rayleigh(d.bending_ratio, d.bending_reference_Hz, d.bending_second_Hz);
    const auto [alpha_t, beta_t] = rayleigh(d.torsion_ratio, d.torsion_reference_Hz, d.torsion_second_Hz);
    c.topLeftCorner(nb, nb) = beta_b * s.stiffness.topLeftCorner(nb, nb);
    c.bottomRightCorner(n, n) = beta_t * s.stiffness.bottomRightCorner(n, n);
    // each block's own rigid motions: translation and pitch, and roll
    const Eigen::MatrixXd rigid = rigid_modes(s);
    if (alpha_b > 0)
        c.topLeftCorner(nb, nb) += alpha_b * elastic_mass(s.mass.topLeftCorner(nb, nb), rigid.topLeftCorner(nb, 2));
    if (alpha_t > 0)
        c.bottomRightCorner(n, n) += alpha_t * elastic_mass(s.mass.bottomRightCorner(n, n), rigid.bottomRightCorner(n, 1));
    return c;
}

}  // namespace snowdem::solver::flex
