#pragma once
// The rows a step visits (StepWorkspace::active_rows) and how they are shared
// between threads: every row with full stepping, only the rows of awake snow
// while some sleeps. In the force pass a block of rows writes its rows'
// particles, the blocks cut by the pairs they step
// (StepWorkspace::row_split); the per-particle passes split the same rows by
// row counts, or by awake counts while some snow sleeps
// (StepWorkspace::particle_split). With two threads the per-particle split, and
// the force split unless DemConfig::force_blocks fixes its count, are made of
// the blocks of two_ended_block_ends(), shared as block_claims.h says.
#include "dem_world.h"

#include <algorithm>
#include <cstdint>

namespace snowdem::solver {

/// Below this many particles a step runs on one thread: the barriers of a
/// parallel region cost more than they save.
inline constexpr std::size_t kParallelMin = 4096;

/// Calls visit(lo, hi) for each stepped interval of rows inside [begin, end)
/// (a block of a split; StepWorkspace::active_rows).
template <class Visit>
void for_active_rows(const DemState& s, std::uint32_t begin, std::uint32_t end, Visit&& visit) {
    const auto& runs = s.work.active_rows;
    // the first interval that ends after begin (binary search over the ends)
    std::size_t lo = 0, hi = runs.size() / 2;
    while (lo < hi) {
        const std::size_t mid = (lo + hi) / 2;
        if (runs[2 * mid + 1] <= begin)
            lo = mid + 1;
        else
            hi = mid;
    }
    for (std::size_t r = lo; 2 * r < runs.size() && runs[2 * r] < end; ++r)
        visit(std::max(runs[2 * r], begin), std::min(runs[2 * r + 1], end));
}

/// Recomputes the stepped rows (from the awake states and the list) and the
/// blocks of both splits; after every rebuild (`same_list` false) and every update
/// of who sleeps (true: the list is the one the stepped rows were found with).
void set_active_rows(const DemConfig& cfg, DemState& s, bool same_list);

}  // namespace snowdem::solver
