#pragma once
// Verlet neighbour list built on a uniform cell grid: every
// pair closer than r_i + r_j + skin, stored once under its lower index (a
// half list, CSR rows sorted by neighbour). Each entry carries the pair's
// tangential spring, handed over to the new list at every rebuild.
#include "particles.h"

#include <cstdint>
#include <utility>
#include <vector>

namespace snowdem::solver {

struct NeighborList {
    std::vector<std::uint32_t> row_start;     ///< (n + 1) offsets into neighbor
    std::vector<std::uint32_t> neighbor;      ///< (pairs) j > i, sorted within a row
    /// (pairs x 3) tangential spring xi for the force on i (m). Single
    /// precision: it is stored between steps only (the law runs in double);
    /// a spring is at most mu F_n / k_t, so float keeps it to ~1e-13 m, far
    /// below its step increment v_t dt. Saves 12 B a pair (37 B a particle).
    std::vector<float> spring_m;
    std::vector<double> reference_position_m; ///< (n x 3) positions at the last build (m)
    double skin_m = 0;                        ///< (m)
    long builds = 0;
    /// Largest j - i of a listed pair: a pair with partner j is in a row >= j - reach.
    std::uint32_t reach = UINT32_MAX;
    /// The arrays of the list before, kept by rebuilds that keep still rows
    /// (empty otherwise): the next such rebuild writes into them.
    std::vector<std::uint32_t> spare_row_start, spare_neighbor;
    std::vector<float> spare_spring_m;

    std::size_t pairs() const { return neighbor.size(); }
};

/// Whether a pair may interact: neither lost, not both fixed.
inline bool pair_interacts(std::uint8_t fi, std::uint8_t fj) {
    return fi != kLost && fj != kLost && !(fi == kFixed && fj == kFixed);
}

/// Rebuilds `list` for the current positions; springs of pairs present in the
/// old list are kept, new pairs start with a zero spring.
/// keep_still_rows (for beds where most snow sleeps): a row whose particle and
/// every particle in the 27 cells around it are where they were at the last
/// build is copied from the old list instead of searched. It holds every pair
/// a search would find (nobody near it moved), and perhaps a few that have
/// left since, which the force pass filters like any pair out of contact:
/// the forces are the same. The old list is then kept whole during the build.
void rebuild_neighbor_list(const Particles& particles, double skin_m, NeighborList& list,
                           bool keep_still_rows = false);

/// Largest displacement of any mobile particle since the last build (m).
double max_displacement_since_build(const Particles& particles, const NeighborList& list);

/// Reference implementation: every interacting pair (i < j) within r_i + r_j + skin, by brute force.
std::vector<std::pair<std::uint32_t, std::uint32_t>> brute_force_pairs(const Particles& particles,
                                                                       double skin_m);

}  // namespace snowdem::solver
