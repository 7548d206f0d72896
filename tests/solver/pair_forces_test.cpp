// The batched pair loop against the pair-by-pair reference: with the double
// law the same forces, torques and springs bit for bit, with sliding,
// sticking, fixed, lost and sleeping particles, with and without rolling
// friction; with the mixed law (DemConfig::pair_precision) the same to a few
// float roundings, the overlaps of spheres that barely touch included.
#include "solver/active_region.h"
#include "solver/pair_forces.h"
#include "test_scenes.h"

#include <gtest/gtest.h>

#include <random>

namespace snowdem {
namespace {

// A jittered lattice of overlapping spheres (spacing 0.97 d) with random
// velocities, spins and springs.
solver::DemState random_packing(const solver::DemConfig& cfg, const solver::SnowParams& snow) {
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(-1, 1);
    solver::DemState s;
    const double d = snow.particle_diameter_m;
    for (int a = 0; a < 14; ++a)
        for (int b = 0; b < 12; ++b)
            for (int c = 0; c < 6; ++c) {
                const Eigen::Vector3d x = 0.97 * d * Eigen::Vector3d(a, b, c) + 0.02 * d * Eigen::Vector3d(u(rng), u(rng), u(rng));
                const Eigen::Vector3d v = 0.2 * Eigen::Vector3d(u(rng), u(rng), u(rng));
                test::add_sphere(s.particles, snow, x, v, 0.5 * d * (1 + 0.1 * u(rng)),
                                 c == 0 ? solver::kFixed : solver::kMobile);
                const std::size_t i = s.particles.size() - 1;
                for (int k = 0; k < 3; ++k) s.particles.angular_velocity_rad_s[3 * i + k] = 20 * u(rng);
            }
    solver::dem_initialize(cfg, s);
    for (float& x : s.neighbors.spring_m) x = static_cast<float>(3e-4 * u(rng));
    return s;
}

void expect_same_forces(solver::DemConfig cfg, bool sleepers) {
    cfg.pair_precision = solver::PairPrecision::kDouble;
    const solver::SnowParams snow = test::snow();
    solver::DemState a = random_packing(cfg, snow);
    a.particles.flag[37] = solver::kLost;  // lost between rebuilds
    a.work.lost_may_be_listed = true;           // (as dem_steps() finds at its next call)
    if (sleepers) {
        a.awake.assign(a.particles.size(), solver::kAwake);
        for (std::size_t i = 0; i < a.awake.size(); i += 3) a.awake[i] = solver::kAsleep;
    }
    std::fill(a.particles.force_N.begin(), a.particles.force_N.end(), 0.0);
    std::fill(a.particles.torque_Nm.begin(), a.particles.torque_Nm.end(), 0.0);
    solver::DemState b = a;
    const auto n = static_cast<std::uint32_t>(a.particles.size());
    // two blocks, so that forces on the second block's particles are left for it
    std::vector<solver::BoundaryForce> out_a, out_b;
    solver::pair_forces(cfg, a, 0, n / 2, a.particles.force_N.data(), a.particles.torque_Nm.data(), out_a);
    solver::pair_forces_reference(cfg, b, 0, n / 2, b.particles.force_N.data(), b.particles.torque_Nm.data(), out_b);
    ASSERT_FALSE(out_b.empty());
    ASSERT_EQ(out_a.size(), out_b.size());
    for (std::size_t k = 0; k < out_a.size(); ++k) {
        EXPECT_EQ(out_a[k].j, out_b[k].j);
        for (int d = 0; d < 3; ++d) {
            EXPECT_EQ(out_a[k].force_N[d], out_b[k].force_N[d]);
            EXPECT_EQ(out_a[k].torque_Nm[d], out_b[k].torque_Nm[d]);
        }
    }
    solver::pair_forces(cfg, a, n / 2, n, a.particles.force_N.data(), a.particles.torque_Nm.data(), out_a);
    solver::pair_forces_reference(cfg, b, n / 2, n, b.particles.force_N.data(), b.particles.torque_Nm.data(), out_b);
    EXPECT_EQ(a.particles.force_N, b.particles.force_N);
    EXPECT_EQ(a.particles.torque_Nm, b.particles.torque_Nm);
    EXPECT_EQ(a.neighbors.spring_m, b.neighbors.spring_m);
    // the scene exercises both branches of the law
    const long touching = test::pairs_with_spring(a.neighbors);
    EXPECT_GT(touching, 500);
    EXPECT_LT(touching, static_cast<long>(a.neighbors.pairs()));
}

TEST(PairForces, BatchedEqualsReferenceBitForBit) {
    expect_same_forces(test::config(test::snow()), false);
}

TEST(PairForces, BatchedEqualsReferenceWithRollingFrictionAndSleepers) {
    solver::DemConfig cfg = test::config(test::snow());
    cfg.particle.rolling_friction = 0.05;
    expect_same_forces(cfg, true);
}

// The largest |a_k - b_k| over the largest |b_k|.
template <class A, class B>
double largest_relative_difference(const A& a, const B& b) {
    double diff = 0, size = 0;
    for (std::size_t k = 0; k < b.size(); ++k) {
        diff = std::max(diff, std::abs(static_cast<double>(a[k]) - static_cast<double>(b[k])));
        size = std::max(size, std::abs(static_cast<double>(b[k])));
    }
    return size > 0 ? diff / size : INFINITY;
}

// One pass over all rows, mixed law or the double reference.
void one_pass(const solver::DemConfig& cfg, solver::DemState& s, bool mixed) {
    std::fill(s.particles.force_N.begin(), s.particles.force_N.end(), 0.0);
    std::fill(s.particles.torque_Nm.begin(), s.particles.torque_Nm.end(), 0.0);
    std::vector<solver::BoundaryForce> out;
    const auto n = static_cast<std::uint32_t>(s.particles.size());
    solver::DemConfig c = cfg;
    c.pair_precision = solver::PairPrecision::kMixed;
    if (mixed)
        solver::pair_forces(c, s, 0, n, s.particles.force_N.data(), s.particles.torque_Nm.data(), out);
    else
        solver::pair_forces_reference(cfg, s, 0, n, s.particles.force_N.data(), s.particles.torque_Nm.data(), out);
}

// The mixed law's float roundings are ~6e-8 of each quantity; a few of them
// add up in a particle's sums, so 1e-5 of the largest value is far from
// them and far below any error of the law itself (a wrong term, a missing
// select: differences of order one).
TEST(PairForces, MixedLawAgreesWithTheDoubleLawToFloatRounding) {
    for (const double mu_r : {0.0, 0.05}) {
        SCOPED_TRACE(testing::Message() << "rolling friction " << mu_r);
        solver::DemConfig cfg = test::config(test::snow());
        cfg.particle.rolling_friction = mu_r;
        solver::DemState a = random_packing(cfg, test::snow());
        solver::DemState b = a;
        one_pass(cfg, a, true);
        one_pass(cfg, b, false);
        EXPECT_LT(largest_relative_difference(a.particles.force_N, b.particles.force_N), 1e-5);
        EXPECT_LT(largest_relative_difference(a.particles.torque_Nm, b.particles.torque_Nm), 1e-5);
        EXPECT_LT(largest_relative_difference(a.neighbors.spring_m, b.neighbors.spring_m), 1e-5);
        EXPECT_NE(a.particles.force_N, b.particles.force_N) << "the mixed law ran in double";
        // the same pairs touch: a spring is cleared in both or in neither
        for (std::size_t k = 0; k < a.neighbors.spring_m.size(); ++k)
            ASSERT_EQ(a.neighbors.spring_m[k] == 0, b.neighbors.spring_m[k] == 0) << "spring float " << k;
    }
}

// Two spheres 3 m from the origin overlapping by 1 um, about a settled bed's
// overlap under its own weight (0.4 um a layer at k_n = 1e5 N/m): r_i + r_j -
// |d| in float would lose ten of its 24 bits (its error ~1e-9 m, 1e-3 of the
// overlap); the mixed law's (r_i + r_j)^2 - |d|^2 from doubles keeps it.
TEST(PairForces, MixedLawKeepsTheOverlapOfBarelyTouchingSpheres) {
    const solver::SnowParams snow = test::snow();
    const solver::DemConfig cfg = test::config(snow);
    const double r = 0.5 * snow.particle_diameter_m;
    for (const double overlap_m : {1e-6, 3.7e-7, 2.3e-6}) {
        SCOPED_TRACE(testing::Message() << "overlap " << overlap_m << " m");
        solver::DemState s;
        const Eigen::Vector3d x(3.1, 0.7, 0.2), u = Eigen::Vector3d(0.6, -0.3, 0.74).normalized();
        test::add_sphere(s.particles, snow, x, Eigen::Vector3d::Zero(), r, solver::kMobile);
        test::add_sphere(s.particles, snow, x + (2 * r - overlap_m) * u, Eigen::Vector3d::Zero(), r, solver::kMobile);
        solver::dem_initialize(cfg, s);
        solver::DemState b = s;
        one_pass(cfg, s, true);
        one_pass(cfg, b, false);
        const Eigen::Vector3d f_mixed(s.particles.force_N.data()), f_double(b.particles.force_N.data());
        // the double law itself: k_n times the overlap as the positions hold it
        EXPECT_NEAR(f_double.norm(), cfg.particle.normal_stiffness_N_m * overlap_m, 1e-6 * f_double.norm());
        EXPECT_LT((f_mixed - f_double).norm(), 1e-5 * f_double.norm());
    }
}

}  // namespace
}  // namespace snowdem
