// The active region's compact stepping (only the rows of awake snow, and
// rebuilds that copy the rows nothing near has moved) against the sweep of
// every row that skips sleeping pairs: the same motion bit for bit. The
// stepped rows hold every pair an awake particle is in, and an update finds
// the rows a search from scratch finds.
#include "tests/solver/board_scene.h"
#include "solver/active_region.h"
#include "solver/board_box.h"
#include "solver/dem_world.h"
#include "solver/snow_bed.h"
#include "solver/time_step.h"

#include <gtest/gtest.h>

#include <omp.h>

#include <algorithm>
#include <cmath>

namespace snowdem {
namespace {

using test::board_on_bed;

solver::DemConfig config(bool compact) {
    solver::DemConfig cfg = test::board_scene_config();
    cfg.active_region.enabled = true;
    cfg.fast.compact_rows = compact;
    cfg.active_region.board_margin_m = 0.05;  // a small bed: keep most of it asleep
    cfg.active_region.start_s = 0;  // that margin from the start
    return cfg;
}

TEST(ActiveRegion, AWorldBuiltWithoutARunStepsEveryParticle) {
    // a bed settles, a probe pushes, a bench steps with every particle integrated,
    // whatever a run's default; the margins are still the run's
    const solver::DemConfig cfg;
    const solver::RunParams run;
    ASSERT_TRUE(run.active_region);
    EXPECT_FALSE(cfg.active_region.enabled);
    EXPECT_EQ(cfg.active_region.board_margin_m, run.active_region_margin_m);
    EXPECT_TRUE(solver::ActiveRegionParams(run).enabled);
}

TEST(ActiveRegion, CompactSteppingMovesEverythingAsTheFullSweepBitForBit) {
    ASSERT_LT(test::board_scene_bed().particles.size(), 4096u);  // one thread: the same summation order
    const solver::DemConfig full_cfg = config(false), compact_cfg = config(true);
    solver::DemState full = board_on_bed(full_cfg), compact = board_on_bed(compact_cfg);
    const long mobile = static_cast<long>(full.particles.count(solver::kMobile));
    long stepped_rows_min = static_cast<long>(full.particles.size());
    for (int k = 0; k < 600; ++k) {
        solver::dem_step(full_cfg, full);
        solver::dem_step(compact_cfg, compact);
        long rows = 0;
        for (std::size_t r = 0; r < compact.work.active_rows.size(); r += 2)
            rows += compact.work.active_rows[r + 1] - compact.work.active_rows[r];
        stepped_rows_min = std::min(stepped_rows_min, rows);
    }
    // the scene sleeps most snow, rebuilds the list, and the board carves
    EXPECT_LT(compact.awake_count, mobile / 2);
    EXPECT_GT(compact.awake_count, 50);
    EXPECT_LT(stepped_rows_min, static_cast<long>(compact.particles.size()) / 2);
    EXPECT_GT(compact.neighbors.builds, 3);
    EXPECT_GT(compact.board->contacts, 10);
    EXPECT_EQ(full.awake_count, compact.awake_count);
    EXPECT_EQ(full.awake, compact.awake);
    EXPECT_EQ(full.particles.position_m, compact.particles.position_m);
    EXPECT_EQ(full.particles.velocity_m_s, compact.particles.velocity_m_s);
    EXPECT_EQ(full.particles.angular_velocity_rad_s, compact.particles.angular_velocity_rad_s);
    EXPECT_EQ(full.board->state.position_m, compact.board->state.position_m);
    EXPECT_EQ(full.board->state.angular_momentum, compact.board->state.angular_momentum);
    EXPECT_EQ(full.board->snow_force_N, compact.board->snow_force_N);
    EXPECT_EQ(full.neighbors.builds, compact.neighbors.builds);
}

TEST(ActiveRegion, SteppedRowsHoldEveryPairOfAnAwakeParticle) {
    const solver::DemConfig cfg = config(true);
    solver::DemState s = board_on_bed(cfg);
    for (int k = 0; k < 100; ++k) solver::dem_step(cfg, s);
    const auto& runs = s.work.active_rows;
    ASSERT_FALSE(runs.empty());
    std::vector<std::uint8_t> stepped(s.particles.size(), 0);
    for (std::size_t r = 0; r < runs.size(); r += 2) {
        ASSERT_LT(runs[r], runs[r + 1]);
        if (r > 0) {
            ASSERT_LT(runs[r - 1], runs[r]);  // ascending, apart
        }
        for (std::uint32_t i = runs[r]; i < runs[r + 1]; ++i) stepped[i] = 1;
    }
    long pairs_with_awake = 0;
    for (std::uint32_t i = 0; i < s.particles.size(); ++i) {
        if (s.awake[i] != solver::kAsleep) {
            EXPECT_TRUE(stepped[i]) << "awake particle " << i;
        }
        for (std::uint32_t k = s.neighbors.row_start[i]; k < s.neighbors.row_start[i + 1]; ++k)
            if (s.awake[s.neighbors.neighbor[k]] != solver::kAsleep) {
                ++pairs_with_awake;
                EXPECT_TRUE(stepped[i]) << "row " << i << " lists awake " << s.neighbors.neighbor[k];
            }
    }
    EXPECT_GT(pairs_with_awake, 100);
}

// At an update of who sleeps the stepped rows are found from the last ones
// and the rows that can list a particle woken since: the same rows as a
// search from every awake particle.
TEST(ActiveRegion, RowsFoundAtAnUpdateEqualThoseFoundFromScratch) {
    const solver::DemConfig cfg = config(true);
    solver::DemState s = board_on_bed(cfg);
    long updates = 0, woken = 0;
    for (int k = 0; k < 600; ++k) {
        solver::dem_step(cfg, s);
        if (s.step % cfg.active_region.update_every != 0) continue;
        ++updates;
        woken += std::count(s.awake.begin(), s.awake.end(), solver::kWaking);
        ASSERT_EQ(s.work.active_rows, solver::awake_rows(s, /*same_list=*/false)) << "step " << s.step;
    }
    EXPECT_EQ(updates, 60);
    EXPECT_GT(woken, 100);  // the board wakes snow as it goes
}

// Who is awake after an update: the seeds (mobile snow within the margin of
// the board's box, or awake and moving faster than the wake speed) and all
// mobile snow up to two listed pairs from one. Found here over every row of
// the list; the update visits only the rows that can hold a seed's pairs.
TEST(ActiveRegion, AwakeAreTheSeedsAndTwoHopsAroundThem) {
    const solver::DemConfig cfg = config(true);
    const solver::ActiveRegionParams& ar = cfg.active_region;
    solver::DemState s = board_on_bed(cfg);
    long checked = 0, awake_seen = 0, hopped = 0;
    for (int k = 0; k < 400; ++k) {
        solver::dem_step(cfg, s);
        if (s.step % 50 != 45) continue;  // between the run's own updates
        const solver::DemState before = s;
        solver::update_active_region(cfg, s);
        const solver::Particles& p = before.particles;
        const std::size_t n = p.size();
        const solver::BoardBox box(before.board->shape, before.board->state, p.largest_radius_m() + ar.board_margin_m);
        std::vector<std::uint8_t> marked(n, 0);
        for (std::size_t i = 0; i < n; ++i) {
            if (p.flag[i] != solver::kMobile) continue;
            const double* v = &p.velocity_m_s[3 * i];
            const double* w = &p.angular_velocity_rad_s[3 * i];
            const double r = p.radius_m[i];
            const double v2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
            const double w2 = (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]) * r * r;
            const double wake2 = ar.wake_speed_m_s * ar.wake_speed_m_s;
            const bool moving = before.awake[i] != solver::kAsleep && (v2 > wake2 || w2 > wake2);
            marked[i] = box.contains(&p.position_m[3 * i], r + ar.board_margin_m) || moving;
        }
        const long seeds = std::count(marked.begin(), marked.end(), 1);
        for (int hop = 0; hop < 2; ++hop) {
            std::vector<std::uint8_t> grown = marked;
            const solver::NeighborList& nl = before.neighbors;
            for (std::uint32_t i = 0; i < n; ++i)
                for (std::uint32_t e = nl.row_start[i]; e < nl.row_start[i + 1]; ++e) {
                    const std::uint32_t j = nl.neighbor[e];
                    if (marked[i]) grown[j] = 1;
                    if (marked[j]) grown[i] = 1;
                }
            for (std::size_t i = 0; i < n; ++i) marked[i] = grown[i] && p.flag[i] == solver::kMobile;
        }
        for (std::size_t i = 0; i < n; ++i)
            ASSERT_EQ(marked[i] != 0, s.awake[i] != solver::kAsleep) << "step " << s.step << ", particle " << i;
        const long awake = std::count(marked.begin(), marked.end(), 1);
        awake_seen += awake;
        hopped += awake - seeds;
        ++checked;
    }
    EXPECT_EQ(checked, 8);
    EXPECT_GT(awake_seen, 8 * 50);
    EXPECT_GT(hopped, 8 * 10);  // the hops add snow to the seeds
}

}  // namespace
}  // namespace snowdem
