// The AVX-512 predict (solver/predict_vector.h) must give the scalar loop's
// bits: on whole board runs (full stepping, sleeping snow, the settling's
// damping) and on one predict of a state with every kind of particle.
#include "tests/solver/board_scene.h"

#include "solver/active_region.h"
#include "solver/dem_world.h"
#include "solver/particle_integrator.h"
#include "solver/predict_vector.h"
#include "solver/stepped_rows.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <limits>
#include <random>

namespace snowdem {
namespace {

solver::DemConfig scalar(solver::DemConfig cfg) {
    cfg.vector_predict = false;
    return cfg;
}

void expect_same_particles(const solver::DemState& a, const solver::DemState& b) {
    EXPECT_EQ(a.particles.position_m, b.particles.position_m);
    EXPECT_EQ(a.particles.velocity_m_s, b.particles.velocity_m_s);
    EXPECT_EQ(a.particles.angular_velocity_rad_s, b.particles.angular_velocity_rad_s);
    EXPECT_EQ(a.particles.force_N, b.particles.force_N);
    EXPECT_EQ(a.particles.torque_Nm, b.particles.torque_Nm);
    EXPECT_EQ(a.awake, b.awake);
}

// 300 steps (fused kicks, list rebuilds) with the vector predict and without.
void check_board_run(const solver::DemConfig& cfg) {
    if (!solver::vector_predict_available()) GTEST_SKIP() << "this CPU has no AVX-512: the scalar predict runs";
    solver::DemState vector = test::board_on_bed(cfg), reference = test::board_on_bed(cfg);
    solver::dem_steps(cfg, vector, 300);
    solver::dem_steps(scalar(cfg), reference, 300);
    EXPECT_GT(reference.neighbors.builds, 2);  // the displacement check saw motion
    expect_same_particles(vector, reference);
    EXPECT_EQ(vector.board->state.position_m, reference.board->state.position_m);
    EXPECT_EQ(vector.board->snow_force_N, reference.board->snow_force_N);
}

TEST(PredictVector, GivesTheScalarBitsOnABoardRun) { check_board_run(test::board_scene_config()); }

TEST(PredictVector, GivesTheScalarBitsWithSleepingSnow) {
    solver::DemConfig cfg = test::board_scene_config();
    cfg.active_region.enabled = true;
    cfg.active_region.board_margin_m = 0.05;
    check_board_run(cfg);
}

TEST(PredictVector, GivesTheScalarBitsWithBackgroundDamping) {
    solver::DemConfig cfg = test::board_scene_config();
    cfg.background_damping_per_s = 30.0;
    check_board_run(cfg);
}

// One predict with the pending kick of a state that mixes mobile, fixed and
// lost particles, asleep, awake and waking ones, random forces of both
// steps, and one NaN velocity (its squared speed counts as infinite).
TEST(PredictVector, GivesTheScalarBitsOnEveryKindOfParticle) {
    if (!solver::vector_predict_available()) GTEST_SKIP() << "this CPU has no AVX-512: the scalar predict runs";
    solver::DemConfig cfg = test::board_scene_config();
    cfg.active_region.enabled = true;
    solver::DemState s = test::board_on_bed(cfg);
    const std::size_t n = s.particles.size();
    ASSERT_EQ(s.awake.size(), n);
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> force(-2.0, 2.0);
    std::uniform_int_distribution<int> kind(0, 9);
    for (std::size_t i = 0; i < n; ++i) {
        const int k = kind(rng);
        s.awake[i] = k < 3 ? solver::kAsleep : k < 5 ? solver::kWaking : solver::kAwake;
        if (k == 9 && s.particles.flag[i] == solver::kMobile) s.particles.flag[i] = solver::kLost;
        for (int c = 0; c < 3; ++c) {
            s.particles.force_N[3 * i + c] = force(rng), s.force_old_N[3 * i + c] = force(rng);
            s.particles.torque_Nm[3 * i + c] = 1e-3 * force(rng), s.torque_old_Nm[3 * i + c] = 1e-3 * force(rng);
        }
    }
    // nearly every row is stepped (few sleepers lack an awake neighbour)
    solver::set_active_rows(cfg, s, true);
    std::size_t stepped = 0;
    for (std::size_t k = 0; k + 1 < s.active_rows.size(); k += 2) stepped += s.active_rows[k + 1] - s.active_rows[k];
    ASSERT_GT(stepped, n * 9 / 10);
    std::size_t nan_at = s.active_rows[0] + 100;  // an awake mobile particle in a stepped row
    while (s.awake[nan_at] != solver::kAwake || s.particles.flag[nan_at] != solver::kMobile) ++nan_at;
    ASSERT_LT(nan_at, s.active_rows[1]);
    s.particles.velocity_m_s[3 * nan_at + 1] = std::numeric_limits<double>::quiet_NaN();
    solver::DemState reference = s;
    const solver::PredictResult v = solver::predict_particles(cfg, s, true);
    const solver::PredictResult r = solver::predict_particles(scalar(cfg), reference, true);
    EXPECT_EQ(r.kick_speed2, std::numeric_limits<double>::infinity());
    EXPECT_EQ(v.kick_speed2, r.kick_speed2);
    EXPECT_EQ(v.moved_m, r.moved_m);
    // positions, velocities and forces compared as bits (a NaN equals itself)
    const auto same_bits = [](const std::vector<double>& a, const std::vector<double>& b) {
        return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
    };
    EXPECT_TRUE(same_bits(s.particles.position_m, reference.particles.position_m));
    EXPECT_TRUE(same_bits(s.particles.velocity_m_s, reference.particles.velocity_m_s));
    EXPECT_TRUE(same_bits(s.particles.angular_velocity_rad_s, reference.particles.angular_velocity_rad_s));
    EXPECT_TRUE(same_bits(s.particles.force_N, reference.particles.force_N));
    EXPECT_TRUE(same_bits(s.particles.torque_Nm, reference.particles.torque_Nm));
    EXPECT_EQ(s.awake, reference.awake);
    // and the predict did something: waking particles became awake, a moved one moved
    EXPECT_EQ(std::count(s.awake.begin(), s.awake.end(), solver::kWaking), 0);
}

}  // namespace
}  // namespace snowdem
