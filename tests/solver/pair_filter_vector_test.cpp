// The AVX-512 filter of the pair pass (solver/pair_filter_vector.h) against
// the scalar filter it replaces: the same forces, torques and springs bit for
// bit, with lost particles among the last three of the arrays (where its
// loads are masked), sleepers, rolling friction and rows whose pairs end
// part-way through a block of eight; with the double law's batch and with
// the mixed law's (DemConfig::pair_precision).
#include "solver/active_region.h"
#include "solver/pair_filter_vector.h"
#include "solver/pair_forces.h"
#include "test_scenes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

namespace snowdem {
namespace {

// A jittered column of overlapping spheres, a few per layer, so that rows
// hold from none to several pairs and a batch's pairs seldom fill its blocks.
solver::DemState column(const solver::DemConfig& cfg, const solver::SnowParams& snow, int layers, unsigned seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    solver::DemState s;
    const double d = snow.particle_diameter_m;
    for (int c = 0; c < layers; ++c)
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 2; ++b) {
                const Eigen::Vector3d x = 0.96 * d * Eigen::Vector3d(a, b, c) + 0.03 * d * Eigen::Vector3d(u(rng), u(rng), u(rng));
                test::add_sphere(s.particles, snow, x, 0.3 * Eigen::Vector3d(u(rng), u(rng), u(rng)),
                                 0.5 * d * (1 + 0.1 * u(rng)), c == 0 ? solver::kFixed : solver::kMobile);
                const std::size_t i = s.particles.size() - 1;
                for (int k = 0; k < 3; ++k) s.particles.angular_velocity_rad_s[3 * i + k] = 20 * u(rng);
            }
    solver::dem_initialize(cfg, s);
    for (float& x : s.neighbors.spring_m) x = static_cast<float>(3e-4 * u(rng));
    return s;
}

// One force pass over all rows with the filter `vector` or not.
void pass(solver::DemConfig cfg, solver::DemState& s, bool vector) {
    cfg.fast.vector_pair_filter = vector;
    std::fill(s.particles.force_N.begin(), s.particles.force_N.end(), 0.0);
    std::fill(s.particles.torque_Nm.begin(), s.particles.torque_Nm.end(), 0.0);
    std::vector<solver::BoundaryForce> out;
    solver::pair_forces(cfg, s, 0, static_cast<std::uint32_t>(s.particles.size()), s.particles.force_N.data(),
                        s.particles.torque_Nm.data(), out);
}

void expect_same_as_scalar(const solver::DemConfig& cfg, int layers, bool sleepers, std::size_t lost_from_end) {
    const solver::SnowParams snow = test::snow();
    solver::DemState a = column(cfg, snow, layers, 5 + static_cast<unsigned>(layers));
    const std::size_t n = a.particles.size();
    a.particles.flag[n - 1 - lost_from_end] = solver::kLost;  // lost between rebuilds
    a.work.lost_may_be_listed = true;  // (as dem_steps() finds at its next call)
    if (sleepers) {
        a.awake.assign(n, solver::kAwake);
        for (std::size_t i = 0; i < n; i += 2) a.awake[i] = solver::kAsleep;
    }
    solver::DemState b = a;
    pass(cfg, a, true);
    pass(cfg, b, false);
    // the scene has touching pairs, and pairs that are not
    const long touching = test::pairs_with_spring(b.neighbors);
    EXPECT_GT(touching, 0);
    EXPECT_LT(touching, static_cast<long>(b.neighbors.pairs()));
    EXPECT_EQ(a.neighbors.spring_m, b.neighbors.spring_m);
    EXPECT_EQ(a.particles.force_N, b.particles.force_N);
    EXPECT_EQ(a.particles.torque_Nm, b.particles.torque_Nm);
}

constexpr solver::PairPrecision kPrecisions[] = {solver::PairPrecision::kDouble, solver::PairPrecision::kMixed};

const char* name_of(solver::PairPrecision p) { return p == solver::PairPrecision::kDouble ? "double" : "mixed"; }

class PairFilterVector : public ::testing::Test {
protected:
    void SetUp() override {
        if (!solver::vector_pair_filter_available()) GTEST_SKIP() << "this CPU has no AVX-512: the scalar filter runs";
    }
};

TEST_F(PairFilterVector, EqualsTheScalarFilterForEveryTailLength) {
    for (const solver::PairPrecision precision : kPrecisions) {
        solver::DemConfig cfg = test::config(test::snow());
        cfg.pair_precision = precision;
        std::set<std::size_t> tails;  // listed pairs % 8 of the scenes (one batch each: at most kBatch pairs)
        for (int layers = 2; layers <= 16; ++layers) {
            const solver::DemState s = column(cfg, test::snow(), layers, 5 + static_cast<unsigned>(layers));
            if (s.neighbors.pairs() > solver::kBatch) break;
            tails.insert(s.neighbors.pairs() % 8);
            for (std::size_t lost : {0, 1, 2, 3}) {
                SCOPED_TRACE(testing::Message() << name_of(precision) << " law, " << layers << " layers, particle n-1-"
                                                << lost << " lost");
                expect_same_as_scalar(cfg, layers, false, lost);
            }
        }
        EXPECT_EQ(tails.size(), 8u) << "the scenes do not end their last block of eight at every lane";
    }
}

TEST_F(PairFilterVector, EqualsTheScalarFilterWithSleepersAndRollingFriction) {
    for (const solver::PairPrecision precision : kPrecisions) {
        solver::DemConfig cfg = test::config(test::snow());
        cfg.pair_precision = precision;
        cfg.particle.rolling_friction = 0.05;
        for (int layers = 2; layers <= 9; ++layers) {
            SCOPED_TRACE(testing::Message() << name_of(precision) << " law, " << layers << " layers");
            expect_same_as_scalar(cfg, layers, true, static_cast<std::size_t>(layers % 3));
        }
    }
}

// A particle flagged lost between dem_steps() calls (as a bed's settling
// drops one that fell off) is still listed: dem_steps() sees the flag, and
// the vector filter, which reads the pairs' flags only then, leaves the
// lost particle's pairs out as the scalar filter does.
TEST_F(PairFilterVector, DemStepsFindsParticlesFlaggedLostBetweenCalls) {
    solver::DemConfig cfg = test::config(test::snow());
    cfg.pair_precision = solver::PairPrecision::kDouble;  // (the mixed law's batch: EqualsTheScalarFilter...)
    solver::DemState a = column(cfg, test::snow(), 6, 11);
    EXPECT_FALSE(a.work.lost_may_be_listed) << "a list just built holds no lost particle";
    const std::size_t q = a.particles.size() - 2;  // a mobile sphere of the top layer
    ASSERT_EQ(a.particles.flag[q], solver::kMobile);
    a.particles.flag[q] = solver::kLost;
    solver::DemState b = a;
    solver::DemConfig vector = cfg, scalar = cfg;
    vector.fast.vector_pair_filter = true;
    scalar.fast.vector_pair_filter = false;
    solver::dem_steps(vector, a, 3);
    solver::dem_steps(scalar, b, 3);
    EXPECT_TRUE(a.work.lost_may_be_listed);
    EXPECT_EQ(a.particles.position_m, b.particles.position_m);
    EXPECT_EQ(a.particles.velocity_m_s, b.particles.velocity_m_s);
    EXPECT_EQ(a.particles.angular_velocity_rad_s, b.particles.angular_velocity_rad_s);
    EXPECT_EQ(a.neighbors.spring_m, b.neighbors.spring_m);
}

}  // namespace
}  // namespace snowdem
