#include "solver/neighbor_list.h"
#include "solver/rng.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace snowdem {
namespace {

using Pairs = std::vector<std::pair<std::uint32_t, std::uint32_t>>;

// Random spheres in a 0.2 m box, some fixed, some lost.
solver::Particles random_cloud(std::uint64_t seed, int n) {
    solver::Rng rng(seed);
    solver::Particles p;
    for (int i = 0; i < n; ++i) {
        const double r = rng.uniform(0.008, 0.012);
        const double u = rng.uniform();
        const auto flag = u < 0.2 ? solver::kFixed : u < 0.25 ? solver::kLost : solver::kMobile;
        p.add(rng.uniform(0, 0.2), rng.uniform(-0.1, 0.1), rng.uniform(0, 0.2), r, 1e-3, flag);
    }
    return p;
}

Pairs list_pairs(const solver::NeighborList& nl) {
    Pairs out;
    for (std::uint32_t i = 0; i + 1 < nl.row_start.size(); ++i)
        for (std::uint32_t k = nl.row_start[i]; k < nl.row_start[i + 1]; ++k) out.emplace_back(i, nl.neighbor[k]);
    return out;
}

// Tags every listed pair's spring with its identity (i, j, 1); returns the pairs.
Pairs tag_springs(solver::NeighborList& nl) {
    const Pairs pairs = list_pairs(nl);
    for (std::size_t k = 0; k < pairs.size(); ++k) {
        nl.spring_m[3 * k] = pairs[k].first;
        nl.spring_m[3 * k + 1] = pairs[k].second;
        nl.spring_m[3 * k + 2] = 1.0;
    }
    return pairs;
}

TEST(NeighborList, EqualsBruteForceOnRandomClouds) {
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
        const solver::Particles p = random_cloud(seed, 1500);
        solver::NeighborList nl;
        solver::rebuild_neighbor_list(p, 0.002, nl);
        const Pairs brute = solver::brute_force_pairs(p, 0.002);
        ASSERT_FALSE(brute.empty());
        EXPECT_EQ(list_pairs(nl), brute) << "seed " << seed;
    }
}

TEST(NeighborList, EqualsBruteForceAfterParticlesMoveAndRebuild) {
    solver::Particles p = random_cloud(9, 1500);
    solver::NeighborList nl;
    solver::rebuild_neighbor_list(p, 0.002, nl);
    solver::Rng rng(3);
    for (int round = 0; round < 3; ++round) {
        for (std::size_t i = 0; i < p.size(); ++i)
            if (p.flag[i] == solver::kMobile)
                for (int d = 0; d < 3; ++d) p.position_m[3 * i + d] += rng.uniform(-0.01, 0.01);
        EXPECT_GT(solver::max_displacement_since_build(p, nl), 0.001);
        solver::rebuild_neighbor_list(p, 0.002, nl);
        EXPECT_EQ(solver::max_displacement_since_build(p, nl), 0.0);
        EXPECT_EQ(list_pairs(nl), solver::brute_force_pairs(p, 0.002)) << "round " << round;
    }
}

TEST(NeighborList, SpringsSurviveARebuild) {
    solver::Particles p = random_cloud(4, 800);
    solver::NeighborList nl;
    solver::rebuild_neighbor_list(p, 0.002, nl);
    ASSERT_GT(nl.pairs(), 10u);
    const Pairs before = tag_springs(nl);
    // move a little (pairs come and go), rebuild
    solver::Rng rng(5);
    for (std::size_t i = 0; i < p.size(); ++i)
        if (p.flag[i] == solver::kMobile) p.position_m[3 * i] += rng.uniform(-0.003, 0.003);
    solver::rebuild_neighbor_list(p, 0.002, nl);
    const Pairs after = list_pairs(nl);
    int kept = 0, fresh = 0;
    for (std::size_t k = 0; k < after.size(); ++k) {
        const bool was = std::binary_search(before.begin(), before.end(), after[k]);
        if (was) {
            ++kept;
            EXPECT_EQ(nl.spring_m[3 * k], after[k].first);
            EXPECT_EQ(nl.spring_m[3 * k + 1], after[k].second);
            EXPECT_EQ(nl.spring_m[3 * k + 2], 1.0);
        } else {
            ++fresh;
            EXPECT_EQ(nl.spring_m[3 * k + 2], 0.0);
        }
    }
    EXPECT_GT(kept, 0);
    EXPECT_GT(fresh, 0);
}

// With most snow asleep, a rebuild copies the rows of particles that nothing
// near has moved: the list must still hold every pair in range (extra pairs
// that left are allowed: the force pass filters them), rows stay sorted, and
// springs come along.
TEST(NeighborList, KeepingStillRowsStillListsEveryPairInRange) {
    solver::Particles p = random_cloud(12, 1500);
    solver::NeighborList nl;
    solver::rebuild_neighbor_list(p, 0.002, nl);
    solver::Rng rng(8);
    for (int round = 0; round < 3; ++round) {
        const Pairs before = tag_springs(nl);
        // only the snow at small x moves, by up to 5 skins: some of it into the still part
        std::size_t moved = 0;
        for (std::size_t i = 0; i < p.size(); ++i)
            if (p.flag[i] == solver::kMobile && p.position_m[3 * i] < 0.06 + 0.03 * round) {
                for (int d = 0; d < 3; ++d) p.position_m[3 * i + d] += rng.uniform(-0.01, 0.01);
                ++moved;
            }
        ASSERT_GT(moved, 100u);
        ASSERT_LT(moved, p.size() / 2);
        solver::rebuild_neighbor_list(p, 0.002, nl, true);
        const Pairs listed = list_pairs(nl);
        const Pairs brute = solver::brute_force_pairs(p, 0.002);
        EXPECT_TRUE(std::includes(listed.begin(), listed.end(), brute.begin(), brute.end())) << "round " << round;
        EXPECT_TRUE(std::is_sorted(listed.begin(), listed.end()));
        EXPECT_LT(listed.size(), brute.size() + brute.size() / 10);  // a few pairs that left, no more
        std::uint32_t reach = 0;
        int kept = 0;
        for (std::size_t k = 0; k < listed.size(); ++k) {
            reach = std::max(reach, listed[k].second - listed[k].first);
            if (std::binary_search(before.begin(), before.end(), listed[k])) {
                ++kept;
                EXPECT_EQ(nl.spring_m[3 * k], listed[k].first);
                EXPECT_EQ(nl.spring_m[3 * k + 1], listed[k].second);
            } else {
                EXPECT_EQ(nl.spring_m[3 * k + 2], 0.0);
            }
        }
        EXPECT_GT(kept, 0);
        EXPECT_EQ(nl.reach, reach);
        EXPECT_EQ(solver::max_displacement_since_build(p, nl), 0.0);
    }
}

TEST(NeighborList, SkipsFixedFixedAndLostPairs) {
    solver::Particles p;
    p.add(0, 0, 0, 0.01, 1e-3, solver::kFixed);
    p.add(0.015, 0, 0, 0.01, 1e-3, solver::kFixed);
    p.add(0, 0.015, 0, 0.01, 1e-3, solver::kLost);
    p.add(0, 0, 0.015, 0.01, 1e-3, solver::kMobile);
    solver::NeighborList nl;
    solver::rebuild_neighbor_list(p, 0.002, nl);
    EXPECT_EQ(list_pairs(nl), (Pairs{{0, 3}, {1, 3}}));
}

}  // namespace
}  // namespace snowdem
