#include "beam_stepper.h"

#include <Eigen/Cholesky>

#include <stdexcept>

namespace snowdem::solver::flex {

BeamState beam_at_rest(const BeamSystem& s) { return {Eigen::VectorXd::Zero(s.dofs()), Eigen::VectorXd::Zero(s.dofs())}; }

BeamStepper::BeamStepper(const BeamSystem& s, const BeamDamping& d, double step_s) : step_s_(step_s) {
    if (!(step_s > 0)) throw std::invalid_argument("beam: the step must be positive");
    damping_ = damping_matrix(s, d);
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
