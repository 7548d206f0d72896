#include "beam_stepper.h"

#include <Eigen/Cholesky>

#include <numbers>
#include <stdexcept>

namespace snowdem::solver::flex {

BeamState beam_at_rest(const BeamSystem& s) { return {Eigen::VectorXd::Zero(s.dofs()), Eigen::VectorXd::Zero(s.dofs())}; }

BeamStepper::BeamStepper(const BeamSystem& s, const BeamDamping& d, double step_s) : step_s_(step_s) {
    if (!(step_s > 0)) throw std::invalid_argument("beam: the step must be positive");
    // zeta = beta omega / 2 for C = beta K: beta = 2 zeta / omega_ref, each block its own
    const double beta_bending = 2 * d.bending_ratio / (2 * std::numbers::pi * d.bending_reference_Hz);
    const double beta_torsion = 2 * d.torsion_ratio / (2 * std::numbers::pi * d.torsion_reference_Hz);
    // K is block diagonal: scaling its rows scales each block
    damping_ = s.stiffness;
    const int nb = s.bending_dofs();
    damping_.topRows(nb) *= beta_bending;
    damping_.bottomRows(s.dofs() - nb) *= beta_torsion;
    const double h = 0.5 * step_s;
    const Eigen::LLT<Eigen::MatrixXd> mass(s.mass), closing(s.mass + h * damping_);
    if (mass.info() != Eigen::Success || closing.info() != Eigen::Success)
        throw std::invalid_argument("beam: the mass matrix is not positive definite");
    const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(s.dofs(), s.dofs());
    open_f_ = h * mass.solve(identity);
    open_u_ = open_f_ * s.stiffness;
    open_v_ = open_f_ * damping_;
    close_f_ = h * closing.solve(identity);
    close_u_ = close_f_ * s.stiffness;
    close_v_ = closing.solve(s.mass);
}

void BeamStepper::step(BeamState& st, const Eigen::VectorXd& loads, int count) const {
    const Eigen::VectorXd open_load = open_f_ * loads, close_load = close_f_ * loads;
    Eigen::VectorXd v_half(st.v.size());
    for (int k = 0; k < count; ++k) {
        // half kick with the damping at v(t), drift, then the closing half kick
        // implicit in the damping only: (M + h C) v(t + dt) = M v_half + h (f - K u)
        v_half.noalias() = st.v + open_load;
        v_half.noalias() -= open_u_ * st.u;
        v_half.noalias() -= open_v_ * st.v;
        st.u += step_s_ * v_half;
        st.v.noalias() = close_v_ * v_half;
        st.v += close_load;
        st.v.noalias() -= close_u_ * st.u;
    }
}

}  // namespace snowdem::solver::flex
