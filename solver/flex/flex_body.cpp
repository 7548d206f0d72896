#include "flex_body.h"

#include "beam_stability.h"
#include "bent_board.h"
#include "board_beam.h"
#include "rigid_modes.h"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <tuple>

namespace snowdem::solver::flex {

std::shared_ptr<const FlexModel> make_flex_model(const BoardDesign& design, double dt_s) {
    BeamSystem system = assemble_beam(board_beam(design), design.flex.elements);
    const BeamDamping damping = board_damping(design, system);
    const int sub_steps = beam_sub_steps(dt_s, critical_step_s(highest_frequency_rad_s(system)));
    BeamStepper stepper(system, damping, dt_s / sub_steps);
    auto m = std::make_shared<FlexModel>(FlexModel{std::move(system), std::move(stepper)});
    m->sub_steps = sub_steps;
    std::tie(m->state_map, m->load_map) = composed_steps(m->stepper, m->system.dofs(), sub_steps);
    m->rigid = rigid_modes(m->system);
    m->mass_rigid = m->system.mass * m->rigid;
    m->rigid_mass_inverse = (m->rigid.transpose() * m->mass_rigid).inverse();
    const double half_stance = design.stance_width_m / 2;
    m->binding_x_m = {-design.stance_setback_m - half_stance, -design.stance_setback_m + half_stance};
    m->rider_share = design.rider_mass_kg / (design.board_mass_kg + design.rider_mass_kg);
    m->binding_height_m = design.thickness_m / 2;
    m->chord_half_m = design.effective_edge_m / 2;
    for (const double z0 : m->system.properties.camber_m.value) m->largest_camber_m = std::max(m->largest_camber_m, std::abs(z0));
    m->tip_height_m = design.thickness_m / 2 + design.kick_height_m;
    m->section_radius_m = std::hypot(design.width_m / 2, m->tip_height_m);
    return m;
}

FlexBody flex_at_rest(std::shared_ptr<const FlexModel> model) {
    FlexBody b;
    b.beam = beam_at_rest(model->system);
    b.contact_loads = Eigen::VectorXd::Zero(model->system.dofs());
    b.loads = Eigen::VectorXd::Zero(model->system.dofs());
    b.model = std::move(model);
    return b;
}

void set_beam_loads(FlexBody& b, const BindingLoads& rider) {
    const FlexModel& m = *b.model;
    Eigen::VectorXd f = b.contact_loads;
    for (int k = 0; k < 2; ++k) {
        const double x = m.binding_x_m[k];
        const double axis_m = beam_point(m.system, b.beam.u, x).base_height_m;
        add_contact_load(m.system, b.beam.u, Eigen::Vector3d(x, 0, axis_m + m.binding_height_m), rider.force_N[k], f);
        add_point_load(m.system, x, 0, rider.roll_torque_Nm[k], f);
    }
    // f_e = f - M R (R^T M R)^-1 R^T f: the rigid resultants are the body's
    b.loads = f - m.mass_rigid * (m.rigid_mass_inverse * (m.rigid.transpose() * f));
}

void set_beam_loads(FlexBody& b, const Eigen::Vector3d& snow_force_body_N, const Eigen::Vector3d& rider_torque_body_Nm) {
    // the rider moves with the body: the bindings push it with m_r a - m_r g,
    // and a = (F_snow + m g) / m, so it pushes them with -(m_r / m) F_snow
    const Eigen::Vector3d rider_N = -b.model->rider_share * snow_force_body_N;
    BindingLoads rider;
    for (int k = 0; k < 2; ++k) {
        rider.force_N[k] = 0.5 * rider_N;
        rider.roll_torque_Nm[k] = 0.5 * rider_torque_body_Nm.x();
    }
    set_beam_loads(b, rider);
}

BindingLoads leg_binding_loads(const FlexModel& m, const Eigen::Vector3d& force_body_N, const Eigen::Vector3d& arm_m,
                               double roll_torque_Nm) {
    const Eigen::Vector3d moment_Nm = arm_m.cross(force_body_N);
    // normal forces f_t = M_y / s, f_n = -M_y / s: -x_t f_t - x_n f_n = M_y
    const double couple_N = moment_Nm.y() / (m.binding_x_m[1] - m.binding_x_m[0]);
    BindingLoads rider;
    rider.force_N = {0.5 * force_body_N + Eigen::Vector3d(0, 0, couple_N),
                     0.5 * force_body_N - Eigen::Vector3d(0, 0, couple_N)};
    rider.roll_torque_Nm = {0.5 * (moment_Nm.x() + roll_torque_Nm), 0.5 * (moment_Nm.x() + roll_torque_Nm)};
    return rider;
}

std::pair<Eigen::MatrixXd, Eigen::MatrixXd> composed_steps(const BeamStepper& stepper, int n, int count) {
    // one step's A and B, column by column: the step of a unit state, of a unit load
    Eigen::MatrixXd a(2 * n, 2 * n), b(2 * n, n);
    const Eigen::VectorXd no_load = Eigen::VectorXd::Zero(n);
    for (int j = 0; j < 2 * n; ++j) {
        BeamState st{Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n)};
        (j < n ? st.u : st.v)[j % n] = 1;
        stepper.step(st, no_load, 1);
        a.col(j) << st.u, st.v;
    }
    for (int j = 0; j < n; ++j) {
        BeamState st{Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n)};
        stepper.step(st, Eigen::VectorXd::Unit(n, j), 1);
        b.col(j) << st.u, st.v;
    }
    // m steps are (P_m, Q_m) = (A^m, sum_{j<m} A^j B), and m1 then m2 steps
    // are (P_2 P_1, P_2 Q_1 + Q_2): by the bits of count, as a power is taken
    Eigen::MatrixXd power = Eigen::MatrixXd::Identity(2 * n, 2 * n), sum = Eigen::MatrixXd::Zero(2 * n, n);
    for (int bits = count; bits > 0; bits >>= 1) {
        if (bits & 1) {
            sum = a * sum + b;
            power = a * power;
        }
        if (bits > 1) {
            b = a * b + b;
            a = a * a;
        }
    }
    return {power, sum};
}

void advance_beam(FlexBody& b) {
    const FlexModel& m = *b.model;
    const int n = m.system.dofs();
    Eigen::VectorXd x(2 * n);
    x << b.beam.u, b.beam.v;
    Eigen::VectorXd next = m.load_map * b.loads;
    next.noalias() += m.state_map * x;
    b.beam.u = next.head(n);
    b.beam.v = next.tail(n);
}

Eigen::Vector3d bend_velocity(const FlexBody& b, const Eigen::Vector3d& p) {
    const FlexModel& m = *b.model;
    // the rates interpolate as the coordinates do
    const BeamPoint rate = beam_point(m.system, b.beam.v, p.x());
    const double axis_m = beam_point(m.system, b.beam.u, p.x()).base_height_m;
    // the twist rate about the section's axis: omega_x x (0, y, z - axis)
    return {0.0, -rate.twist_rad * (p.z() - axis_m), rate.deflection_m + rate.twist_rad * p.y()};
}

double bend_reach_m(const FlexBody& b) {
    const FlexModel& m = *b.model;
    const BeamSystem& s = m.system;
    double w = 0, slope = 0, twist = 0;
    for (int i = 0; i < s.nodes(); ++i) {
        w = std::max(w, std::abs(b.beam.u[s.deflection_dof(i)]));
        slope = std::max(slope, std::abs(b.beam.u[s.slope_dof(i)]));
        twist = std::max(twist, std::abs(b.beam.u[s.twist_dof(i)]));
    }
    return m.largest_camber_m + w + 8.0 / 27.0 * s.element_length_m() * slope + twist * m.section_radius_m +
           slope * m.tip_height_m;
}

BoardBend board_bend(const FlexBody& b) {
    const BeamSystem& s = b.model->system;
    const double c = b.model->chord_half_m;
    const BeamPoint tail = beam_point(s, b.beam.u, -c), centre = beam_point(s, b.beam.u, 0.0),
                    nose = beam_point(s, b.beam.u, c);
    return {centre.deflection_m - 0.5 * (tail.deflection_m + nose.deflection_m), nose.twist_rad - tail.twist_rad};
}

}  // namespace snowdem::solver::flex
