// Chung & Ooi (2011) style single-particle benchmarks against a wall. The
// wall is a fixed sphere of 1000 m radius: flat to 1e-6 over the test's travel.
#include "solver/time_step.h"
#include "test_scenes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace snowdem {
namespace {

using Eigen::Vector3d;
constexpr double kWallRadius = 1000.0;
constexpr double kR = 0.01;

solver::DemState sphere_over_wall(const solver::SnowParams& s, Vector3d x, Vector3d v) {
    solver::DemState st;
    test::add_sphere(st.particles, s, Vector3d(0, 0, -kWallRadius), Vector3d::Zero(), kWallRadius, solver::kFixed);
    test::add_sphere(st.particles, s, x, v, kR);
    return st;
}

// Runs until the sphere has left the wall by 1 mm.
solver::DemState bounce(const solver::SnowParams& s, double dt_fraction, Vector3d v_in) {
    const solver::DemConfig cfg = test::config(s, dt_fraction);
    solver::DemState st = sphere_over_wall(s, Vector3d(0, 0, kR + 0.0005), v_in);
    solver::dem_initialize(cfg, st);
    for (int k = 0; k < 100000 && !(test::position(st.particles, 1).z() > kR + 0.001 && k > 10); ++k)
        solver::dem_step(cfg, st);
    return st;
}

TEST(WallImpact, NormalReboundMatchesHeadOnWithTheSameEffectiveMass) {
    // against a wall m* = m; e does not depend on m*, so the normal rebound
    // equals two-sphere collisions' (tested in contact_law_test); here 1 %
    const solver::SnowParams s = test::snow(0.5);
    const solver::DemState a = bounce(s, 20, Vector3d(0, 0, -1.0));
    const solver::DemState b = bounce(s, 50, Vector3d(0, 0, -1.0));
    const double e20 = test::velocity(a.particles, 1).z(), e50 = test::velocity(b.particles, 1).z();
    EXPECT_GT(e20, 0.5);
    EXPECT_NEAR(e20, e50, 0.01 * e50);
    EXPECT_NEAR(test::velocity(a.particles, 1).x(), 0, 1e-12);
}

TEST(WallImpact, ObliqueImpactInGrossSlidingFollowsCoulomb) {
    // gross sliding (tan theta > 7/2 mu (1 + e)): the tangential velocity
    // ratio is e_t = 1 - mu (1 + e_n) / tan theta, e_n the measured normal ratio
    const double mu = 0.3;
    const solver::SnowParams s = test::snow(0.5, mu);
    const double tan_theta = 8.0;  // 7/2 mu (1 + e) = 1.6
    for (double fraction : {20.0, 50.0}) {
        const Vector3d v_in(tan_theta * 0.5, 0, -0.5);
        const solver::DemState st = bounce(s, fraction, v_in);
        const Vector3d v_out = test::velocity(st.particles, 1);
        const double e_n = -v_out.z() / v_in.z();
        const double e_t = v_out.x() / v_in.x();
        EXPECT_NEAR(e_t, 1 - mu * (1 + e_n) / tan_theta, 0.02 * e_t) << "dt = t_c/" << fraction;
        // the spin it picked up: omega r = 5/2 (v_t,in - v_t,out) for a solid sphere
        EXPECT_NEAR(test::spin(st.particles, 1).y() * kR, 2.5 * (v_in.x() - v_out.x()), 0.02 * 2.5 * (v_in.x() - v_out.x()));
    }
}

TEST(WallImpact, SlidingSphereEndsRollingAtFiveSevenths) {
    // kinetic friction slows the centre and spins the sphere up until the
    // contact point sticks: v = 5/7 v0 for a solid sphere, reached at t = 2 v0 / (7 mu g)
    const double mu = 0.3, v0 = 1.0, g = 9.81;
    const solver::SnowParams s = test::snow(0.3, mu);
    solver::DemConfig cfg = test::config(s, 20);
    cfg.gravity_m_s2 = Vector3d(0, 0, -g);
    const double m = solver::sphere_mass(s, 2 * kR);
    solver::DemState st = sphere_over_wall(s, Vector3d(0, 0, kR - m * g / s.normal_stiffness_N_m), Vector3d(v0, 0, 0));
    solver::dem_initialize(cfg, st);
    const double t_roll = 2 * v0 / (7 * mu * g);
    while (st.t_s < 2 * t_roll) solver::dem_step(cfg, st);
    const Vector3d v = test::velocity(st.particles, 1), w = test::spin(st.particles, 1);
    EXPECT_NEAR(v.x(), 5.0 / 7.0 * v0, 0.01 * v0);
    EXPECT_NEAR(w.y() * kR, v.x(), 0.01 * v0);  // rolling: omega r = v
}

}  // namespace
}  // namespace snowdem
