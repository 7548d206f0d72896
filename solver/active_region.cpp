#include "active_region.h"

#include "board_box.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace snowdem::solver {

namespace {

// Marks mobile particles inside the board's body-frame box grown by `margin`.
void mark_near_board(const BoardBody& b, const Particles& p, double margin_m, std::vector<std::uint8_t>& active) {
    if (b.flex) margin_m += flex::bend_reach_m(*b.flex);  // the bent surface lies within this of the unbent board
    const BoardBox box(b.shape, b.state, p.largest_radius_m() + margin_m);
    const std::size_t n = p.size();
    // plain pointers: a byte store may alias anything, so through the vectors
    // every iteration would load their data pointers again
    const double* x = p.position_m.data();
    const double* radius = p.radius_m.data();
    const std::uint8_t* flag = p.flag.data();
    std::uint8_t* marked = active.data();
#pragma omp parallel for schedule(static) if (n >= 4096)
    for (std::size_t i = 0; i < n; ++i)
        if (flag[i] == kMobile && box.contains(x + 3 * i, radius[i] + margin_m)) marked[i] = 1;
}

// Appends [lo, hi) to ascending intervals, merging it with the last one
// when they overlap or are less than `gap` rows apart.
void add_interval(std::vector<std::uint32_t>& runs, std::uint32_t lo, std::uint32_t hi, std::uint32_t gap) {
    if (!runs.empty() && lo <= runs.back() + gap)
        runs.back() = std::max(runs.back(), hi);
    else
        runs.insert(runs.end(), {lo, hi});
}

// Merges two sets of ascending intervals.
std::vector<std::uint32_t> merge_intervals(const std::vector<std::uint32_t>& a, const std::vector<std::uint32_t>& b) {
    std::vector<std::uint32_t> out;
    std::size_t i = 0, k = 0;
    while (i < a.size() || k < b.size()) {
        const bool from_a = k >= b.size() || (i < a.size() && a[i] < b[k]);
        const std::vector<std::uint32_t>& src = from_a ? a : b;
        std::size_t& at = from_a ? i : k;
        add_interval(out, src[at], src[at + 1], 0);
        at += 2;
    }
    return out;
}

// Rows [i - reach, i] of every marked particle i that was asleep at the last
// update: the only rows that can list it.
std::vector<std::uint32_t> rows_listing_new(const DemState& s, const std::vector<std::uint8_t>& active) {
    const std::uint32_t n = static_cast<std::uint32_t>(active.size());
    const std::uint32_t reach = s.neighbors.reach;
    std::vector<std::uint32_t> runs;
    const std::uint8_t* awake = s.awake.data();
    for (std::uint32_t i = 0; i < n; ++i)
        if (active[i] && awake[i] == kAsleep) add_interval(runs, i >= reach ? i - reach : 0, i + 1, 0);
    return runs;
}

// Grows the marked set by one neighbour-list hop (both directions of the
// half list). Only rows that can hold a pair with a marked particle are
// visited: the stepped rows (they hold every pair of a particle awake at
// the last update) and those that can list a marked particle asleep then.
void dilate(const DemState& s, std::vector<std::uint8_t>& active) {
    const NeighborList& nl = s.neighbors;
    const Particles& p = s.particles;
    const std::vector<std::uint32_t> rows = merge_intervals(s.work.active_rows, rows_listing_new(s, active));
    std::vector<std::uint8_t> grown = active;
    // without branches: whether a partner is marked is a coin toss near the region's edge
    for (std::size_t r = 0; r < rows.size(); r += 2)
        for (std::uint32_t i = rows[r]; i < rows[r + 1]; ++i) {
            const std::uint8_t marked_i = active[i];
            std::uint8_t any_marked = 0;
            for (std::uint32_t k = nl.row_start[i]; k < nl.row_start[i + 1]; ++k) {
                const std::uint32_t j = nl.neighbor[k];
                grown[j] |= marked_i;
                any_marked |= active[j];
            }
            grown[i] |= any_marked;
        }
    const std::size_t n = p.size();
    const std::uint8_t* flag = p.flag.data();
    std::uint8_t* marked = active.data();
    for (std::size_t i = 0; i < n; ++i) marked[i] = grown[i] && flag[i] == kMobile;
}

}  // namespace

void update_active_region(const DemConfig& cfg, DemState& s) {
    Particles& p = s.particles;
    const std::size_t n = p.size();
    const ActiveRegionParams& ar = cfg.active_region;
    const bool first = s.awake.size() != n;
    if (first) s.awake.assign(n, kAwake);
    // seeds: near the board, or awake and moving (translation or surface speed)
    std::vector<std::uint8_t> active(n, 0);
    if (s.board) mark_near_board(*s.board, p, s.t_s < ar.start_s ? ar.start_margin_m : ar.board_margin_m, active);
    const double wake2 = ar.wake_speed_m_s * ar.wake_speed_m_s;
    // (plain pointers, as in mark_near_board)
    double* vel = p.velocity_m_s.data();
    double* spin = p.angular_velocity_rad_s.data();
    const double* radius = p.radius_m.data();
    const std::uint8_t* flag = p.flag.data();
    std::uint8_t* awake = s.awake.data();
    std::uint8_t* marked = active.data();
    // the awake are all in the stepped rows (every row before the first update)
    const std::vector<std::uint32_t> all_rows = {0, static_cast<std::uint32_t>(n)};
    const std::vector<std::uint32_t>& rows = first || s.work.active_rows.empty() ? all_rows : s.work.active_rows;
    for (std::size_t r = 0; r < rows.size(); r += 2)
        for (std::size_t i = rows[r]; i < rows[r + 1]; ++i) {
            if (flag[i] != kMobile || awake[i] == kAsleep) continue;
            const double* v = vel + 3 * i;
            const double* w = spin + 3 * i;
            const double r2 = radius[i] * radius[i];
            const double v2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
            const double w2 = (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]) * r2;
            if (v2 > wake2 || w2 > wake2) marked[i] = 1;
        }
    // awake: the seeds and two neighbour hops around them, so a push reaches
    // awake snow before the next update
    dilate(s, active);
    dilate(s, active);
    long count = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (!marked[i]) {
            if (awake[i] != kAsleep)
                for (int d = 0; d < 3; ++d) vel[3 * i + d] = spin[3 * i + d] = 0;
            awake[i] = kAsleep;
            continue;
        }
        ++count;
        // on the first update every particle is awake and integrated already
        if (awake[i] == kAsleep) awake[i] = first ? kAwake : kWaking;
    }
    s.awake_count = count;
}

std::vector<std::uint32_t> awake_rows(const DemState& s, bool same_list) {
    static_assert(kAsleep == 0, "the OR of awake states is nonzero iff one is not asleep");
    constexpr std::uint32_t kGap = 16;  // rows: a shorter gap is swept rather than split
    const NeighborList& nl = s.neighbors;
    const auto n = static_cast<std::uint32_t>(s.particles.size());
    // candidates: rows [i - reach, i] of each awake i (the only rows that can list it)
    std::vector<std::uint32_t> candidates;
    const bool since_stepped = same_list && !s.work.active_rows.empty();
    for (std::uint32_t i = 0; i < n; ++i)
        if (since_stepped ? s.awake[i] == kWaking : s.awake[i] != kAsleep)
            add_interval(candidates, i >= nl.reach ? i - nl.reach : 0, i + 1, 0);
    // on the list the stepped rows were found with, a row that holds a particle
    // awake then, or a pair with one, is among them: only the woken add rows
    if (since_stepped) candidates = merge_intervals(s.work.active_rows, candidates);
    std::vector<std::uint32_t> runs;
    for (std::size_t r = 0; r < candidates.size(); r += 2)
        for (std::uint32_t i = candidates[r]; i < candidates[r + 1]; ++i) {
            std::uint8_t awake = s.awake[i];
            if (awake == kAsleep)  // (an awake row is stepped whatever its partners)
                for (std::uint32_t k = nl.row_start[i]; k < nl.row_start[i + 1]; ++k) awake |= s.awake[nl.neighbor[k]];
            if (awake != kAsleep) add_interval(runs, i, i + 1, kGap);
        }
    return runs;
}

}  // namespace snowdem::solver
