// The bent board's surface and its contact loads: the rigid shape when
// unbent, the surface carried by a deflection and turned by a twist, and
// loads that do the force's virtual work.
#include "solver/flex/bent_board.h"
#include "solver/flex/beam_stability.h"
#include "solver/flex/board_beam.h"
#include "solver/flex/rigid_modes.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace snowdem::solver::flex {
namespace {

struct Bench {
    BoardDesign design;
    BoardShape shape{design};
    BeamSystem system = assemble_beam(board_beam(design));
};

// points below, above and beside the board, near nose, waist and tail
std::vector<Eigen::Vector3d> probe_points() {
    return {{0.0, 0.0, -0.012}, {0.3, 0.1, -0.006}, {-0.55, -0.12, 0.008}, {0.1, 0.16, 0.0},
            {0.68, 0.02, 0.02}, {-0.2, -0.149, -0.0052}};
}

TEST(FlexBentBoard, UnbentIsTheRigidShape) {
    const Bench b;
    const Eigen::VectorXd u = Eigen::VectorXd::Zero(b.system.dofs());
    for (const Eigen::Vector3d& p : probe_points()) {
        const SurfaceQuery rigid = b.shape.query(p), bent = bent_query(b.shape, b.system, u, p);
        EXPECT_EQ(bent.distance_m, rigid.distance_m);
        EXPECT_EQ(bent.closest, rigid.closest);
        EXPECT_NEAR((bent.normal - rigid.normal).norm(), 0.0, 1e-15);
    }
}

// a uniform deflection w0 lifts the whole surface by w0
TEST(FlexBentBoard, UniformDeflectionLiftsTheSurface) {
    const Bench b;
    Eigen::VectorXd u = Eigen::VectorXd::Zero(b.system.dofs());
    for (int i = 0; i < b.system.nodes(); ++i) u[b.system.deflection_dof(i)] = 0.004;
    for (const Eigen::Vector3d& p : probe_points()) {
        const SurfaceQuery rigid = b.shape.query(p - Eigen::Vector3d(0, 0, 0.004));
        const SurfaceQuery bent = bent_query(b.shape, b.system, u, p);
        EXPECT_NEAR(bent.distance_m, rigid.distance_m, 1e-15);
        EXPECT_NEAR((bent.closest - rigid.closest - Eigen::Vector3d(0, 0, 0.004)).norm(), 0.0, 1e-15);
        EXPECT_NEAR((bent.normal - rigid.normal).norm(), 0.0, 1e-15);
    }
}

// a uniform twist phi turns the sections about x: the base's normal under
// the waist is -z turned by phi, a point turned with the board keeps its distance
TEST(FlexBentBoard, UniformTwistTurnsTheSections) {
    const Bench b;
    const double phi = 0.05;
    Eigen::VectorXd u = Eigen::VectorXd::Zero(b.system.dofs());
    for (int i = 0; i < b.system.nodes(); ++i) u[b.system.twist_dof(i)] = phi;
    const Eigen::Matrix3d turn = Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitX()).toRotationMatrix();
    for (const Eigen::Vector3d& p : probe_points()) {
        const SurfaceQuery rigid = b.shape.query(p), bent = bent_query(b.shape, b.system, u, turn * p);
        EXPECT_NEAR(bent.distance_m, rigid.distance_m, 1e-15);
        EXPECT_NEAR((bent.closest - turn * rigid.closest).norm(), 0.0, 1e-15);
        EXPECT_NEAR((bent.normal - turn * rigid.normal).norm(), 0.0, 1e-15);
    }
}

// a steady slope theta (a pitched straight beam, w = theta x) tilts the base's
// normal to (-theta, 0, -1) normalised: the first-order map of a rigid pitch
TEST(FlexBentBoard, SlopeTiltsTheBase) {
    const Bench b;
    const double theta = 0.01;
    Eigen::VectorXd u = Eigen::VectorXd::Zero(b.system.dofs());
    for (int i = 0; i < b.system.nodes(); ++i) {
        u[b.system.deflection_dof(i)] = theta * b.system.node_x_m[i];
        u[b.system.slope_dof(i)] = theta;
    }
    const SurfaceQuery q = bent_query(b.shape, b.system, u, Eigen::Vector3d(0.2, 0.0, 0.2 * theta - 0.02));
    const Eigen::Vector3d expected = Eigen::Vector3d(theta, 0, -1).normalized();
    EXPECT_NEAR((q.normal - expected).norm(), 0.0, 1e-12);
    // below the base by 0.02 - t/2 across the tilted section, to first order
    EXPECT_NEAR(q.distance_m, 0.02 - b.design.thickness_m / 2, 0.02 * theta * theta);
}

// the loads do the force's virtual work: f . du equals F . (the material
// point's displacement), dw(x) along z and dphi x (r - axis)
TEST(FlexBentBoard, ContactLoadsDoTheForcesVirtualWork) {
    const Bench b;
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> spread(-1, 1);
    Eigen::VectorXd u(b.system.dofs()), du(b.system.dofs());
    for (int d = 0; d < b.system.dofs(); ++d) {
        u[d] = 0.002 * spread(rng);
        du[d] = spread(rng);
    }
    const Eigen::Vector3d point(0.37, -0.11, -0.004), force(3.0, -40.0, 250.0);
    Eigen::VectorXd loads = Eigen::VectorXd::Zero(b.system.dofs());
    add_contact_load(b.system, u, point, force, loads);
    const BeamPoint at = beam_point(b.system, u, point.x()), virtual_at = beam_point(b.system, du, point.x());
    const Eigen::Vector3d arm(0, point.y(), point.z() - at.base_height_m);
    const Eigen::Vector3d moved =
        virtual_at.deflection_m * Eigen::Vector3d::UnitZ() + virtual_at.twist_rad * Eigen::Vector3d::UnitX().cross(arm);
    EXPECT_NEAR(loads.dot(du), force.dot(moved), 1e-9 * force.norm());
}

// mean axes: the elastic part of a contact's loads has no rigid resultant,
// and the beam it drives from rest gains no rigid momentum R^T M v
TEST(FlexBentBoard, ElasticLoadsLeaveTheRigidMotionToTheBody) {
    const Bench b;
    Eigen::VectorXd loads = Eigen::VectorXd::Zero(b.system.dofs());
    add_contact_load(b.system, Eigen::VectorXd::Zero(b.system.dofs()), Eigen::Vector3d(0.45, 0.14, -0.005),
                     Eigen::Vector3d(0, -30, 400), loads);
    const Eigen::MatrixXd r = rigid_modes(b.system);
    ASSERT_GT((r.transpose() * loads).norm(), 100.0);  // the contact pushes, pitches and rolls the board
    const Eigen::VectorXd elastic = elastic_loads(b.system, loads);
    EXPECT_LT((r.transpose() * elastic).norm(), 1e-12 * loads.norm());
    const BeamSystem& s = b.system;
    const double step_s = 1e-3 / beam_sub_steps(1e-3, critical_step_s(highest_frequency_rad_s(s)));
    const BeamStepper stepper(s, board_damping(b.design, s), step_s);
    BeamState st = beam_at_rest(s);
    stepper.step(st, elastic, 500);
    EXPECT_GT(st.v.norm(), 0.0);
    EXPECT_LT((r.transpose() * s.mass * st.v).norm(), 1e-12 * loads.norm() * 500 * step_s);
}

}  // namespace
}  // namespace snowdem::solver::flex
