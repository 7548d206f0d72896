// The parallel bond (solver/bonds/bond_law.h) property by property, against
// its closed forms, and two bonded spheres stepped by the DEM world.
#include "solver/bonds/bond_law.h"
#include "solver/bonds/bond_set.h"
#include "solver/time_step.h"
#include "test_scenes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace snowdem {
namespace {

using Eigen::Vector3d;

constexpr double kRadius = 0.01;  // m

solver::BondParams params(double zeta = 0) {
    solver::BondParams p;
    p.normal_stiffness_N_m3 = 1e9;
    p.shear_stiffness_N_m3 = 4e8;
    p.tensile_strength_Pa = 2e5;
    p.shear_strength_Pa = 3e5;
    p.radius_ratio = 0.5;
    p.damping_ratio = zeta;
    return p;
}

// Two spheres of kRadius along z, i above j, `distance_m` apart, at rest.
solver::BondGeometry geometry(double distance_m) {
    solver::BondGeometry g;
    g.normal = Vector3d(0, 0, 1);
    g.distance_m = distance_m;
    g.relative_velocity = Vector3d::Zero();
    g.relative_angular_velocity = Vector3d::Zero();
    g.radius_i_m = g.radius_j_m = kRadius;
    g.effective_mass_kg = 1e-3;
    return g;
}

solver::BondState fresh(double rest_m = 2 * kRadius) {
    solver::BondState s;
    s.i = 0, s.j = 1, s.rest_distance_m = rest_m;
    return s;
}

TEST(BondLaw, SectionIsTheCylindersOfRadiusLambdaTimesTheSmallerRadius) {
    const auto sec = solver::bond_section(params(), 0.012, kRadius);
    const double r = 0.5 * kRadius;
    EXPECT_DOUBLE_EQ(sec.radius_m, r);
    EXPECT_DOUBLE_EQ(sec.area_m2, std::numbers::pi * r * r);
    EXPECT_DOUBLE_EQ(sec.inertia_m4, std::numbers::pi * std::pow(r, 4) / 4);
    EXPECT_DOUBLE_EQ(sec.polar_inertia_m4, std::numbers::pi * std::pow(r, 4) / 2);
}

TEST(BondLaw, NormalSpringPullsBackInTensionAndPushesInCompression) {
    const auto p = params();
    const double area = solver::bond_section(p, kRadius, kRadius).area_m2;
    for (const double stretch : {1e-5, -1e-5, 5e-5}) {
        auto st = fresh();
        const auto f = solver::bond_force(geometry(2 * kRadius + stretch), p, 1e-5, st);
        // F_n = k A (L0 - L) along n, n from j to i
        EXPECT_NEAR(f.force_N.z(), -p.normal_stiffness_N_m3 * area * stretch, 1e-12);
        EXPECT_EQ(f.force_N.x(), 0);
        EXPECT_NEAR(f.tensile_stress_Pa, p.normal_stiffness_N_m3 * stretch, 1e-6);
        EXPECT_TRUE(f.torque_i_Nm.isZero());
    }
}

TEST(BondLaw, ShearSpringOpposesTheTangentialDisplacementWithItsTorques) {
    const auto p = params();
    const double area = solver::bond_section(p, kRadius, kRadius).area_m2;
    auto g = geometry(2 * kRadius);
    g.relative_velocity = Vector3d(0.01, 0, 0);
    const double dt = 1e-5;
    auto st = fresh();
    const auto f1 = solver::bond_force(g, p, dt, st);
    const auto f2 = solver::bond_force(g, p, dt, st);  // the spring keeps growing
    EXPECT_NEAR(f1.force_N.x(), -p.shear_stiffness_N_m3 * area * 0.01 * dt, 1e-12);
    EXPECT_NEAR(f2.force_N.x(), 2 * f1.force_N.x(), 1e-12);
    EXPECT_NEAR(f2.shear_stress_Pa, p.shear_stiffness_N_m3 * 0.01 * 2 * dt, 1e-6);
    // -r (n x F_s) on each sphere: n = z, F_s along -x -> torque along +y
    EXPECT_NEAR(f2.torque_i_Nm.y(), -kRadius * f2.force_N.x(), 1e-15);
    EXPECT_NEAR(f2.torque_j_Nm.y(), -kRadius * f2.force_N.x(), 1e-15);
}

TEST(BondLaw, BendingAndTwistMomentsFollowTheRelativeRotation) {
    const auto p = params();
    const auto sec = solver::bond_section(p, kRadius, kRadius);
    const double dt = 1e-5, w = 2.0;
    auto g = geometry(2 * kRadius);
    g.relative_angular_velocity = Vector3d(w, 0, 0);  // bending about x
    auto st = fresh();
    const auto bend = solver::bond_force(g, p, dt, st);
    const double m = p.normal_stiffness_N_m3 * sec.inertia_m4 * w * dt;  // M_s = k_n I theta
    EXPECT_NEAR(bend.torque_i_Nm.x(), -m, 1e-15);
    EXPECT_NEAR(bend.torque_j_Nm.x(), m, 1e-15);
    EXPECT_TRUE(bend.force_N.isZero());
    // sigma = |M| R / I
    EXPECT_NEAR(bend.tensile_stress_Pa, m * sec.radius_m / sec.inertia_m4, 1e-6);
    g.relative_angular_velocity = Vector3d(0, 0, w);  // twist about the axis
    auto st2 = fresh();
    const auto twist = solver::bond_force(g, p, dt, st2);
    const double mt = p.shear_stiffness_N_m3 * sec.polar_inertia_m4 * w * dt;  // M_n = k_s J theta
    EXPECT_NEAR(twist.torque_i_Nm.z(), -mt, 1e-15);
    EXPECT_NEAR(twist.shear_stress_Pa, mt * sec.radius_m / sec.polar_inertia_m4, 1e-6);
}

TEST(BondLaw, BreaksAtItsTensileStrengthAndNotBelow) {
    const auto p = params();
    const double at_strength = p.tensile_strength_Pa / p.normal_stiffness_N_m3;  // sigma = k (L - L0)
    auto below = fresh();
    EXPECT_FALSE(solver::bond_force(geometry(2 * kRadius + 0.999 * at_strength), p, 1e-5, below).broke);
    EXPECT_EQ(below.broken, 0u);
    auto above = fresh();
    const auto f = solver::bond_force(geometry(2 * kRadius + 1.001 * at_strength), p, 1e-5, above);
    EXPECT_TRUE(f.broke);
    EXPECT_EQ(above.broken, 1u);
    EXPECT_TRUE(f.force_N.isZero());
}

TEST(BondLaw, BreaksAtItsShearStrength) {
    const auto p = params();
    auto g = geometry(2 * kRadius);
    const double dt = 1e-5;
    // tau = k_s u / 1: u = v dt per step; the step where it reaches tau_c breaks it
    g.relative_velocity = Vector3d(0.1, 0, 0);
    const int steps_to_break = static_cast<int>(std::ceil(p.shear_strength_Pa / (p.shear_stiffness_N_m3 * 0.1 * dt)));
    auto st = fresh();
    int broke_at = -1;
    for (int k = 1; k <= steps_to_break + 5 && broke_at < 0; ++k)
        if (solver::bond_force(g, p, dt, st).broke) broke_at = k;
    EXPECT_NEAR(broke_at, steps_to_break, 1);  // the last increment's rounding
}

TEST(BondLaw, ABrokenBondNeverCarriesAgain) {
    const auto p = params();
    auto st = fresh();
    ASSERT_TRUE(solver::bond_force(geometry(2 * kRadius + 1e-3), p, 1e-5, st).broke);
    // back at its rest length, then compressed and stretched: nothing
    for (const double d : {2 * kRadius, 2 * kRadius - 1e-4, 2 * kRadius + 1e-5}) {
        const auto f = solver::bond_force(geometry(d), p, 1e-5, st);
        EXPECT_TRUE(f.force_N.isZero());
        EXPECT_FALSE(f.broke);
        EXPECT_EQ(st.broken, 1u);
    }
}

// Two free spheres bonded, pulled apart at +-v0, no gravity, no damping: the
// bond alone (the spheres do not overlap) makes a harmonic oscillator of
// m* = m/2: the stretch peaks at 2 v0 / omega after a quarter period,
// omega = sqrt(k A / m*). Velocity Verlet's error is O(dt^2): two steps.
double stretch_peak_error(double dt_fraction) {
    solver::SnowParams snow = test::snow(1.0);
    snow.bond_radius_ratio = 0.5;
    solver::DemConfig cfg = test::config(snow, dt_fraction);
    cfg.bond = solver::bond_params(snow);
    solver::DemState s;
    const double r = 0.01, v0 = 1e-3;
    test::add_sphere(s.particles, snow, Vector3d(0, 0, r), Vector3d(0, 0, v0), r);
    test::add_sphere(s.particles, snow, Vector3d(0, 0, -r), Vector3d(0, 0, -v0), r);
    s.bonds.bonds = solver::form_bonds(s.particles, 1e-4);
    EXPECT_EQ(s.bonds.bonds.size(), 1u);
    solver::dem_initialize(cfg, s);
    const double k = cfg.bond.normal_stiffness_N_m3 * solver::bond_section(cfg.bond, r, r).area_m2;
    const double m_eff = 0.5 * s.particles.mass_kg[0];
    const double omega = std::sqrt(k / m_eff);
    double peak = 0;
    const long steps = static_cast<long>(std::numbers::pi / omega / cfg.dt_s);  // half a period
    for (long n = 0; n < steps; ++n) {
        solver::dem_step(cfg, s);
        peak = std::max(peak, test::position(s.particles, 0).z() - test::position(s.particles, 1).z() - 2 * r);
    }
    EXPECT_EQ(s.bonds.broke_count, 0);
    return std::abs(peak / (2 * v0 / omega) - 1);
}

TEST(BondedPair, StretchOscillatesAsTheClosedForm) {
    const double coarse = stretch_peak_error(20), fine = stretch_peak_error(40);
    // the sampled peak misses the true one by O((omega dt)^2) = (2 pi / 20)^2 / 8 at most
    EXPECT_LT(coarse, 0.02);
    EXPECT_LT(fine, 0.006);
}

// Pulled apart fast, the pair breaks its bond and flies apart; pushed back
// together it bounces off by the contact law and nothing holds it.
TEST(BondedPair, BreaksUnderTensionAndDoesNotReform) {
    solver::SnowParams snow = test::snow(1.0);  // no dashpots: the bond's spring alone takes energy
    snow.bond_radius_ratio = 0.5;
    snow.bond_normal_stiffness_N_m3 = 1e9;
    snow.bond_tensile_strength_Pa = snow.bond_shear_strength_Pa = 2e5;
    solver::DemConfig cfg = test::config(snow, 20);
    cfg.bond = solver::bond_params(snow);
    solver::DemState s;
    const double r = 0.01, v0 = 3.0;  // the bond holds 1.6 mJ, 5 % of the 34 mJ
    test::add_sphere(s.particles, snow, Vector3d(0, 0, r), Vector3d(0, 0, v0), r);
    test::add_sphere(s.particles, snow, Vector3d(0, 0, -r), Vector3d(0, 0, -v0), r);
    s.bonds.bonds = solver::form_bonds(s.particles, 1e-4);
    solver::dem_initialize(cfg, s);
    for (int n = 0; n < 200; ++n) solver::dem_step(cfg, s);
    ASSERT_EQ(s.bonds.broke_count, 1);
    EXPECT_EQ(solver::intact_count(s.bonds.bonds), 0);
    const double v_apart = test::velocity(s.particles, 0).z() - test::velocity(s.particles, 1).z();
    // of 6 m/s: the spring holds k s^2 / 2 = 1.6 mJ at the strength's stretch s
    // = 0.2 mm, and the step that breaks it may overshoot by v dt = 0.1 mm:
    // 1.6-3.6 mJ of 34 mJ, so 5.67-5.86 m/s
    EXPECT_GT(v_apart, 5.6);
    EXPECT_LT(v_apart, 5.9);
    // send them back into each other: a contact, then apart again, free
    for (int i = 0; i < 2; ++i)
        for (int d = 0; d < 3; ++d) s.particles.velocity_m_s[3 * i + d] = 0;
    s.particles.velocity_m_s[2] = -1.0, s.particles.velocity_m_s[5] = 1.0;
    for (int n = 0; n < 4000; ++n) solver::dem_step(cfg, s);
    EXPECT_GT(test::velocity(s.particles, 0).z(), 0.1);  // bounced, and left
    EXPECT_LT(test::velocity(s.particles, 1).z(), -0.1);
    EXPECT_GT(test::position(s.particles, 0).z() - test::position(s.particles, 1).z(), 2 * r + 1e-3);
    EXPECT_EQ(s.bonds.broke_count, 1);
}

}  // namespace
}  // namespace snowdem
