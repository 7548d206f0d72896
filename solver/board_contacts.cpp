#include "board_contacts.h"

#include "board_box.h"
#include "edge_control.h"
#include "flex/bent_board.h"

#include <algorithm>
#include <cmath>

namespace snowdem::solver {

using Eigen::Vector3d;
using V3Map = Eigen::Map<Vector3d>;
using V3CMap = Eigen::Map<const Vector3d>;

namespace {

// A contact whose body-frame normal is within 45 deg of the base's counts
// as the base's; the others as the edge's (or the nose's and tail's rims).
constexpr double kBaseNormalCosine = 0.70710678118654752;

// The reach the candidates' box is grown by for the bend now: the bend's
// bound plus a skin of slack, so a bending board does not refresh them at
// every step.
double bend_allowance_m(const DemConfig& cfg, const flex::FlexBody& f) { return flex::bend_reach_m(f) + cfg.skin_m; }

}  // namespace

// Particles within reach of the board: its body-frame box grown by the
// particle's radius and twice the skin (and the bend's allowance). The list
// stays valid while the board's displacement plus the particles' (bounded via
// the neighbour list's reference, see update_neighbors) stays below 2 skins.
void refresh_board_candidates(const DemConfig& cfg, DemState& s, double particles_moved_m) {
    BoardBody& b = *s.board;
    const Particles& p = s.particles;
    std::vector<std::uint32_t> next;
    double reach_m = 2 * cfg.skin_m;
    if (b.flex) {
        b.flex->reach_at_build_m = bend_allowance_m(cfg, *b.flex);
        reach_m += b.flex->reach_at_build_m;
    }
    const BoardBox box(b.shape, b.state, p.largest_radius_m() + reach_m);
    for (std::uint32_t i = 0; i < p.size(); ++i) {
        if (p.flag[i] == kLost) continue;
        if (box.contains(&p.position_m[3 * i], p.radius_m[i] + reach_m)) next.push_back(i);
    }
    // hand springs over (both lists ascending)
    std::vector<double> spring(3 * next.size(), 0.0);
    for (std::size_t a = 0, k = 0; k < next.size(); ++k) {
        while (a < b.candidates.size() && b.candidates[a] < next[k]) ++a;
        if (a < b.candidates.size() && b.candidates[a] == next[k])
            for (int c = 0; c < 3; ++c) spring[3 * k + c] = b.spring_m[3 * a + c];
    }
    b.candidates.swap(next);
    b.spring_m.swap(spring);
    b.at_list_build = b.state;
    b.particles_moved_at_build_m = particles_moved_m;
}

double board_displacement(const DemConfig&, const BoardBody& b) {
    const double angle = b.state.attitude.angularDistance(b.at_list_build.attitude);
    const double rigid_m = (b.state.position_m - b.at_list_build.position_m).norm() + angle * b.shape.bounding_radius();
    // the bent surface lies within bend_reach_m of the unbent board, and the
    // box allowed reach_at_build_m for it
    if (b.flex) return rigid_m + (flex::bend_reach_m(*b.flex) - b.flex->reach_at_build_m);
    return rigid_m;
}

void board_forces(const DemConfig& cfg, DemState& s) {
    BoardBody& b = *s.board;
    Particles& p = s.particles;
    const Eigen::Matrix3d r = b.state.attitude.toRotationMatrix();
    // the board's velocities predicted to the end of the step, like the particles'
    const Vector3d velocity = b.state.velocity_m_s + b.predicted_dv_m_s;
    RigidBodyState predicted = b.state;
    predicted.angular_momentum += b.predicted_dl;
    const Vector3d omega = angular_velocity(b.props, predicted);
    b.snow_force_N.setZero();
    b.snow_torque_Nm.setZero();
    b.contacts = 0;
    b.particle_load.assign(6 * b.candidates.size(), 0.0);
    b.profile_base_N.assign(kProfileBins, 0.0);
    b.profile_edge_N.assign(kProfileBins, 0.0);
    const double length_m = b.shape.design().length_m;
    flex::FlexBody* flex = b.flex ? &*b.flex : nullptr;
    if (flex) flex->contact_loads.setZero();
    // the bent surface lies within the bend's allowance of the unbent one:
    // a particle further than that from the rigid shape cannot touch it
    const double bend_allowance = flex ? bend_allowance_m(cfg, *flex) : 0.0;
    for (std::size_t k = 0; k < b.candidates.size(); ++k) {
        const std::uint32_t i = b.candidates[k];
        V3Map spring(&b.spring_m[3 * k]);
        if (p.flag[i] == kLost) {
            spring.setZero();
            continue;
        }
        const Vector3d xi = V3CMap(&p.position_m[3 * i]);
        const Vector3d local = r.transpose() * (xi - b.state.position_m);
        const double ri = p.radius_m[i];
        SurfaceQuery q = b.shape.query(local);
        if (flex && q.distance_m < ri + bend_allowance)
            q = flex::bent_query(b.shape, flex->model->system, flex->beam.u, local);
        if (q.distance_m >= ri) {
            spring.setZero();
            continue;
        }
        ++b.contacts;
        ContactGeometry g;
        g.normal = r * q.normal;  // from the board towards the particle
        g.overlap_m = ri - q.distance_m;
        const Vector3d arm = r * q.closest;  // board centre -> contact point
        const Vector3d v_particle = V3CMap(&p.velocity_m_s[3 * i]) +
                                    V3CMap(&p.angular_velocity_rad_s[3 * i]).cross(-ri * g.normal);
        Vector3d v_board = velocity + omega.cross(arm);
        if (flex) v_board += r * flex::bend_velocity(*flex, q.closest);  // the surface's own bending
        g.relative_velocity = v_particle - v_board;
        // the board is a rigid wall for the particle: m* = the particle's mass
        g.effective_mass_kg = p.mass_kg[i];
        Vector3d xi_spring = spring;
        const ContactForce cf = contact_force(g, cfg.board, cfg.dt_s, xi_spring);
        spring = xi_spring;
        const Vector3d force = cf.normal_N + cf.tangential_N;
        if (p.flag[i] == kMobile) {
            V3Map(&b.particle_load[6 * k]) = force;
            V3Map(&b.particle_load[6 * k + 3]) = (-ri * g.normal).cross(cf.tangential_N);
        }
        b.snow_force_N -= force;
        b.snow_torque_Nm += arm.cross(-force);
        // the normal force along the length, base or edge
        const int bin = std::clamp(static_cast<int>(std::floor((q.closest.x() / length_m + 0.5) * kProfileBins)), 0,
                                   kProfileBins - 1);
        (std::abs(q.normal.z()) >= kBaseNormalCosine ? b.profile_base_N : b.profile_edge_N)[bin] += cf.normal_N.norm();
        if (flex) flex::add_contact_load(flex->model->system, flex->beam.u, q.closest, r.transpose() * -force,
                                         flex->contact_loads);
    }
    if (b.rider) {
        // the rider's load at its centre of mass, leaning for the controller's roll torque
        const Vector3d asked_Nm = edge_control_torque_Nm(b.edge_control, b.edge_memory, b.props, b.state, s.t_s);
        set_rider_load(*b.rider, b.state, b.snow_force_N, b.props.mass_kg, (r.transpose() * asked_Nm).x());
    }
    if (flex && b.rider) {
        // through the bindings, with its moment about them and the torque program's roll
        const Vector3d arm_body = r.transpose() * (b.rider->position_m - b.state.position_m) - b.rider->hinge_body_m;
        flex::set_beam_loads(*flex, flex::leg_binding_loads(*flex->model, r.transpose() * b.rider->force_N, arm_body,
                                                            load_torque(b.loads, s.t_s).x()));
    } else if (flex) {
        // the rider's roll torque reaches the board through the bindings
        const Vector3d rider_torque_body = load_torque(b.loads, s.t_s) +
            b.state.attitude.conjugate() * edge_control_torque_Nm(b.edge_control, b.edge_memory, b.props, b.state, s.t_s);
        flex::set_beam_loads(*flex, r.transpose() * b.snow_force_N, rider_torque_body);
    }
}

}  // namespace snowdem::solver
