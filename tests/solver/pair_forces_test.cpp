// The batched pair loop against the pair-by-pair reference: same forces,
// torques and springs bit for bit, with sliding, sticking, fixed, lost and
// sleeping particles, with and without rolling friction.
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
    const solver::SnowParams snow = test::snow();
    solver::DemState a = random_packing(cfg, snow);
    a.particles.flag[37] = solver::kLost;  // lost between rebuilds
    a.lost_may_be_listed = true;           // (as dem_steps() finds at its next call)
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

}  // namespace
}  // namespace snowdem
