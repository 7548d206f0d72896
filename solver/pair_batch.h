#pragma once
// One batch of half-list pairs in structure-of-arrays form: what the pair
// pass's filter (pair_forces.cpp, or pair_filter_vector.cpp with AVX-512)
// fills, the contact law reads and writes, and the sum reads.
#include <cstdint>

namespace snowdem::solver {

constexpr std::uint32_t kBatch = 128;  ///< pairs, and rows, per batch: ~33 kB in double, stays in L1
/// Lanes past the last pair: every array holds kBatch + kBatchSlack, so a
/// vector filter can store eight lanes at any count <= kBatch, and the law's
/// inputs can be padded to a whole block of kLawLanes (pad_law_inputs()).
constexpr std::uint32_t kBatchSlack = 16;
/// The law runs in blocks of this many pairs (one AVX-512 vector of floats,
/// two of doubles), with no scalar remainder loop (it had a fifth of the
/// mixed law's samples: a batch holds ~75 touching pairs).
constexpr std::uint32_t kLawLanes = 16;

/// Whether a batch of Real is the mixed law's (float), whose filter also
/// fills gap2.
template <typename Real>
constexpr bool kMixedLaw = sizeof(Real) < sizeof(double);

/// Real: the law's working precision (DemConfig::pair_precision): double, or
/// float for the mixed law, whose inputs are differences taken in double
/// (x_i - x_j, v_i - v_j, (r_i + r_j)^2 - |x_i - x_j|^2) rounded once to float.
template <typename Real>
struct PairBatch {
    static constexpr std::uint32_t kSize = kBatch + kBatchSlack;
    std::uint32_t row_of[kSize + 1];  ///< (listed pairs) the row of each listed pair; first a count of row starts
    std::uint32_t i[kSize], j[kSize], k[kSize];  ///< (touching pairs) particles and list index
    alignas(64) Real ri[kSize], rj[kSize];       ///< radii (m)
    alignas(64) Real dx0[kSize], dx1[kSize], dx2[kSize], dist2[kSize], rsum[kSize];  ///< (m, m^2)
    alignas(64) Real gap2[kSize];                ///< (r_i + r_j)^2 - |x_i - x_j|^2 > 0 (m^2), the mixed law's overlap
    alignas(64) Real dv0[kSize], dv1[kSize], dv2[kSize];  ///< v_i - v_j (m/s)
    alignas(64) Real q0[kSize], q1[kSize], q2[kSize];     ///< r_i w_i + r_j w_j (m/s)
    alignas(64) Real dw0[kSize], dw1[kSize], dw2[kSize];  ///< w_i - w_j (rad/s), rolling friction only
    alignas(64) Real inv_m_sum[kSize];                    ///< 1/m_i + 1/m_j (1/kg)
    alignas(64) Real s0[kSize], s1[kSize], s2[kSize];     ///< spring in, then out (m)
    alignas(64) Real f0[kSize], f1[kSize], f2[kSize];     ///< force on i (N)
    alignas(64) Real ti0[kSize], ti1[kSize], ti2[kSize], tj0[kSize], tj1[kSize], tj2[kSize];  ///< torques (N m)
};

/// Lanes [m, m + kLawLanes) of one array set to `value`: a count known at
/// compile time, so each CPU's clone of the law writes it with a few vector
/// stores (an unaligned start) rather than one scalar store a lane.
template <typename Real>
[[gnu::always_inline]] inline void pad_lanes(Real* __restrict a, std::uint32_t m, Real value) {
    Real* __restrict p = a + m;
    for (std::uint32_t l = 0; l < kLawLanes; ++l) p[l] = value;
}

/// The law's inputs of lanes [m, m + kLawLanes): a harmless pair (unit
/// distance and radii sum, no overlap, no motion, no spring), whose results
/// nobody reads, so the law's blocks may run past m. Only the arrays the law
/// reads (gap2 in float, the spin differences with rolling friction). Called
/// by the law itself, so that each CPU's clone of it pads with its own vectors.
template <bool kRolling, typename Real>
[[gnu::always_inline]] inline void pad_law_inputs(PairBatch<Real>& b, std::uint32_t m) {
    const Real one = 1, zero = 0;
    pad_lanes(b.dist2, m, one), pad_lanes(b.rsum, m, one), pad_lanes(b.inv_m_sum, m, one);
    pad_lanes(b.dx0, m, zero), pad_lanes(b.dx1, m, zero), pad_lanes(b.dx2, m, zero);
    pad_lanes(b.ri, m, zero), pad_lanes(b.rj, m, zero);
    pad_lanes(b.dv0, m, zero), pad_lanes(b.dv1, m, zero), pad_lanes(b.dv2, m, zero);
    pad_lanes(b.q0, m, zero), pad_lanes(b.q1, m, zero), pad_lanes(b.q2, m, zero);
    pad_lanes(b.s0, m, zero), pad_lanes(b.s1, m, zero), pad_lanes(b.s2, m, zero);
    if constexpr (kMixedLaw<Real>) pad_lanes(b.gap2, m, zero);
    if constexpr (kRolling) pad_lanes(b.dw0, m, zero), pad_lanes(b.dw1, m, zero), pad_lanes(b.dw2, m, zero);
}

/// row_of (PairBatch::row_of) for the listed pairs of rows [r0, r1) of a half list with row
/// starts `row`: count the rows starting at each pair, then a running sum (a
/// flat loop: rows hold about three pairs, and a loop per row mispredicts its
/// exit nearly every time).
inline void fill_row_of(const std::uint32_t* row, std::uint32_t r0, std::uint32_t r1, std::uint32_t* row_of) {
    const std::uint32_t base = row[r0], listed = row[r1] - base;
    for (std::uint32_t e = 0; e <= listed; ++e) row_of[e] = 0;
    for (std::uint32_t i = r0 + 1; i < r1; ++i) ++row_of[row[i] - base];
    for (std::uint32_t e = 0, i = r0; e < listed; ++e) row_of[e] = i += row_of[e];
}

}  // namespace snowdem::solver
