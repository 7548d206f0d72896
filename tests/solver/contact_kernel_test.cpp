// The contact kernel (solver/contact_kernel.h), which every path runs, against
// the law as written plainly, with its branches, here: the same bits in double
// and in float, sliding and sticking, for both ways of setting a sliding
// spring, and through contact_force() (the board's contacts).
#include "solver/contact_kernel.h"
#include "solver/contact_law.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <random>

namespace snowdem {
namespace {

using solver::Real3;
using solver::SlidingSpring;

template <typename Real>
struct Reference {
    Real fn;
    Real ft[3];
    bool sliding;
};

// The Voigt normal force, the Cundall-Strack spring rotated into the tangent
// plane keeping its length, and the Coulomb cap, one branch at a time.
template <SlidingSpring kSpring, typename Real>
Reference<Real> reference_law(const Real n[3], Real overlap, const Real vr[3], Real sqrt_m,
                              const solver::LawCoefficients<Real>& c, Real xi[3]) {
    const Real vn = vr[0] * n[0] + vr[1] * n[1] + vr[2] * n[2];
    Real vt[3];
    for (int d = 0; d < 3; ++d) vt[d] = vr[d] - vn * n[d];
    const Real eta_n = c.normal_damping_per_sqrt_kg * sqrt_m;
    const Real eta_t = c.tangential_damping_per_sqrt_kg * sqrt_m;
    Real fn = c.normal_stiffness_N_m * overlap - eta_n * vn;
    if (fn < 0) fn = 0;
    const Real xi_n = xi[0] * n[0] + xi[1] * n[1] + xi[2] * n[2];
    if (xi_n != 0) {
        const Real before = xi[0] * xi[0] + xi[1] * xi[1] + xi[2] * xi[2];
        for (int d = 0; d < 3; ++d) xi[d] -= xi_n * n[d];
        const Real after = xi[0] * xi[0] + xi[1] * xi[1] + xi[2] * xi[2];
        if (after > 0) {
            const Real scale = std::sqrt(before / after);
            for (int d = 0; d < 3; ++d) xi[d] *= scale;
        }
    }
    for (int d = 0; d < 3; ++d) xi[d] += vt[d] * c.dt_s;
    Reference<Real> r{fn, {}, false};
    const Real kt = c.tangential_stiffness_N_m;
    for (int d = 0; d < 3; ++d) r.ft[d] = -kt * xi[d] - eta_t * vt[d];
    const Real ft2 = r.ft[0] * r.ft[0] + r.ft[1] * r.ft[1] + r.ft[2] * r.ft[2];
    const Real cap = c.friction * fn;
    if (ft2 > cap * cap) {
        r.sliding = true;
        const Real scale = cap / std::sqrt(ft2);
        for (int d = 0; d < 3; ++d) {
            r.ft[d] *= scale;
            xi[d] = kSpring == SlidingSpring::kDivide ? -(r.ft[d] + eta_t * vt[d]) / kt
                                                      : -(r.ft[d] + eta_t * vt[d]) * c.inverse_tangential_stiffness_m_N;
        }
    }
    return r;
}

template <typename Real>
bool same_bits(Real a, Real b) {
    if constexpr (sizeof(Real) == 8)
        return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
    else
        return std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b);
}

template <SlidingSpring kSpring, typename Real>
void check_kernel_equals_reference() {
    const solver::ContactParams law = solver::make_contact_params(1e5, 1e5 * 2 / 7, 0.36, 0.3);
    const auto c = solver::make_law_coefficients<Real>(law, 2e-5);
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-1, 1);
    int sliding = 0, sticking = 0, rotated = 0;
    for (int trial = 0; trial < 20000; ++trial) {
        double nd[3] = {u(rng), u(rng), u(rng)};
        const double len = std::sqrt(nd[0] * nd[0] + nd[1] * nd[1] + nd[2] * nd[2]);
        const double speed = trial % 3 == 0 ? 1e-3 : 0.3;
        Real n[3], vr[3], xi_ref[3];
        for (int d = 0; d < 3; ++d) {
            n[d] = static_cast<Real>(nd[d] / len);
            vr[d] = static_cast<Real>(speed * u(rng));
            // a spring with some normal part, as after the contact has rolled on
            xi_ref[d] = trial % 5 == 0 ? Real(0) : static_cast<Real>(2e-5 * u(rng));
        }
        const Real overlap = static_cast<Real>(1e-4 * (1 + u(rng)));
        const Real sqrt_m = static_cast<Real>(std::sqrt(2e-3 * (1.5 + u(rng))));
        Real3<Real> xi{xi_ref[0], xi_ref[1], xi_ref[2]};
        rotated += xi_ref[0] != 0;
        const Reference<Real> ref = reference_law<kSpring>(n, overlap, vr, sqrt_m, c, xi_ref);
        const solver::LawForce<Real> got =
            solver::contact_kernel<kSpring>(Real3<Real>{n[0], n[1], n[2]}, overlap, Real3<Real>{vr[0], vr[1], vr[2]},
                                            sqrt_m, c, xi);
        (ref.sliding ? sliding : sticking)++;
        ASSERT_EQ(got.sliding, ref.sliding) << trial;
        ASSERT_TRUE(same_bits(got.normal_N, ref.fn)) << trial;
        const Real got_ft[3] = {got.tangential_N.x, got.tangential_N.y, got.tangential_N.z};
        const Real got_xi[3] = {xi.x, xi.y, xi.z};
        for (int d = 0; d < 3; ++d) {
            ASSERT_TRUE(same_bits(got_ft[d], ref.ft[d])) << trial << " component " << d;
            ASSERT_TRUE(same_bits(got_xi[d], xi_ref[d])) << trial << " component " << d;
        }
    }
    EXPECT_GT(sliding, 1000);
    EXPECT_GT(sticking, 1000);
    EXPECT_GT(rotated, 1000);
}

TEST(ContactKernel, DoubleEqualsPlainLawBitForBit) {
    check_kernel_equals_reference<SlidingSpring::kDivide, double>();
    check_kernel_equals_reference<SlidingSpring::kTimesInverse, double>();
}

TEST(ContactKernel, FloatEqualsPlainLawBitForBit) {
    check_kernel_equals_reference<SlidingSpring::kDivide, float>();
    check_kernel_equals_reference<SlidingSpring::kTimesInverse, float>();
}

TEST(ContactKernel, TheTwoSlidingSpringsDifferOnlyByRounding) {
    // 1/k_t rounded once: the pair paths' spring is the board's to an ulp or so
    const solver::ContactParams law = solver::make_contact_params(1e5, 3e4, 0.3, 0.2);
    const auto c = solver::make_law_coefficients<double>(law, 1e-4);
    Real3<double> a{0, 0, 0}, b{0, 0, 0};
    const Real3<double> n{0, 0, 1}, vr{1.0, 0.3, 0};
    const auto fa = solver::contact_kernel<SlidingSpring::kDivide>(n, 1e-4, vr, std::sqrt(1e-3), c, a);
    const auto fb = solver::contact_kernel<SlidingSpring::kTimesInverse>(n, 1e-4, vr, std::sqrt(1e-3), c, b);
    ASSERT_TRUE(fa.sliding && fb.sliding);
    EXPECT_NEAR(a.x, b.x, 4e-16 * std::abs(a.x));
    EXPECT_NEAR(a.y, b.y, 4e-16 * std::abs(a.y));
}

TEST(ContactKernel, ContactForceIsTheKernelWithTheSpringDivided) {
    const solver::ContactParams law = solver::make_contact_params(1e5, 1e5 * 2 / 7, 0.36, 0.3);
    const double n[3] = {0.48, -0.6, 0.64}, vr[3] = {0.4, 0.1, -0.2};
    solver::ContactGeometry g{Eigen::Vector3d(n[0], n[1], n[2]), 1.2e-4, Eigen::Vector3d(vr[0], vr[1], vr[2]), 3e-3};
    Eigen::Vector3d spring(1e-5, 2e-6, -3e-6);
    double xi[3] = {spring.x(), spring.y(), spring.z()};
    const solver::ContactForce f = solver::contact_force(g, law, 2e-5, spring);
    const auto ref = reference_law<SlidingSpring::kDivide>(n, 1.2e-4, vr, std::sqrt(3e-3),
                                                           solver::make_law_coefficients<double>(law, 2e-5), xi);
    EXPECT_EQ(f.sliding, ref.sliding);
    for (int d = 0; d < 3; ++d) {
        EXPECT_TRUE(same_bits(f.normal_N[d], ref.fn * n[d])) << d;
        EXPECT_TRUE(same_bits(f.tangential_N[d], ref.ft[d])) << d;
        EXPECT_TRUE(same_bits(spring[d], xi[d])) << d;
    }
}

}  // namespace
}  // namespace snowdem
