// Head-on collisions against the closed-form linear spring-dashpot.
#include "solver/contact_law.h"
#include "solver/time_step.h"
#include "test_scenes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace snowdem {
namespace {

using Eigen::Vector3d;

/// Closed form of the clamped (no tension) linear spring-dashpot: overlap
/// delta(t) = v0/wd e^{-zeta w0 t} sin(wd t); the contact ends when the force
/// k delta + eta delta' first reaches zero. Returns {restitution, duration}.
std::pair<double, double> clamped_closed_form(double k, double m, double zeta) {
    const double w0 = std::sqrt(k / m), wd = w0 * std::sqrt(1 - zeta * zeta), eta = 2 * zeta * std::sqrt(m * k);
    auto delta = [&](double t) { return std::exp(-zeta * w0 * t) * std::sin(wd * t) / wd; };
    auto rate = [&](double t) { return std::exp(-zeta * w0 * t) * (std::cos(wd * t) - zeta * w0 / wd * std::sin(wd * t)); };
    auto force = [&](double t) { return k * delta(t) + eta * rate(t); };
    double lo = 0.5 * std::numbers::pi / wd, hi = std::numbers::pi / wd;  // force > 0 at lo, < 0 at hi
    for (int it = 0; it < 200; ++it) {
        const double mid = 0.5 * (lo + hi);
        (force(mid) > 0 ? lo : hi) = mid;
    }
    return {-rate(lo), lo};
}

struct Collision {
    double restitution, duration_s;
};

// Two equal spheres approach head-on at 0.5 m/s each; no gravity.
Collision collide(double e, double dt_fraction) {
    const solver::SnowParams s = test::snow(e);
    const solver::DemConfig cfg = test::config(s, dt_fraction);
    solver::DemState st;
    const double r = 0.01, v = 0.5;
    test::add_sphere(st.particles, s, {-r - 0.0005, 0, 0}, {v, 0, 0}, r);
    test::add_sphere(st.particles, s, {r + 0.0005, 0, 0}, {-v, 0, 0}, r);
    solver::dem_initialize(cfg, st);
    double in_contact_s = 0;
    for (int k = 0; k < 200000; ++k) {
        solver::dem_step(cfg, st);
        const double gap = (test::position(st.particles, 1) - test::position(st.particles, 0)).norm() - 2 * r;
        const bool pushing = std::abs(st.particles.force_N[0]) > 0;
        if (pushing) in_contact_s += cfg.dt_s;
        if (gap > 0.001) break;
    }
    const double v_rel = test::velocity(st.particles, 1).x() - test::velocity(st.particles, 0).x();
    return {v_rel / (2 * v), in_contact_s};
}

TEST(ContactLaw, DampingRatioFollowsRestitution) {
    EXPECT_DOUBLE_EQ(solver::damping_ratio_from_restitution(1.0), 0.0);
    // zeta = -ln e / sqrt(pi^2 + ln^2 e); e = 0.3 -> 0.3578
    EXPECT_NEAR(solver::damping_ratio_from_restitution(0.3), 0.35776, 1e-4);
    EXPECT_NEAR(solver::damping_ratio_from_restitution(std::exp(-std::numbers::pi)), 1 / std::sqrt(2.0), 1e-12);
}

class HeadOn : public ::testing::TestWithParam<double> {};

TEST_P(HeadOn, RestitutionConvergesToTheClampedClosedForm) {
    // The dashpot force jumps to eta v at the onset of contact, which an
    // explicit scheme resolves only to within a step: restitution is first
    // order in dt. At dt = t_c/200 it is within 1 % of the closed form; at the
    // production dt = t_c/20 within 8 % (measured: 7 % for e = 0.3).
    const double e = GetParam();
    const solver::SnowParams s = test::snow(e);
    const double m_star = 0.5 * solver::sphere_mass(s, 0.02);
    const auto [e_clamped, t_clamped] =
        clamped_closed_form(s.normal_stiffness_N_m, m_star, solver::damping_ratio_from_restitution(e));
    // the clamp ends the contact early, so the rebound is a little livelier than e
    EXPECT_GT(e_clamped, e);
    const double coarse = std::abs(collide(e, 20.0).restitution - e_clamped);
    const double fine = std::abs(collide(e, 200.0).restitution - e_clamped);
    EXPECT_LT(fine, 0.01 * e_clamped);
    EXPECT_LT(coarse, 0.08 * e_clamped);
    EXPECT_LT(fine, coarse + 1e-4);
}

TEST_P(HeadOn, DurationMatchesClampedClosedForm) {
    const double e = GetParam();
    const solver::SnowParams s = test::snow(e);
    const double m_star = 0.5 * solver::sphere_mass(s, 0.02);
    const double zeta = solver::damping_ratio_from_restitution(e);
    const auto [e_clamped, t_clamped] = clamped_closed_form(s.normal_stiffness_N_m, m_star, zeta);
    const double t_unclamped = solver::contact_duration(s.normal_stiffness_N_m, m_star, zeta);
    EXPECT_LT(t_clamped, t_unclamped);
    const Collision c = collide(e, 50.0);
    // counted in whole steps: within two steps of the closed form
    EXPECT_NEAR(c.duration_s, t_clamped, 2 * solver::shortest_contact_time(s) / 50);
}

INSTANTIATE_TEST_SUITE_P(Restitutions, HeadOn, ::testing::Values(0.1, 0.3, 0.5, 0.8));

TEST(ContactLaw, CoulombCapHoldsAndSpringShrinksWhenSliding) {
    const auto p = solver::make_contact_params(1e5, 2e4, 0.3, 0.2);
    solver::ContactGeometry g{Vector3d::UnitZ(), 1e-4, Vector3d(1.0, 0, 0), 1e-3};
    Vector3d spring(0, 0, 0);
    const auto f = solver::contact_force(g, p, 1e-4, spring);
    EXPECT_TRUE(f.sliding);
    EXPECT_NEAR(f.tangential_N.norm(), 0.2 * f.normal_N.norm(), 1e-12);
    EXPECT_LT(f.tangential_N.x(), 0);  // opposes the sliding
    // the spring was reduced to what the capped force implies
    const double eta_t = 2 * 0.3 * std::sqrt(1e-3 * 2e4);
    EXPECT_NEAR(spring.x(), -(f.tangential_N.x() + eta_t * 1.0) / 2e4, 1e-15);
}

TEST(ContactLaw, NormalForceNeverPulls) {
    const auto p = solver::make_contact_params(1e5, 2e4, 0.5, 0.3);
    // separating fast with small overlap: the dashpot would pull
    solver::ContactGeometry g{Vector3d::UnitZ(), 1e-6, Vector3d(0, 0, 5.0), 1e-3};
    Vector3d spring(0, 0, 0);
    const auto f = solver::contact_force(g, p, 1e-5, spring);
    EXPECT_EQ(f.normal_N.norm(), 0.0);
    EXPECT_EQ(f.tangential_N.norm(), 0.0);
}

TEST(ContactLaw, SpringIsRotatedIntoTheTangentPlaneKeepingItsLength) {
    const auto p = solver::make_contact_params(1e5, 2e4, 0.0, 10.0);
    const Vector3d n = Vector3d(0, 0.6, 0.8);
    solver::ContactGeometry g{n, 1e-4, Vector3d::Zero(), 1e-3};
    Vector3d spring(1e-5, 0, 1e-5);  // partly along the normal
    const double len = spring.norm();
    solver::contact_force(g, p, 1e-5, spring);
    EXPECT_NEAR(spring.dot(n), 0, 1e-18);
    EXPECT_NEAR(spring.norm(), len, 1e-18);
}

}  // namespace
}  // namespace snowdem
