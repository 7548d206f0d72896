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
#include <cmath>
#include <cstring>
#include <limits>
#include <random>

namespace snowdem {
namespace {

solver::DemConfig scalar(solver::DemConfig cfg) {
    cfg.fast.vector_predict = false;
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
    check_board_run(test::board_scene_sleeping_config());
}

TEST(PredictVector, GivesTheScalarBitsWithBackgroundDamping) {
    check_board_run(test::board_scene_damped_config());
}

// A state that mixes mobile, fixed and lost particles, asleep, awake and
// waking ones (with `sleepers`), random forces of both steps, and reference
// positions off by up to 1 mm. Particles the kick or the drift must leave
// alone are given what would stand out if they were counted: a fast
// velocity (10 m/s) on every fixed or waking one, a reference 1 m off on
// every fixed one and every sleeper. With `nan`, one awake mobile particle
// in a block of eight has a NaN velocity.
solver::DemState mixed_state(const solver::DemConfig& cfg, bool sleepers, bool nan) {
    solver::DemState s = test::board_on_bed(cfg);
    const std::size_t n = s.particles.size();
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> force(-2.0, 2.0), offset_m(-1e-3, 1e-3);
    std::uniform_int_distribution<int> kind(0, 9);
    auto& ref = s.neighbors.reference_position_m;
    for (std::size_t i = 0; i < n; ++i) {
        const int k = kind(rng);
        if (sleepers) s.awake[i] = k < 3 ? solver::kAsleep : k < 5 ? solver::kWaking : solver::kAwake;
        if (k == 9 && s.particles.flag[i] == solver::kMobile) s.particles.flag[i] = solver::kLost;
        const bool fixed = s.particles.flag[i] == solver::kFixed;
        const bool asleep = sleepers && s.awake[i] == solver::kAsleep;
        for (int c = 0; c < 3; ++c) {
            s.particles.force_N[3 * i + c] = force(rng), s.work.force_old_N[3 * i + c] = force(rng);
            s.particles.torque_Nm[3 * i + c] = 1e-3 * force(rng), s.work.torque_old_Nm[3 * i + c] = 1e-3 * force(rng);
            ref[3 * i + c] += (fixed || asleep) ? 1.0 : offset_m(rng);
        }
        if (fixed || (sleepers && s.awake[i] == solver::kWaking)) s.particles.velocity_m_s[3 * i] = 10.0;
    }
    if (sleepers) solver::set_active_rows(cfg, s, true);
    if (nan) {
        std::size_t at = s.work.active_rows[0] + 100;
        while (at < n && ((sleepers && s.awake[at] != solver::kAwake) || s.particles.flag[at] != solver::kMobile)) ++at;
        EXPECT_LT(at, s.work.active_rows[1] / 8 * 8);  // in a stepped row of a block of eight
        s.particles.velocity_m_s[3 * at + 1] = std::numeric_limits<double>::quiet_NaN();
    }
    return s;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {  // a NaN equals itself
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// One predict of the mixed state with the vector code and with the scalar,
// for every path: with and without the pending kick, the list's reference
// positions, sleeping snow, the settling's damping and a NaN velocity.
TEST(PredictVector, GivesTheScalarBitsOnEveryKindOfParticle) {
    if (!solver::vector_predict_available()) GTEST_SKIP() << "this CPU has no AVX-512: the scalar predict runs";
    for (const bool sleepers : {true, false})
        for (const bool kick : {true, false})
            for (const bool ref : {true, false})
                for (const double damping_per_s : {0.0, 30.0})
                    for (const bool nan : {false, true}) {
                        SCOPED_TRACE(testing::Message() << "sleepers " << sleepers << ", kick " << kick << ", ref "
                                                        << ref << ", damping " << damping_per_s << ", nan " << nan);
                        solver::DemConfig cfg = test::board_scene_config();
                        cfg.active_region.enabled = sleepers;
                        cfg.background_damping_per_s = damping_per_s;
                        solver::DemState s = mixed_state(cfg, sleepers, nan);
                        const std::size_t n = s.particles.size();
                        ASSERT_EQ(s.awake.size(), sleepers ? n : 0u);
                        // nearly every row is stepped (few sleepers lack an awake neighbour)
                        std::size_t stepped = 0;
                        for (std::size_t k = 0; k + 1 < s.work.active_rows.size(); k += 2)
                            stepped += s.work.active_rows[k + 1] - s.work.active_rows[k];
                        ASSERT_GT(stepped, n * 9 / 10);
                        if (!ref) s.neighbors.reference_position_m.clear();
                        solver::DemState reference = s;
                        const solver::PredictResult v = solver::predict_particles(cfg, s, kick);
                        const solver::PredictResult r = solver::predict_particles(scalar(cfg), reference, kick);
                        // the kicked speeds: none without the kick, the NaN as infinite, else below the
                        // 10 m/s of the particles the kick leaves alone
                        if (!kick)
                            EXPECT_EQ(r.kick_speed2, 0.0);
                        else if (nan)
                            EXPECT_EQ(r.kick_speed2, std::numeric_limits<double>::infinity());
                        else
                            EXPECT_TRUE(r.kick_speed2 > 0 && r.kick_speed2 < 1.0) << r.kick_speed2;
                        EXPECT_EQ(v.kick_speed2, r.kick_speed2);
                        // the moved distance: below the 1 m of the particles the drift leaves alone
                        if (ref)
                            EXPECT_TRUE(r.moved_m > 0 && r.moved_m < 0.01) << r.moved_m;
                        else
                            EXPECT_EQ(r.moved_m, std::numeric_limits<double>::infinity());
                        EXPECT_EQ(v.moved_m, r.moved_m);
                        EXPECT_TRUE(same_bits(s.particles.position_m, reference.particles.position_m));
                        EXPECT_TRUE(same_bits(s.particles.velocity_m_s, reference.particles.velocity_m_s));
                        EXPECT_TRUE(
                            same_bits(s.particles.angular_velocity_rad_s, reference.particles.angular_velocity_rad_s));
                        EXPECT_TRUE(same_bits(s.particles.force_N, reference.particles.force_N));
                        EXPECT_TRUE(same_bits(s.particles.torque_Nm, reference.particles.torque_Nm));
                        EXPECT_EQ(s.awake, reference.awake);
                        // the kick makes waking particles awake; without it they wait
                        if (sleepers) {
                            EXPECT_EQ(std::count(s.awake.begin(), s.awake.end(), solver::kWaking) == 0, kick);
                        }
                    }
}

// The vector kernel itself does the blocks of eight (not the scalar loop
// behind it): called alone on every row, it stops at the last whole block,
// and those rows equal the scalar predict's.
TEST(PredictVector, DoesTheBlocksOfEightItself) {
    if (!solver::vector_predict_available()) GTEST_SKIP() << "this CPU has no AVX-512: the scalar predict runs";
    const solver::DemConfig cfg = test::board_scene_config();
    solver::DemState s = mixed_state(cfg, false, false);
    const std::size_t n = s.particles.size();
    solver::DemState reference = s;
    const solver::VectorPredictResult v = solver::predict_rows_vector(cfg, s, 0, n, false, true, true);
    const solver::PredictResult r = solver::predict_particles(scalar(cfg), reference, true);
    ASSERT_EQ(v.end, n / 8 * 8);
    ASSERT_GT(v.end, 0u);
    const auto rows = [&](const std::vector<double>& a) {
        return std::vector<double>(a.begin(), a.begin() + 3 * static_cast<std::ptrdiff_t>(v.end));
    };
    EXPECT_EQ(rows(s.particles.position_m), rows(reference.particles.position_m));
    EXPECT_EQ(rows(s.particles.velocity_m_s), rows(reference.particles.velocity_m_s));
    EXPECT_EQ(rows(s.particles.angular_velocity_rad_s), rows(reference.particles.angular_velocity_rad_s));
    EXPECT_EQ(rows(s.particles.force_N), rows(reference.particles.force_N));
    EXPECT_EQ(rows(s.particles.torque_Nm), rows(reference.particles.torque_Nm));
    EXPECT_NE(rows(s.particles.position_m), rows(mixed_state(cfg, false, false).particles.position_m));  // it moved them
    EXPECT_LE(v.speed2_m2_s2, r.kick_speed2);  // the largest of its rows' speeds, of all rows' at most
    EXPECT_GT(v.speed2_m2_s2, 0.0);
    EXPECT_LE(v.moved2_m2, r.moved_m * r.moved_m);
    EXPECT_GT(v.moved2_m2, 0.0);
}

}  // namespace
}  // namespace snowdem
