#pragma once
// Software prefetches for the vector pair filter (pair_filter_vector.cpp).
// They change no bit: they only bring lines into the caches early. The
// hardware prefetchers did not keep ahead of that filter's loads, which are
// masked (which they may not learn from): the springs' load alone had 21 % of
// its samples. Fetched ahead by hand, the 100 k bench ran about 1.4x as fast
// on one thread and 1.2x on two. The scalar filter's plain loads need no
// help: the same prefetches gained it nothing (tests/bench/performance-log.md,
// session 20).
#include "dem_world.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>

namespace snowdem::solver {

/// The list and its springs are read this many listed pairs ahead.
constexpr std::uint32_t kListAheadPairs = 128;

/// The particles that the next batch of rows (as many rows as [r0, r1)) is
/// the first to reach: a row lists partners j <= i + reach, so those from
/// r1 + reach on. Their position, velocity and spin, which the filter reads
/// (prefetching the force and torque that the sums add to as well gained
/// nothing measurable).
inline void prefetch_leading_edge(const DemState& s, std::uint32_t r0, std::uint32_t r1) {
    const Particles& p = s.particles;
    const std::size_t n = p.size();
    const std::size_t lo = std::min<std::size_t>(n, std::size_t{r1} + s.neighbors.reach);
    const std::size_t hi = std::min<std::size_t>(n, lo + (r1 - r0));
    const double* arrays[] = {p.position_m.data(), p.velocity_m_s.data(), p.angular_velocity_rad_s.data()};
    for (std::size_t q = 3 * lo; q < 3 * hi; q += 8)  // eight doubles a cache line
        for (const double* a : arrays) __builtin_prefetch(a + q, 0);
}

/// Listed pair e + kListAheadPairs of a batch's `spring` and `neighbor`
/// arrays: its springs (to be written) and its partner's index. Called every
/// eight pairs: two lines cover eight pairs' 96 bytes of springs, one their
/// 32 bytes of indices.
/// (The addresses may lie past the arrays' ends, where a prefetch does
/// nothing: computed as integers, not as pointers past an array.)
inline void prefetch_list_ahead(const float* spring, const std::uint32_t* neighbor, std::uint32_t e) {
    const std::uintptr_t s = reinterpret_cast<std::uintptr_t>(spring) + 3 * sizeof(float) * (e + kListAheadPairs);
    const std::uintptr_t j = reinterpret_cast<std::uintptr_t>(neighbor) + sizeof(std::uint32_t) * (e + kListAheadPairs);
    __builtin_prefetch(reinterpret_cast<const void*>(s), 1);
    __builtin_prefetch(reinterpret_cast<const void*>(s + 64), 1);
    __builtin_prefetch(reinterpret_cast<const void*>(j), 0);
}

}  // namespace snowdem::solver
