// The rider's edge-angle controller: the angle and its rate, the target's
// ramp, the torque's sign and clamp, and the angle held on snow.
#include "board_scene.h"
#include "solver/board_run.h"
#include "solver/edge_control.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

using namespace snowdem;
using Eigen::AngleAxisd;
using Eigen::Quaterniond;
using Eigen::Vector3d;

namespace {

constexpr double kDeg = std::numbers::pi / 180;

// An attitude with yaw psi, then roll about the board's own x by -phi (the +y edge down by phi).
Quaterniond edged(double yaw_rad, double edge_rad) {
    return Quaterniond(AngleAxisd(yaw_rad, Vector3d::UnitZ()) * AngleAxisd(-edge_rad, Vector3d::UnitX()));
}

solver::EdgeControl on(double target_deg) {
    solver::EdgeControl c;
    c.enabled = true;
    c.target_edge_angle_deg = target_deg;
    return c;
}

}  // namespace

TEST(EdgeControl, EdgeAngleIsTheRollOfTheYAxisAtAnyHeading) {
    for (double yaw : {0.0, 0.7, -2.0})
        for (double edge : {-40.0, 0.0, 12.0, 55.0})
            EXPECT_NEAR(solver::edge_angle_rad(edged(yaw, edge * kDeg)), edge * kDeg, 1e-12) << yaw << " " << edge;
}

// phi' against a central difference of phi along the rotation by omega.
TEST(EdgeControl, EdgeAngleRateMatchesTheAngleItsRotationGives) {
    const Quaterniond q = edged(0.4, 20 * kDeg) * Quaterniond(AngleAxisd(0.1, Vector3d::UnitY()));
    for (const Vector3d& omega : {Vector3d(3, 0, 0), Vector3d(0.5, -2, 1), Vector3d(0, 0, 4)}) {
        const double h = 1e-6;
        const auto turned = [&](double t) {
            const double a = omega.norm() * t;
            return Quaterniond(AngleAxisd(a, omega.normalized())) * q;
        };
        const double numeric = (solver::edge_angle_rad(turned(h)) - solver::edge_angle_rad(turned(-h))) / (2 * h);
        EXPECT_NEAR(solver::edge_angle_rate_rad_s(q, omega), numeric, 1e-6);
    }
}

TEST(EdgeControl, TargetRampsFromZeroAtStartToTheAngle) {
    solver::EdgeControl c = on(30);
    c.start_s = 0.1;
    c.ramp_s = 0.2;
    EXPECT_EQ(solver::edge_angle_target_rad(c, 0.05), 0.0);
    EXPECT_NEAR(solver::edge_angle_target_rad(c, 0.2), 15 * kDeg, 1e-12);
    EXPECT_NEAR(solver::edge_angle_target_rad(c, 0.3), 30 * kDeg, 1e-12);
    EXPECT_NEAR(solver::edge_angle_target_rad(c, 5.0), 30 * kDeg, 1e-12);
    c.ramp_s = 0;
    EXPECT_NEAR(solver::edge_angle_target_rad(c, 0.1), 30 * kDeg, 1e-12);
}

// Below the target the torque raises the edge (negative about the board's x),
// in proportion to the error; past the clamp it is the clamp; off, nothing.
TEST(EdgeControl, TorqueRaisesTheEdgeTowardsTheTargetAndIsClamped) {
    solver::RigidBodyProps props;
    solver::RigidBodyState st;
    st.attitude = edged(0.3, 10 * kDeg);
    solver::EdgeControl c = on(20);
    c.ramp_s = 0;
    const Vector3d tq = solver::edge_control_torque_Nm(c, {}, props, st, 1.0);
    const Vector3d board_frame = st.attitude.conjugate() * tq;
    EXPECT_NEAR(board_frame.x(), -c.stiffness_Nm_per_rad * 10 * kDeg, 1e-9);
    EXPECT_NEAR(board_frame.tail<2>().norm(), 0, 1e-12);
    c.target_edge_angle_deg = 0;  // above the target: lowered
    EXPECT_NEAR((st.attitude.conjugate() * solver::edge_control_torque_Nm(c, {}, props, st, 1.0)).x(),
                c.stiffness_Nm_per_rad * 10 * kDeg, 1e-9);
    c.target_edge_angle_deg = 80;
    c.max_torque_Nm = 50;
    EXPECT_NEAR((st.attitude.conjugate() * solver::edge_control_torque_Nm(c, {}, props, st, 1.0)).x(), -50, 1e-12);
    // the rate term opposes the edge's motion: rolling the edge up (phi' > 0) lowers the torque's push
    c = on(10);
    c.ramp_s = 0;
    set_angular_velocity(props, st, st.attitude * Vector3d(-2.0, 0, 0));
    EXPECT_NEAR((st.attitude.conjugate() * solver::edge_control_torque_Nm(c, {}, props, st, 1.0)).x(),
                c.damping_Nm_s_per_rad * solver::edge_angle_rate_rad_s(st.attitude, angular_velocity(props, st)),
                1e-9);
    c.enabled = false;
    EXPECT_EQ(solver::edge_control_torque_Nm(c, {}, props, st, 1.0), Vector3d::Zero());
}

// The integral adds error x dt each step and pushes in proportion to it; its
// term stops at the clamp (no wind-up).
TEST(EdgeControl, IntegralAccumulatesTheErrorAndStopsAtTheClamp) {
    solver::RigidBodyProps props;
    solver::RigidBodyState st;
    st.attitude = edged(0, 10 * kDeg);
    solver::EdgeControl c = on(20);
    c.ramp_s = 0;
    c.stiffness_Nm_per_rad = 0;
    c.integral_Nm_per_rad_s = 1000;
    c.max_torque_Nm = 1e9;
    solver::EdgeControlState memory;
    for (int k = 0; k < 100; ++k) solver::advance_edge_control(c, memory, st.attitude, 1.0, 1e-3);
    EXPECT_NEAR(memory.error_integral_rad_s, 0.1 * 10 * kDeg, 1e-12);
    EXPECT_NEAR((st.attitude.conjugate() * solver::edge_control_torque_Nm(c, memory, props, st, 1.0)).x(),
                -1000 * 0.1 * 10 * kDeg, 1e-9);
    c.max_torque_Nm = 5;
    for (int k = 0; k < 1000; ++k) solver::advance_edge_control(c, memory, st.attitude, 1.0, 1e-3);
    EXPECT_NEAR(memory.error_integral_rad_s, 5.0 / 1000, 1e-15);
}

// On snow, with no open-loop roll torque, the controller brings the small
// board to its target after the ramp and holds it there (mean within half a
// degree, every sample within 1.5 degrees), where the open loop alone leaves
// it nearly flat.
TEST(EdgeControl, HoldsTheTargetEdgeAngleOnSnow) {
    const solver::SnowBed& bed = test::board_scene_bed();
    solver::Study study = test::small_board_on_scene_bed(0.25);
    study.run.torques = {};
    struct Held {
        double mean_deg = 0, min_deg = 1e9, max_deg = -1e9;
    };
    const auto edge_after = [&](const solver::Study& s, double t0_s) {
        const auto r = solver::run_board(s, s.boards[0], bed, 0);
        Held h;
        int n = 0;
        for (const auto& sample : r.samples) {
            if (sample.t_s < t0_s) continue;
            const double deg = sample.edge_angle_rad / kDeg;
            h.mean_deg += deg, ++n;
            h.min_deg = std::min(h.min_deg, deg), h.max_deg = std::max(h.max_deg, deg);
        }
        h.mean_deg /= n;
        return h;
    };
    EXPECT_LT(std::abs(edge_after(study, 0.1).mean_deg), 3.0);
    study.run.edge_control = on(20);
    study.run.edge_control.ramp_s = 0.05;
    study.run.edge_control.stiffness_Nm_per_rad = 1000;
    study.run.edge_control.damping_Nm_s_per_rad = 5;  // near critical for the small board's roll inertia
    study.run.edge_control.integral_Nm_per_rad_s = 30000;
    const Held held = edge_after(study, 0.1);
    EXPECT_NEAR(held.mean_deg, 20.0, 0.5);
    EXPECT_GT(held.min_deg, 18.5);
    EXPECT_LT(held.max_deg, 21.5);
}
