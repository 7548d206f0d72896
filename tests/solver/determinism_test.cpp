// Force summation runs in a fixed order (rows split into blocks, forces on a
// later block's particles added in block order): a rerun is bit-identical
// for a given thread count, whichever thread takes which block, and 1 vs 2
// threads differ only by round-off.
#include "solver/dem_world.h"
#include "solver/snow_bed.h"
#include "solver/time_step.h"

#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>

namespace snowdem {
namespace {

// A bed large enough (> 4096 particles) that the step runs multi-threaded.
const solver::SnowBed& bed() {
    static const solver::SnowBed b = [] {
        solver::SnowParams s;
        s.normal_stiffness_N_m = 1e4;
        solver::BedParams p;
        p.length_m = 1.2;
        p.width_m = 0.6;
        p.layers = 3;
        p.settle_max_time_s = 0.15;  // a bed in motion is the harder test
        return solver::build_bed(s, p, 5);
    }();
    return b;
}

std::vector<double> positions_after(int threads, int steps, double skin_m = 0.002, long* builds = nullptr) {
    const int before = omp_get_max_threads();
    omp_set_num_threads(threads);
    const auto& b = bed();
    solver::DemConfig cfg;
    cfg.particle = solver::particle_contact_params(b.snow);
    cfg.board = solver::board_contact_params(b.snow);
    cfg.gravity_m_s2 = Eigen::Vector3d(1.7, 0, -9.6);
    cfg.dt_s = solver::shortest_contact_time(b.snow) / 20;
    cfg.skin_m = skin_m;
    solver::DemState s;
    s.particles = b.particles;
    // kick every particle so that contacts slide and rebuilds happen
    for (std::size_t i = 0; i < s.particles.size(); ++i)
        if (s.particles.flag[i] == solver::kMobile) s.particles.velocity_m_s[3 * i] = 0.3 * std::sin(0.37 * i);
    s.neighbors = solver::neighbor_list_from_contacts(s.particles.size(), b.contacts);
    solver::dem_initialize(cfg, s);
    for (int k = 0; k < steps; ++k) solver::dem_step(cfg, s);
    omp_set_num_threads(before);
    EXPECT_GT(s.neighbors.builds, 1);
    if (builds) *builds = s.neighbors.builds;
    return s.particles.position_m;
}

TEST(Determinism, RerunWithTwoThreadsIsBitIdentical) {
    ASSERT_GT(bed().particles.size(), 4096u);
    const auto a = positions_after(2, 200);
    const auto b = positions_after(2, 200);
    EXPECT_EQ(a, b);
}

// The blocks made for two threads, stepped by one thread (which takes them
// in order) and by two (which take them from the two ends, as their speeds
// fall): the same bits. No rebuild in between, which would split again.
TEST(Determinism, WhoTakesWhichBlockChangesNoBit) {
    const auto& b = bed();
    solver::DemConfig cfg;
    cfg.particle = solver::particle_contact_params(b.snow);
    cfg.board = solver::board_contact_params(b.snow);
    cfg.dt_s = solver::shortest_contact_time(b.snow) / 20;
    cfg.skin_m = 0.004;
    const int before = omp_get_max_threads();
    std::vector<std::vector<double>> out;
    for (int threads : {1, 2, 2}) {
        solver::DemState s;
        s.particles = b.particles;
        s.neighbors = solver::neighbor_list_from_contacts(s.particles.size(), b.contacts);
        omp_set_num_threads(2);
        solver::dem_initialize(cfg, s);  // the split for two threads
        ASSERT_GT(s.work.row_split.size(), 3u);
        const long builds = s.neighbors.builds;
        omp_set_num_threads(threads);
        for (int k = 0; k < 40; ++k) solver::dem_step(cfg, s);
        EXPECT_EQ(s.neighbors.builds, builds);
        out.push_back(s.particles.position_m);
        out.push_back(s.particles.velocity_m_s);
    }
    omp_set_num_threads(before);
    EXPECT_EQ(out[0], out[2]);
    EXPECT_EQ(out[1], out[3]);
    EXPECT_EQ(out[0], out[4]);
    EXPECT_EQ(out[1], out[5]);
}

TEST(Determinism, OneAndTwoThreadsAgreeToRoundOff) {
    const auto a = positions_after(1, 100);
    const auto b = positions_after(2, 100);
    ASSERT_EQ(a.size(), b.size());
    double worst = 0;
    for (std::size_t k = 0; k < a.size(); ++k) worst = std::max(worst, std::abs(a[k] - b[k]));
    EXPECT_LT(worst, 1e-9);  // chaos amplifies round-off, but not in 100 steps
}

// The skin sets when the list is rebuilt and how many pairs it holds, never
// the order in which a particle's touching pairs are summed: on one thread
// (one block of rows) it is a pure performance setting. (With sleepers it is
// not: the active region's hops follow the list.)
TEST(Determinism, SkinChangesNoBitOnOneThread) {
    long builds_a = 0, builds_b = 0;
    const auto a = positions_after(1, 150, 0.001, &builds_a);
    const auto b = positions_after(1, 150, 0.003, &builds_b);
    EXPECT_GT(builds_a, builds_b);  // other lists at other times
    EXPECT_EQ(a, b);
}

}  // namespace
}  // namespace snowdem
