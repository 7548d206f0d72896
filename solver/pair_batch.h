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

/// The law's inputs of lanes [m, m + kLawLanes): a harmless pair (unit
/// distance and radii sum, no overlap, no motion, no spring), whose results
/// nobody reads, so the law's blocks may run past m.
template <typename Real>
inline void pad_law_inputs(PairBatch<Real>& b, std::uint32_t m) {
    for (std::uint32_t e = m; e < m + kLawLanes; ++e) {
        b.dist2[e] = b.rsum[e] = b.inv_m_sum[e] = 1;
        b.dx0[e] = b.dx1[e] = b.dx2[e] = b.gap2[e] = b.ri[e] = b.rj[e] = 0;
        b.dv0[e] = b.dv1[e] = b.dv2[e] = b.q0[e] = b.q1[e] = b.q2[e] = b.dw0[e] = b.dw1[e] = b.dw2[e] = 0;
        b.s0[e] = b.s1[e] = b.s2[e] = 0;
    }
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
