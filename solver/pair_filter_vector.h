#pragma once
// The pair pass's filter (pair_forces.cpp) eight listed pairs at a time with
// AVX-512: the same batch, to the bit, as the scalar filter.
//
// Why: the scalar filter ran about 90 instructions a listed pair, copying each
// pair's geometry and spring into the batch whether it touched or not; with
// the touching pairs' velocities it took 46 % of the 100 k bench's samples
// (perf). Here each pair's x_i - x_j is one subtraction of two
// four-double loads, eight of them are transposed into x, y, z vectors, only
// the touching pairs are compressed into the batch, and the springs' (pairs
// x 3) floats are two loads and two stores a block. (AVX-512 gathers run
// slower than the scalar loads on Zen 5.) Alone it gains 1-2 % at 100 k, as
// its masked loads wait on memory; with its prefetches (pair_filter_vector.cpp)
// the 100 k bench runs about 1.4x as fast on one thread and 1.2x on two.
#include "dem_world.h"
#include "pair_batch.h"

#include <cstdint>

namespace snowdem::solver {

/// True where this CPU runs the vector filter (AVX-512 F, DQ and VL, BMI2).
bool vector_pair_filter_available();

/// The listed pairs of rows [r0, r1) (at most kBatch of them) into `b`, as
/// pair_forces.cpp's scalar filter does: the touching pairs' geometry, springs
/// and motion in list order, every listed spring cleared in the list but those
/// of two sleepers (with `sleepers`). Returns the touching count. Only call
/// where vector_pair_filter_available().
/// Real: the batch's precision (double, or float for the mixed law).
template <typename Real>
std::uint32_t filter_pairs_vector(DemState& s, std::uint32_t r0, std::uint32_t r1, PairBatch<Real>& b, bool sleepers,
                                  bool rolling);

}  // namespace snowdem::solver
