#include "stepped_rows.h"

#include "active_region.h"

#include <omp.h>

namespace snowdem::solver {

namespace {

// Splits rows into contiguous per-thread blocks with about equal counts of
// stepped pairs (those in the stepped rows).
void split_rows(DemState& s, int threads) {
    const auto& rs = s.neighbors.row_start;
    const auto& runs = s.active_rows;
    const std::size_t n = s.particles.size();
    s.row_split.assign(threads + 1, static_cast<std::uint32_t>(n));
    s.row_split[0] = 0;
    double total = 0;
    for (std::size_t r = 0; r < runs.size(); r += 2) total += rs[runs[r + 1]] - rs[runs[r]];
    double done = 0;  // pairs in the intervals before r
    std::size_t r = 0;
    for (int t = 1; t < threads; ++t) {
        const double target = total * t / threads;
        while (r < runs.size() && done + (rs[runs[r + 1]] - rs[runs[r]]) < target) {
            done += rs[runs[r + 1]] - rs[runs[r]];
            r += 2;
        }
        if (r == runs.size()) break;
        // the first row of interval r whose pairs before it reach the target
        const double want = rs[runs[r]] + (target - done);
        std::uint32_t i = runs[r];
        while (i < runs[r + 1] && rs[i] < want) ++i;
        s.row_split[t] = i;
    }
}

// Splits the stepped rows into contiguous per-thread blocks of about equal
// row counts (DemState::particle_split).
void split_particles(DemState& s, int threads) {
    const auto& runs = s.active_rows;
    s.particle_split.assign(threads + 1, static_cast<std::uint32_t>(s.particles.size()));
    s.particle_split[0] = 0;
    std::size_t total = 0;
    for (std::size_t r = 0; r < runs.size(); r += 2) total += runs[r + 1] - runs[r];
    std::size_t done = 0;  // rows in the intervals before r
    std::size_t r = 0;
    for (int t = 1; t < threads; ++t) {
        const std::size_t target = total * t / threads;
        while (r < runs.size() && done + (runs[r + 1] - runs[r]) <= target) {
            done += runs[r + 1] - runs[r];
            r += 2;
        }
        if (r == runs.size()) break;
        s.particle_split[t] = static_cast<std::uint32_t>(runs[r] + (target - done));
    }
}

}  // namespace

void set_active_rows(const DemConfig& cfg, DemState& s, bool same_list) {
    const auto n = static_cast<std::uint32_t>(s.particles.size());
    if (!s.awake.empty() && cfg.active_region.compact)
        s.active_rows = awake_rows(s, same_list);
    else
        s.active_rows = {0, n};
    const bool parallel = n >= kParallelMin;
    split_rows(s, !parallel ? 1 : cfg.force_blocks > 0 ? cfg.force_blocks : omp_get_max_threads());
    split_particles(s, parallel ? omp_get_max_threads() : 1);
}

}  // namespace snowdem::solver
