#include "solver/rigid_body.h"

#include <gtest/gtest.h>

#include <cmath>

namespace snowdem {
namespace {

using Eigen::Vector3d;

solver::RigidBodyProps board_props() { return {63.3, Vector3d(0.02, 0.62, 0.65)}; }

void step(const solver::RigidBodyProps& p, solver::RigidBodyState& s, const Vector3d& torque, double dt) {
    solver::kick(p, s, Vector3d::Zero(), torque, dt / 2);
    solver::drift(p, s, dt);
    solver::kick(p, s, Vector3d::Zero(), torque, dt / 2);
}

TEST(RigidBody, TorqueFreeSpinConservesAngularMomentumAndEnergy) {
    const auto p = board_props();
    solver::RigidBodyState s;
    solver::set_angular_velocity(p, s, Vector3d(3.0, 0.5, 2.0));
    const Vector3d l0 = s.angular_momentum;
    const double e0 = solver::kinetic_energy(p, s);
    for (int k = 0; k < 100000; ++k) step(p, s, Vector3d::Zero(), 2e-5);
    EXPECT_LT((s.angular_momentum - l0).norm() / l0.norm(), 1e-8);
    EXPECT_NEAR(solver::kinetic_energy(p, s), e0, 1e-4 * e0);
    EXPECT_NEAR(s.attitude.norm(), 1.0, 1e-12);
}

TEST(RigidBody, SpinAboutTheIntermediateAxisFlips) {
    // I_xx < I_yy < I_zz: a spin about y with a small perturbation is unstable
    const auto p = board_props();
    solver::RigidBodyState s;
    solver::set_angular_velocity(p, s, Vector3d(0.01, 5.0, 0.01));
    const double dt = 1e-4;
    bool flipped = false;
    for (int k = 0; k < 200000 && !flipped; ++k) {
        step(p, s, Vector3d::Zero(), dt);
        const Vector3d body = s.attitude.conjugate() * solver::angular_velocity(p, s);
        flipped = body.y() < -4.0;
    }
    EXPECT_TRUE(flipped);
}

TEST(RigidBody, SpinAboutTheMajorAxisIsStable) {
    const auto p = board_props();
    solver::RigidBodyState s;
    solver::set_angular_velocity(p, s, Vector3d(0.01, 0.01, 5.0));
    for (int k = 0; k < 20000; ++k) step(p, s, Vector3d::Zero(), 1e-4);
    const Vector3d body = s.attitude.conjugate() * solver::angular_velocity(p, s);
    EXPECT_GT(body.z(), 4.99);
}

TEST(RigidBody, ConstantTorqueFromRestGivesTauTOverI) {
    const auto p = board_props();
    for (int axis = 0; axis < 3; ++axis) {
        solver::RigidBodyState s;
        Vector3d tau = Vector3d::Zero();
        tau[axis] = -30.0;
        const double dt = 2e-5;
        for (int k = 0; k < 1000; ++k) step(p, s, tau, dt);  // 0.02 s
        const Vector3d w = solver::angular_velocity(p, s);
        EXPECT_NEAR(w[axis], tau[axis] * 0.02 / p.inertia_kg_m2[axis], 1e-9 * std::abs(w[axis]));
        // rotation angle 1/2 alpha t^2 about the same axis
        const double angle = Eigen::AngleAxisd(s.attitude).angle();
        EXPECT_NEAR(angle, 0.5 * std::abs(tau[axis]) / p.inertia_kg_m2[axis] * 0.02 * 0.02, 1e-6);
    }
}

TEST(RigidBody, ConstantForceGivesUniformAcceleration) {
    const auto p = board_props();
    solver::RigidBodyState s;
    s.velocity_m_s = Vector3d(1, 0, 0);
    const Vector3d f(0, 63.3 * 2.0, 0);
    for (int k = 0; k < 1000; ++k) {
        solver::kick(p, s, f, Vector3d::Zero(), 0.5e-3);
        solver::drift(p, s, 1e-3);
        solver::kick(p, s, f, Vector3d::Zero(), 0.5e-3);
    }
    EXPECT_NEAR(s.position_m.x(), 1.0, 1e-12);
    EXPECT_NEAR(s.position_m.y(), 0.5 * 2.0 * 1.0, 1e-9);  // velocity Verlet is exact here
}

}  // namespace
}  // namespace snowdem
