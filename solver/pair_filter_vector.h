#pragma once
// The pair pass's filter (pair_forces.cpp) eight listed pairs at a time with
// AVX-512: the same batch, to the bit, as the scalar filter.
//
// Why: the scalar filter ran about 90 instructions a listed pair, copying each
// pair's geometry and spring into the batch whether it touched or not; with
// the touching pairs' velocities it was 46 % of the 100 k bench's samples
// (perf, session 19). Here each pair's x_i - x_j is one subtraction of two
// four-double loads, eight of them are transposed into x, y, z vectors, only
// the touching pairs are compressed into the batch, and the springs' (pairs
// x 3) floats are two loads and two stores a block. (AVX-512 gathers were
// tried first: on the development VM's Zen 5 they ran slower than the scalar
// loads, 12.4 against 15.2 M particle-steps/s.) Measured gain: small at 100 k
// (+1 to +2 % by the medians of interleaved rounds, within the host's noise),
// +8 % at 20 k, and the quick study 5 % sooner (docs/notes/performance-log.md).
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
