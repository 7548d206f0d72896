// How the stepped rows are shared between threads (solver/stepped_rows.h):
// the force pass by pairs, the per-particle passes by rows.
#include "solver/block_claims.h"
#include "solver/stepped_rows.h"
#include "test_scenes.h"

#include <gtest/gtest.h>

#include <omp.h>

namespace snowdem {
namespace {

// 2048 touching spheres (rows 0-2047: all the pairs) then 6144 spheres far
// apart (no pairs), as a bed whose top is still falling.
solver::DemState lopsided_scene(const solver::SnowParams& snow) {
    solver::DemState s;
    const double d = 0.02, r = d / 2;
    for (int i = 0; i < 16; ++i)
        for (int j = 0; j < 16; ++j)
            for (int k = 0; k < 8; ++k)
                test::add_sphere(s.particles, snow, {0.995 * d * i, 0.995 * d * j, 0.995 * d * k}, {0, 0, 0}, r);
    for (int i = 0; i < 32; ++i)
        for (int j = 0; j < 32; ++j)
            for (int k = 0; k < 6; ++k)
                test::add_sphere(s.particles, snow, {1.0 + 0.1 * i, 0.1 * j, 0.1 * k}, {0, 0, 0}, r);
    return s;
}

TEST(SteppedRows, ForcePassSplitByPairsParticlePassesByRows) {
    const int before = omp_get_max_threads();
    omp_set_num_threads(2);
    const solver::SnowParams snow = test::snow();
    const solver::DemConfig cfg = test::config(snow);
    solver::DemState s = lopsided_scene(snow);
    const auto n = static_cast<std::uint32_t>(s.particles.size());
    ASSERT_GE(n, solver::kParallelMin);
    solver::dem_initialize(cfg, s);
    omp_set_num_threads(before);

    // two threads: the blocks of two_ended_block_ends(), by pairs and by rows
    std::vector<double> ends;
    for (const solver::BlockEnd& e : solver::two_ended_block_ends()) ends.push_back(double(e.num) / double(e.den));
    ASSERT_EQ(s.work.row_split.size(), ends.size() + 1);
    ASSERT_EQ(s.work.particle_split.size(), ends.size() + 1);
    EXPECT_EQ(s.work.row_split.front(), 0u);
    EXPECT_EQ(s.work.row_split.back(), n);
    EXPECT_EQ(s.work.particle_split.front(), 0u);
    EXPECT_EQ(s.work.particle_split.back(), n);
    // the pairs are all in the first 2048 rows: the force pass's blocks share them
    const auto& rs = s.neighbors.row_start;
    ASSERT_GT(rs[2048], 1000u);
    EXPECT_EQ(rs[n], rs[2048]);
    for (std::size_t t = 0; t + 1 < ends.size(); ++t) {
        const std::uint32_t end = s.work.row_split[t + 1];
        EXPECT_LT(end, 2048u) << t;
        EXPECT_NEAR(static_cast<double>(rs[end]), rs[n] * ends[t], 10.0) << t;
        // the per-particle passes share the rows
        EXPECT_NEAR(static_cast<double>(s.work.particle_split[t + 1]), n * ends[t], 1.0) << t;
    }
}

}  // namespace
}  // namespace snowdem
