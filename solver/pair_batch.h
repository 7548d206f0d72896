#pragma once
// One batch of half-list pairs in structure-of-arrays form: what the pair
// pass's filter (pair_forces.cpp, or pair_filter_vector.cpp with AVX-512)
// fills, the contact law reads and writes, and the sum reads.
#include <cstdint>

namespace snowdem::solver {

constexpr std::uint32_t kBatch = 128;  ///< pairs, and rows, per batch: ~34 kB, stays in L1
/// Lanes of a vector filter's stores past the last pair it keeps: every array
/// holds kBatch + kBatchSlack, so eight lanes can be stored at any count <= kBatch.
constexpr std::uint32_t kBatchSlack = 8;

struct PairBatch {
    static constexpr std::uint32_t kSize = kBatch + kBatchSlack;
    std::uint32_t row_of[kSize + 1];  ///< (listed pairs) the row of each listed pair; first a count of row starts
    std::uint32_t i[kSize], j[kSize], k[kSize];  ///< (touching pairs) particles and list index
    double dx0[kSize], dx1[kSize], dx2[kSize], dist2[kSize], rsum[kSize], ri[kSize], rj[kSize];  ///< (m, m^2)
    double dv0[kSize], dv1[kSize], dv2[kSize];  ///< v_i - v_j (m/s)
    double q0[kSize], q1[kSize], q2[kSize];     ///< r_i w_i + r_j w_j (m/s)
    double dw0[kSize], dw1[kSize], dw2[kSize];  ///< w_i - w_j (rad/s), rolling friction only
    double inv_m_sum[kSize];                    ///< 1/m_i + 1/m_j (1/kg)
    double s0[kSize], s1[kSize], s2[kSize];     ///< spring in, then out (m)
    double f0[kSize], f1[kSize], f2[kSize];     ///< force on i (N)
    double ti0[kSize], ti1[kSize], ti2[kSize], tj0[kSize], tj1[kSize], tj2[kSize];  ///< torques (N m)
};

/// b.row_of for the listed pairs of rows [r0, r1) of a half list with row
/// starts `row`: count the rows starting at each pair, then a running sum (a
/// flat loop: rows hold about three pairs, and a loop per row mispredicts its
/// exit nearly every time).
inline void fill_row_of(const std::uint32_t* row, std::uint32_t r0, std::uint32_t r1, PairBatch& b) {
    const std::uint32_t base = row[r0], listed = row[r1] - base;
    std::uint32_t* row_of = b.row_of;
    for (std::uint32_t e = 0; e <= listed; ++e) row_of[e] = 0;
    for (std::uint32_t i = r0 + 1; i < r1; ++i) ++row_of[row[i] - base];
    for (std::uint32_t e = 0, i = r0; e < listed; ++e) row_of[e] = i += row_of[e];
}

}  // namespace snowdem::solver
