#include "stepped_rows.h"

#include "active_region.h"

#include <omp.h>

#include <vector>

namespace snowdem::solver {

namespace {

// Splits the stepped rows (DemState::active_rows) into `blocks` contiguous
// blocks of about equal weight; weight_before(i) is the weight of rows [0, i),
// non-decreasing. Returns (blocks + 1) bounds.
template <class WeightBefore>
std::vector<std::uint32_t> split_stepped_rows(const DemState& s, int blocks, WeightBefore weight_before) {
    const auto& runs = s.active_rows;
    std::vector<std::uint32_t> split(blocks + 1, static_cast<std::uint32_t>(s.particles.size()));
    split[0] = 0;
    auto weight = [&](std::size_t r) { return double(weight_before(runs[r + 1])) - double(weight_before(runs[r])); };
    double total = 0;
    for (std::size_t r = 0; r < runs.size(); r += 2) total += weight(r);
    double done = 0;  // weight of the intervals before r
    std::size_t r = 0;
    for (int t = 1; t < blocks; ++t) {
        const double target = total * t / blocks;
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
    if (!s.awake.empty() && cfg.active_region.compact)
        s.active_rows = awake_rows(s, same_list);
    else
        s.active_rows = {0, n};
    const bool parallel = n >= kParallelMin;
    // the force pass by stepped pairs, the per-particle passes by rows
    const auto& rs = s.neighbors.row_start;
    s.row_split = split_stepped_rows(s, !parallel ? 1 : cfg.force_blocks > 0 ? cfg.force_blocks : omp_get_max_threads(),
                                     [&](std::uint32_t i) { return rs[i]; });
    // the per-particle passes by the particles they integrate: they skip
    // sleepers, and the awake snow is not spread evenly over the stepped rows
    // (the rows before awake ones that list them sleep)
    const int threads = parallel ? omp_get_max_threads() : 1;
    if (s.awake.empty() || threads == 1) {
        s.particle_split = split_stepped_rows(s, threads, [](std::uint32_t i) { return i; });
        return;
    }
    std::vector<std::uint32_t> awake_before(n + 1, 0);
    for (std::uint32_t i = 0; i < n; ++i) awake_before[i + 1] = awake_before[i] + (s.awake[i] != kAsleep);
    s.particle_split = split_stepped_rows(s, threads, [&](std::uint32_t i) { return awake_before[i]; });
}

}  // namespace snowdem::solver
