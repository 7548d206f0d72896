#include "flex_body.h"

#include "beam_stability.h"
#include "bent_board.h"
#include "board_beam.h"
#include "rigid_modes.h"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>

namespace snowdem::solver::flex {

std::shared_ptr<const FlexModel> make_flex_model(const BoardDesign& design, double dt_s) {
    BeamSystem system = assemble_beam(board_beam(design), design.flex.elements);
    const BeamDamping damping = board_damping(design, system);
    const int sub_steps = beam_sub_steps(dt_s, critical_step_s(highest_frequency_rad_s(system)));
    BeamStepper stepper(system, damping, dt_s / sub_steps);
    auto m = std::make_shared<FlexModel>(FlexModel{std::move(system), std::move(stepper)});
    m->sub_steps = sub_steps;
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

void set_beam_loads(FlexBody& b, const Eigen::Vector3d& snow_force_body_N, const Eigen::Vector3d& rider_torque_body_Nm) {
    const FlexModel& m = *b.model;
    Eigen::VectorXd f = b.contact_loads;
    // the rider moves with the body: the bindings push it with m_r a - m_r g,
    // and a = (F_snow + m g) / m, so it pushes them with -(m_r / m) F_snow
    const Eigen::Vector3d rider_N = -m.rider_share * snow_force_body_N;
    for (const double x : m.binding_x_m) {
        const double axis_m = beam_point(m.system, b.beam.u, x).base_height_m;
        add_contact_load(m.system, b.beam.u, Eigen::Vector3d(x, 0, axis_m + m.binding_height_m), 0.5 * rider_N, f);
        add_point_load(m.system, x, 0, 0.5 * rider_torque_body_Nm.x(), f);
    }
    // f_e = f - M R (R^T M R)^-1 R^T f: the rigid resultants are the body's
    b.loads = f - m.mass_rigid * (m.rigid_mass_inverse * (m.rigid.transpose() * f));
}

void advance_beam(FlexBody& b) { b.model->stepper.step(b.beam, b.loads, b.model->sub_steps); }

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
