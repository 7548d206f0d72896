#include "stepped_rows.h"

#include "active_region.h"
#include "block_claims.h"

#include <omp.h>

#include <vector>

namespace snowdem::solver {

namespace {

// Splits the stepped rows (StepWorkspace::active_rows) into contiguous blocks,
// block t ending where the weight before it reaches ends[t] of the total
// (ascending, the last 1); weight_before(i) is the weight of rows [0, i),
// non-decreasing. Returns (blocks + 1) bounds.
template <class WeightBefore>
std::vector<std::uint32_t> split_stepped_rows(const DemState& s, const std::vector<BlockEnd>& ends,
                                              WeightBefore weight_before) {
    const int blocks = static_cast<int>(ends.size());
    const auto& runs = s.work.active_rows;
    std::vector<std::uint32_t> split(blocks + 1, static_cast<std::uint32_t>(s.particles.size()));
    split[0] = 0;
    auto weight = [&](std::size_t r) { return double(weight_before(runs[r + 1])) - double(weight_before(runs[r])); };
    double total = 0;
    for (std::size_t r = 0; r < runs.size(); r += 2) total += weight(r);
    double done = 0;  // weight of the intervals before r
    std::size_t r = 0;
    for (int t = 1; t < blocks; ++t) {
        const double target = total * ends[t - 1].num / ends[t - 1].den;
        while (r < runs.size() && done + weight(r) < target) {
            done += weight(r);
            r += 2;
        }
        if (r == runs.size()) break;
        // the first row of interval r whose weight before it reaches the target
        // (a binary search: the weight does not decrease)
        const double want = double(weight_before(runs[r])) + (target - done);
        std::uint32_t lo = runs[r], hi = runs[r + 1];
        while (lo < hi) {
            const std::uint32_t mid = lo + (hi - lo) / 2;
            if (double(weight_before(mid)) < want)
                lo = mid + 1;
            else
                hi = mid;
        }
        split[t] = lo;
    }
    return split;
}

}  // namespace

void set_active_rows(const DemConfig& cfg, DemState& s, bool same_list) {
    const auto n = static_cast<std::uint32_t>(s.particles.size());
    if (!s.awake.empty() && cfg.fast.compact_rows)
        s.work.active_rows = awake_rows(s, same_list);
    else
        s.work.active_rows = {0, n};
    const bool parallel = n >= kParallelMin;
    const int threads = parallel ? omp_get_max_threads() : 1;
    // the force pass by stepped pairs: a fixed count of equal blocks
    // (DemConfig::force_blocks), or blocks for the threads, which then fix
    // the bits for a thread count
    const auto& rs = s.neighbors.row_start;
    const std::vector<BlockEnd> force_ends = cfg.force_blocks > 0 && parallel ? equal_block_ends(cfg.force_blocks)
                                                                              : thread_block_ends(threads);
    s.work.row_split = split_stepped_rows(s, force_ends, [&](std::uint32_t i) { return rs[i]; });
    // the per-particle passes by the particles they integrate: they skip
    // sleepers, and the awake snow is not spread evenly over the stepped rows
    // (the rows before awake ones that list them sleep). Any blocks will do:
    // a particle's predict and kick do not depend on the block that does them.
    const std::vector<BlockEnd> particle_ends = thread_block_ends(threads);
    if (s.awake.empty() || threads == 1) {
        s.work.particle_split = split_stepped_rows(s, particle_ends, [](std::uint32_t i) { return i; });
        return;
    }
    std::vector<std::uint32_t> awake_before(n + 1, 0);
    for (std::uint32_t i = 0; i < n; ++i) awake_before[i + 1] = awake_before[i] + (s.awake[i] != kAsleep);
    s.work.particle_split = split_stepped_rows(s, particle_ends, [&](std::uint32_t i) { return awake_before[i]; });
}

}  // namespace snowdem::solver
