#include "neighbor_list.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

namespace snowdem::solver {

namespace {

/// Particles binned into cubic cells of edge >= the largest interaction range.
struct CellGrid {
    double origin[3] = {0, 0, 0};
    double cell_m = 1;
    long dims[3] = {1, 1, 1};
    std::vector<std::uint32_t> cell_start;  ///< (cells + 1)
    std::vector<std::uint32_t> members;     ///< particle indices, cell by cell

    long cell_of(const double* x) const {
        long c[3];
        for (int d = 0; d < 3; ++d) {
            c[d] = static_cast<long>((x[d] - origin[d]) / cell_m);
            c[d] = std::clamp(c[d], 0L, dims[d] - 1);
        }
        return (c[0] * dims[1] + c[1]) * dims[2] + c[2];
    }
};

CellGrid make_grid(const Particles& p, double cell_m) {
    CellGrid g;
    g.cell_m = cell_m;
    double lo[3], hi[3];
    for (int d = 0; d < 3; ++d) {
        lo[d] = std::numeric_limits<double>::infinity();
        hi[d] = -lo[d];
    }
    const std::size_t n = p.size();
    for (std::size_t i = 0; i < n; ++i) {
        if (p.flag[i] == kLost) continue;
        for (int d = 0; d < 3; ++d) {
            lo[d] = std::min(lo[d], p.position_m[3 * i + d]);
            hi[d] = std::max(hi[d], p.position_m[3 * i + d]);
        }
    }
    long cells = 1;
    for (int d = 0; d < 3; ++d) {
        if (!(hi[d] >= lo[d])) lo[d] = hi[d] = 0;  // no active particle
        g.origin[d] = lo[d];
        g.dims[d] = static_cast<long>((hi[d] - lo[d]) / cell_m) + 1;
        cells *= g.dims[d];
    }
    if (cells > (1L << 27))
        throw std::runtime_error("neighbour grid too large: particles spread over " + std::to_string(cells) +
                                 " cells");
    std::vector<std::uint32_t> count(cells + 1, 0);
    std::vector<std::uint32_t> cell_index(n);
    for (std::size_t i = 0; i < n; ++i) {
        if (p.flag[i] == kLost) continue;
        cell_index[i] = static_cast<std::uint32_t>(g.cell_of(&p.position_m[3 * i]));
        ++count[cell_index[i] + 1];
    }
    for (long c = 0; c < cells; ++c) count[c + 1] += count[c];
    g.cell_start = count;
    g.members.resize(count[cells]);
    for (std::size_t i = 0; i < n; ++i) {
        if (p.flag[i] == kLost) continue;
        g.members[count[cell_index[i]]++] = static_cast<std::uint32_t>(i);
    }
    return g;
}

struct Row {
    std::size_t begin = 0, end = 0;         // the thread's block of particles
    std::vector<std::uint32_t> neighbor;    // the searched rows' neighbours, in order
    std::vector<std::uint32_t> row_length;  // per particle of the block
};

}  // namespace

// The pairs of `list` whose spring is not zero (the touching ones), as a
// compact list: all the handover to the next list needs. Frees `list`'s pairs,
// so a rebuild's peak holds the compact springs, not two full lists.
NeighborList touching_part(NeighborList& list, std::size_t n) {
    NeighborList kept;
    if (list.row_start.size() != n + 1) return kept;
    kept.row_start.assign(n + 1, 0);
    std::size_t count = 0;
    for (std::size_t k = 0; k < list.pairs(); ++k) {
        const float* s = &list.spring_m[3 * k];
        count += s[0] != 0 || s[1] != 0 || s[2] != 0;
    }
    kept.neighbor.reserve(count);
    kept.spring_m.reserve(3 * count);
    for (std::size_t i = 0; i < n; ++i) {
        for (std::uint32_t k = list.row_start[i]; k < list.row_start[i + 1]; ++k) {
            const float* s = &list.spring_m[3 * k];
            if (s[0] == 0 && s[1] == 0 && s[2] == 0) continue;
            kept.neighbor.push_back(list.neighbor[k]);
            kept.spring_m.insert(kept.spring_m.end(), s, s + 3);
        }
        kept.row_start[i + 1] = static_cast<std::uint32_t>(kept.neighbor.size());
    }
    std::vector<std::uint32_t>().swap(list.row_start);
    std::vector<std::uint32_t>().swap(list.neighbor);
    std::vector<float>().swap(list.spring_m);
    return kept;
}

// Whether particle i is where it was at the list's build (exactly: a particle
// that is not integrated does not move at all).
bool still(const Particles& p, const NeighborList& list, std::size_t i) {
    const double* x = &p.position_m[3 * i];
    const double* r = &list.reference_position_m[3 * i];
    return x[0] == r[0] && x[1] == r[1] && x[2] == r[2];
}

// Rows to search again: a particle that moved, and every particle in a cell
// next to (or in) a cell that holds one. 0 = copy the old row.
std::vector<std::uint8_t> rows_to_search(const Particles& p, const NeighborList& old, const CellGrid& g) {
    const std::size_t n = p.size();
    const long nx = g.dims[0], ny = g.dims[1], nz = g.dims[2];
    std::vector<std::uint8_t> marked(static_cast<std::size_t>(nx * ny * nz), 0);
    std::vector<std::uint8_t> search(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
        if (p.flag[i] == kLost || still(p, old, i)) {
            search[i] = p.flag[i] == kLost;  // a lost row is emptied
            continue;
        }
        search[i] = 1;
        marked[g.cell_of(&p.position_m[3 * i])] = 1;
    }
    // grow the marks by one cell along each axis in turn (3 x 3 x 3 in all)
    std::vector<std::uint8_t> grown(marked.size());
    const long stride[3] = {ny * nz, nz, 1};
    for (int axis = 0; axis < 3; ++axis) {
        const long s = stride[axis], len = g.dims[axis];
        for (long c = 0; c < nx * ny * nz; c += s * len)  // blocks of `len` slices of s cells
            for (long pos = 0; pos < len; ++pos)
                for (long e = c + pos * s; e < c + (pos + 1) * s; ++e)
                    grown[e] = marked[e] | (pos > 0 ? marked[e - s] : 0) | (pos + 1 < len ? marked[e + s] : 0);
        marked.swap(grown);
    }
    for (std::size_t i = 0; i < n; ++i)
        if (!search[i] && p.flag[i] != kLost) search[i] = marked[g.cell_of(&p.position_m[3 * i])];
    return search;
}

void rebuild_neighbor_list(const Particles& p, double skin_m, NeighborList& list, bool keep_still_rows) {
    const std::size_t n = p.size();
    const long builds = list.builds;
    const bool partial = keep_still_rows && list.row_start.size() == n + 1 &&
                         list.reference_position_m.size() == 3 * n && list.skin_m == skin_m;
    // pairs out of contact have zero springs: only the touching ones are
    // handed over, unless still rows are copied whole
    NeighborList old;
    if (partial)
        old = std::move(list);
    else
        old = touching_part(list, n);
    const double cell_m = 2.0 * p.largest_radius_m() + skin_m;
    auto grid = std::make_unique<CellGrid>(make_grid(p, cell_m > 0 ? cell_m : 1.0));
    const std::vector<std::uint8_t> search = partial ? rows_to_search(p, old, *grid) : std::vector<std::uint8_t>();

    // Each thread finds the rows of contiguous blocks of particles; blocks
    // are concatenated in order, so the list does not depend on timing or on
    // where the blocks end. A partial rebuild's blocks hold equal counts of
    // searched rows: those crowd where the snow moves, around the board.
    const int threads = n >= 4096 ? omp_get_max_threads() : 1;  // small systems: one thread
    std::vector<std::size_t> bounds(threads + 1, n);
    bounds[0] = 0;
    if (partial) {
        std::size_t total = 0, seen = 0, i = 0;
        for (std::uint8_t searched : search) total += searched;
        for (int t = 1; t < threads; ++t) {
            while (i < n && seen < total * t / threads) seen += search[i++];
            bounds[t] = i;
        }
    } else {
        for (int t = 1; t < threads; ++t) bounds[t] = n * t / threads;
    }
    std::vector<Row> rows(threads);
#pragma omp parallel num_threads(threads)
    for (int t = omp_get_thread_num(); t < threads; t += omp_get_num_threads()) {
        const std::size_t begin = bounds[t], end = bounds[t + 1];
        Row& row = rows[t];
        row.begin = begin, row.end = end;
        row.row_length.assign(end - begin, 0);
        std::vector<std::uint32_t> found;
        for (std::size_t i = begin; i < end; ++i) {
            if (p.flag[i] == kLost) continue;
            if (partial && !search[i]) {  // copied from the old list below
                row.row_length[i - begin] = old.row_start[i + 1] - old.row_start[i];
                continue;
            }
            const double* xi = &p.position_m[3 * i];
            const double ri = p.radius_m[i];
            const bool i_fixed = p.flag[i] == kFixed;  // (lost particles are not in the grid)
            long c[3];
            for (int d = 0; d < 3; ++d)
                c[d] = std::clamp(static_cast<long>((xi[d] - grid->origin[d]) / grid->cell_m), 0L, grid->dims[d] - 1);
            // the 3 x 3 columns of cells around i; a column's three cells along
            // z are adjacent in the grid, so their members are one run
            const long e_lo = std::max(c[2] - 1, 0L), e_hi = std::min(c[2] + 1, grid->dims[2] - 1);
            std::uint32_t runs[9][2], candidates = 0;
            int run_count = 0;
            for (long a = std::max(c[0] - 1, 0L); a <= std::min(c[0] + 1, grid->dims[0] - 1); ++a)
                for (long b = std::max(c[1] - 1, 0L); b <= std::min(c[1] + 1, grid->dims[1] - 1); ++b) {
                    const long column = (a * grid->dims[1] + b) * grid->dims[2];
                    runs[run_count][0] = grid->cell_start[column + e_lo];
                    runs[run_count][1] = grid->cell_start[column + e_hi + 1];
                    candidates += runs[run_count][1] - runs[run_count][0];
                    ++run_count;
                }
            // every candidate tested without branches (j > i, in range, not
            // both fixed), the accepted ones written at the running count
            if (found.size() < candidates) found.resize(2 * candidates);
            std::uint32_t count = 0;
            for (int r = 0; r < run_count; ++r)
                for (std::uint32_t k = runs[r][0]; k < runs[r][1]; ++k) {
                    const std::uint32_t j = grid->members[k];
                    const double* xj = &p.position_m[3 * j];
                    const double dx = xi[0] - xj[0], dy = xi[1] - xj[1], dz = xi[2] - xj[2];
                    const double cut = ri + p.radius_m[j] + skin_m;
                    found[count] = j;
                    count += static_cast<std::uint32_t>((j > i) & (dx * dx + dy * dy + dz * dz < cut * cut) &
                                                        !(i_fixed & (p.flag[j] == kFixed)));
                }
            std::sort(found.begin(), found.begin() + count);
            row.neighbor.insert(row.neighbor.end(), found.begin(), found.begin() + count);
            row.row_length[i - begin] = count;
        }
    }

    grid.reset();  // done with: before the springs are allocated
    NeighborList next;
    if (partial) {  // into the arrays of the list before the old one: no fresh pages to fault in
        next.row_start.swap(old.spare_row_start);
        next.neighbor.swap(old.spare_neighbor);
        next.spring_m.swap(old.spare_spring_m);
        next.neighbor.clear();
    }
    next.skin_m = skin_m;
    next.builds = builds + 1;
    next.row_start.assign(n + 1, 0);
    {
        std::size_t i = 0;
        for (const Row& row : rows)
            for (std::uint32_t len : row.row_length) {
                next.row_start[i + 1] = next.row_start[i] + len;
                ++i;
            }
        next.neighbor.reserve(next.row_start[n]);
        for (Row& row : rows) {
            if (!partial) {
                next.neighbor.insert(next.neighbor.end(), row.neighbor.begin(), row.neighbor.end());
            } else {  // runs of copied rows from the old list, searched rows from the block's
                auto searched = row.neighbor.begin();
                for (std::size_t i = row.begin; i < row.end;) {
                    std::size_t j = i;
                    while (j < row.end && !search[j]) ++j;
                    next.neighbor.insert(next.neighbor.end(), old.neighbor.begin() + old.row_start[i],
                                         old.neighbor.begin() + old.row_start[j]);
                    for (; j < row.end && search[j]; ++j) {
                        next.neighbor.insert(next.neighbor.end(), searched, searched + row.row_length[j - row.begin]);
                        searched += row.row_length[j - row.begin];
                    }
                    i = j;
                }
            }
            std::vector<std::uint32_t>().swap(row.neighbor);  // peak memory: free as we go
        }
    }
    next.spring_m.assign(3 * next.neighbor.size(), 0.0f);

    // Hand the springs over: old and new rows are both sorted by neighbour.
    const bool have_old = old.row_start.size() == n + 1;
    const auto copied = [&](std::size_t i) { return partial && !search[i] && p.flag[i] != kLost; };
#pragma omp parallel num_threads(threads) if (have_old)
    {
        const std::size_t t = static_cast<std::size_t>(omp_get_thread_num());
        const std::size_t count = static_cast<std::size_t>(omp_get_num_threads());
        const std::size_t lo = have_old ? n * t / count : 0, hi = have_old ? n * (t + 1) / count : 0;
        for (std::size_t i = lo; i < hi;) {
            if (copied(i)) {  // a run of copied rows: their springs as they are, in one copy
                std::size_t j = i + 1;
                while (j < hi && copied(j)) ++j;
                std::copy(old.spring_m.begin() + 3 * std::size_t{old.row_start[i]},
                          old.spring_m.begin() + 3 * std::size_t{old.row_start[j]},
                          next.spring_m.begin() + 3 * std::size_t{next.row_start[i]});
                i = j;
                continue;
            }
            std::uint32_t a = old.row_start[i], a_end = old.row_start[i + 1];
            for (std::uint32_t b = next.row_start[i]; b < next.row_start[i + 1] && a < a_end; ++b) {
                while (a < a_end && old.neighbor[a] < next.neighbor[b]) ++a;
                if (a < a_end && old.neighbor[a] == next.neighbor[b])
                    for (int d = 0; d < 3; ++d) next.spring_m[3 * b + d] = old.spring_m[3 * a + d];
            }
            ++i;
        }
    }
    next.reach = 0;
    for (std::size_t i = 0; i < n; ++i)
        if (next.row_start[i + 1] > next.row_start[i])
            next.reach = std::max(next.reach, next.neighbor[next.row_start[i + 1] - 1] - static_cast<std::uint32_t>(i));
    // the old list is done with: free it (or keep its arrays for the next
    // build) before copying the reference positions
    next.reference_position_m = std::move(partial ? old.reference_position_m : list.reference_position_m);
    if (partial) {
        next.spare_row_start.swap(old.row_start);
        next.spare_neighbor.swap(old.neighbor);
        next.spare_spring_m.swap(old.spring_m);
    }
    old = NeighborList{};
    list = NeighborList{};
    next.reference_position_m.assign(p.position_m.begin(), p.position_m.end());
    list = std::move(next);
}

double max_displacement_since_build(const Particles& p, const NeighborList& list) {
    if (list.reference_position_m.size() != p.position_m.size()) return std::numeric_limits<double>::infinity();
    double max2 = 0;
    const std::size_t n = p.size();
#pragma omp parallel for reduction(max : max2) schedule(static) if (n >= 4096)
    for (std::size_t i = 0; i < n; ++i) {
        if (p.flag[i] != kMobile) continue;
        double d2 = 0;
        for (int d = 0; d < 3; ++d) {
            const double dx = p.position_m[3 * i + d] - list.reference_position_m[3 * i + d];
            d2 += dx * dx;
        }
        max2 = std::max(max2, d2);
    }
    return std::sqrt(max2);
}

std::vector<std::pair<std::uint32_t, std::uint32_t>> brute_force_pairs(const Particles& p, double skin_m) {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
    for (std::uint32_t i = 0; i < p.size(); ++i)
        for (std::uint32_t j = i + 1; j < p.size(); ++j) {
            if (!pair_interacts(p.flag[i], p.flag[j])) continue;
            double d2 = 0;
            for (int d = 0; d < 3; ++d) {
                const double dx = p.position_m[3 * i + d] - p.position_m[3 * j + d];
                d2 += dx * dx;
            }
            const double cut = p.radius_m[i] + p.radius_m[j] + skin_m;
            if (d2 < cut * cut) pairs.emplace_back(i, j);
        }
    return pairs;
}

}  // namespace snowdem::solver
