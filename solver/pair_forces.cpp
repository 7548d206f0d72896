#include "pair_forces.h"

#include "pair_batch.h"
#include "pair_filter_vector.h"

#include <cmath>

namespace snowdem::solver {

namespace {

// A force on a particle of a later block: left for that block.
[[gnu::noinline]] void leave_for_owner(std::vector<BoundaryForce>& out, std::uint32_t j, double f0, double f1,
                                       double f2, double t0, double t1, double t2) {
    out.push_back({j, {f0, f1, f2}, {t0, t1, t2}});
}

// One pair at a time, rows [begin, end); partners at or beyond own_end are left in `out`.
void reference_rows(const DemConfig& cfg, DemState& s, std::uint32_t begin, std::uint32_t end,
                    std::uint32_t own_end, double* f, double* tq, std::vector<BoundaryForce>& out) {
    const Particles& p = s.particles;
    NeighborList& nl = s.neighbors;
    const LawCoefficients<double> law = make_law_coefficients<double>(cfg.particle, cfg.dt_s);
    const double mu_r = cfg.particle.rolling_friction;
    const double* x = p.position_m.data();
    const double* v = p.velocity_m_s.data();
    const double* w = p.angular_velocity_rad_s.data();
    const double* rad = p.radius_m.data();
    const double* inv_m = s.work.inverse_mass_per_kg.data();
    const std::uint8_t* flag = p.flag.data();
    const std::uint8_t* awake = s.awake.empty() ? nullptr : s.awake.data();
    const std::uint32_t* row = nl.row_start.data();
    const std::uint32_t* nb = nl.neighbor.data();
    float* spring_all = nl.spring_m.data();
    const bool rolling = mu_r > 0;
    for (std::uint32_t i = begin; i < end; ++i) {
        const bool check_awake = awake && !awake[i];
        const double xi0 = x[3 * i], xi1 = x[3 * i + 1], xi2 = x[3 * i + 2];
        const double vi0 = v[3 * i], vi1 = v[3 * i + 1], vi2 = v[3 * i + 2];
        const double wi0 = w[3 * i], wi1 = w[3 * i + 1], wi2 = w[3 * i + 2];
        const double ri = rad[i], inv_mi = inv_m[i];
        for (std::uint32_t k = row[i]; k < row[i + 1]; ++k) {
            const std::uint32_t j = nb[k];
            if (check_awake && !awake[j]) continue;  // two sleepers: skipped, spring kept
            float* spring = spring_all + 3 * k;
            const double dx0 = xi0 - x[3 * j], dx1 = xi1 - x[3 * j + 1], dx2 = xi2 - x[3 * j + 2];
            const double rj = rad[j];
            const double dist2 = dx0 * dx0 + dx1 * dx1 + dx2 * dx2;
            const double rsum = ri + rj;
            if (dist2 >= rsum * rsum || flag[i] == kLost || flag[j] == kLost) {
                spring[0] = spring[1] = spring[2] = 0;
                continue;
            }
            const double dist = std::sqrt(dist2);
            const double inv_dist = 1.0 / dist;
            const Real3<double> n{dx0 * inv_dist, dx1 * inv_dist, dx2 * inv_dist};
            const Real3<double> q{ri * wi0 + rj * w[3 * j], ri * wi1 + rj * w[3 * j + 1], ri * wi2 + rj * w[3 * j + 2]};
            const Real3<double> dv{vi0 - v[3 * j], vi1 - v[3 * j + 1], vi2 - v[3 * j + 2]};
            const Real3<double> vr = pair_contact_velocity(dv, q, n);
            // m* = m_i m_j / (m_i + m_j) = 1 / (w_i + w_j), with w = 0 for a fixed sphere
            const double sqrt_m = 1.0 / std::sqrt(inv_mi + inv_m[j]);
            Real3<double> xi{spring[0], spring[1], spring[2]};  // stored in float, stepped in double
            const LawForce<double> lf =
                contact_kernel<SlidingSpring::kTimesInverse>(n, rsum - dist, vr, sqrt_m, law, xi);
            spring[0] = static_cast<float>(xi.x), spring[1] = static_cast<float>(xi.y);
            spring[2] = static_cast<float>(xi.z);
            const double fn = lf.normal_N;
            const Real3<double>& ft = lf.tangential_N;
            const double f0 = fn * n.x + ft.x, f1 = fn * n.y + ft.y, f2 = fn * n.z + ft.z;
            const Real3<double> c = cross(n, ft);
            const Real3<double> tqi_t = tangential_torque(ri, c), tqj_t = tangential_torque(rj, c);
            double tqi0 = tqi_t.x, tqi1 = tqi_t.y, tqi2 = tqi_t.z;
            double tqj0 = tqj_t.x, tqj1 = tqj_t.y, tqj2 = tqj_t.z;
            if (rolling) {
                const double r0 = wi0 - w[3 * j], r1 = wi1 - w[3 * j + 1], r2 = wi2 - w[3 * j + 2];
                const double w_len = std::sqrt(r0 * r0 + r1 * r1 + r2 * r2);
                if (w_len > 0) {
                    const double cr = rolling_coefficient(mu_r, ri, rj, rsum, fn, w_len);
                    tqi0 -= cr * r0, tqi1 -= cr * r1, tqi2 -= cr * r2;
                    tqj0 += cr * r0, tqj1 += cr * r1, tqj2 += cr * r2;
                }
            }
            // summed pair by pair in list order (the batched pass does the same)
            f[3 * i] += f0, f[3 * i + 1] += f1, f[3 * i + 2] += f2;
            tq[3 * i] += tqi0, tq[3 * i + 1] += tqi1, tq[3 * i + 2] += tqi2;
            if (j < own_end) [[likely]] {
                f[3 * j] -= f0, f[3 * j + 1] -= f1, f[3 * j + 2] -= f2;
                tq[3 * j] += tqj0, tq[3 * j + 1] += tqj1, tq[3 * j + 2] += tqj2;
            } else {
                leave_for_owner(out, j, -f0, -f1, -f2, tqj0, tqj1, tqj2);
            }
        }
    }
}

// Filter: every listed pair of rows [r0, r1) into the batch (pair_batch.h),
// its spring copied in and cleared in the list (a touching pair's is written
// back after the law; one out of contact stays cleared; a pair of two
// sleepers is left as it is). Filled for every listed pair, but only the
// touching ones are kept (the write index advances by 0 or 1). Everything the
// law reads is copied in here, so the law's loop reads only unit-stride
// arrays: gathered per lane, the particles' velocities cost more than the
// law's arithmetic (perf, AVX-512 clone). One flat loop over the pairs, no
// loop per row (fill_row_of). Returns the touching count. With AVX-512,
// filter_pairs_vector() does the same eight pairs at a time.
template <bool kSleepers, bool kRolling, typename Real>
std::uint32_t gather_pairs(DemState& s, std::uint32_t r0, std::uint32_t r1, PairBatch<Real>& __restrict b) {
    const Particles& p = s.particles;
    const double* __restrict x = p.position_m.data();
    const double* __restrict v = p.velocity_m_s.data();
    const double* __restrict w = p.angular_velocity_rad_s.data();
    const double* __restrict inv_m = s.work.inverse_mass_per_kg.data();
    const double* __restrict rad = p.radius_m.data();
    const std::uint8_t* __restrict flag = p.flag.data();
    const std::uint8_t* __restrict awake = s.awake.data();
    const std::uint32_t* __restrict row = s.neighbors.row_start.data();
    const std::uint32_t base = row[r0], listed = row[r1] - base;
    const std::uint32_t* __restrict nb = s.neighbors.neighbor.data() + base;
    float* __restrict spring = s.neighbors.spring_m.data() + 3 * static_cast<std::size_t>(base);
    fill_row_of(row, r0, r1, b.row_of);
    const std::uint32_t* __restrict row_of = b.row_of;
    std::uint32_t m = 0;
    for (std::size_t e = 0; e < listed; ++e) {
        const std::size_t i = row_of[e], j = nb[e];
        const double dx0 = x[3 * i] - x[3 * j], dx1 = x[3 * i + 1] - x[3 * j + 1], dx2 = x[3 * i + 2] - x[3 * j + 2];
        const double ri = rad[i], rj = rad[j];
        const double dist2 = dx0 * dx0 + dx1 * dx1 + dx2 * dx2;
        const double rsum = ri + rj;
        const bool sleeping = kSleepers && !(awake[i] | awake[j]);
        b.i[m] = static_cast<std::uint32_t>(i), b.j[m] = static_cast<std::uint32_t>(j);
        b.k[m] = base + static_cast<std::uint32_t>(e);
        b.dx0[m] = static_cast<Real>(dx0), b.dx1[m] = static_cast<Real>(dx1), b.dx2[m] = static_cast<Real>(dx2);
        b.dist2[m] = static_cast<Real>(dist2), b.rsum[m] = static_cast<Real>(rsum);
        if constexpr (kMixedLaw<Real>) b.gap2[m] = static_cast<Real>(rsum * rsum - dist2);
        b.ri[m] = static_cast<Real>(ri), b.rj[m] = static_cast<Real>(rj);
        const float s0 = spring[3 * e], s1 = spring[3 * e + 1], s2 = spring[3 * e + 2];
        b.s0[m] = s0, b.s1[m] = s1, b.s2[m] = s2;
        if constexpr (kSleepers) {
            spring[3 * e] = sleeping ? s0 : 0.0f, spring[3 * e + 1] = sleeping ? s1 : 0.0f;
            spring[3 * e + 2] = sleeping ? s2 : 0.0f;
        } else {
            spring[3 * e] = spring[3 * e + 1] = spring[3 * e + 2] = 0.0f;
        }
        m += static_cast<std::uint32_t>(!(dist2 >= rsum * rsum) & !((flag[i] | flag[j]) & kLost) & !sleeping);
    }
    // the touching pairs' motion (the law's other inputs): loaded for them only
    for (std::uint32_t e = 0; e < m; ++e) {
        const std::size_t i = b.i[e], j = b.j[e];
        const double ri = b.ri[e], rj = b.rj[e];
        b.dv0[e] = static_cast<Real>(v[3 * i] - v[3 * j]), b.dv1[e] = static_cast<Real>(v[3 * i + 1] - v[3 * j + 1]);
        b.dv2[e] = static_cast<Real>(v[3 * i + 2] - v[3 * j + 2]);
        const double wi0 = w[3 * i], wi1 = w[3 * i + 1], wi2 = w[3 * i + 2];
        const double wj0 = w[3 * j], wj1 = w[3 * j + 1], wj2 = w[3 * j + 2];
        b.q0[e] = static_cast<Real>(ri * wi0 + rj * wj0), b.q1[e] = static_cast<Real>(ri * wi1 + rj * wj1);
        b.q2[e] = static_cast<Real>(ri * wi2 + rj * wj2);
        if constexpr (kRolling) {
            b.dw0[e] = static_cast<Real>(wi0 - wj0), b.dw1[e] = static_cast<Real>(wi1 - wj1);
            b.dw2[e] = static_cast<Real>(wi2 - wj2);
        }
        b.inv_m_sum[e] = static_cast<Real>(inv_m[i] + inv_m[j]);
    }
    return m;
}

template <typename Real>
std::uint32_t gather_pairs(DemState& s, std::uint32_t r0, std::uint32_t r1, PairBatch<Real>& b, bool sleepers,
                           bool rolling) {
    if (sleepers) return rolling ? gather_pairs<true, true>(s, r0, r1, b) : gather_pairs<true, false>(s, r0, r1, b);
    return rolling ? gather_pairs<false, true>(s, r0, r1, b) : gather_pairs<false, false>(s, r0, r1, b);
}

// The contact law (contact_kernel.h) on the batch's touching pairs: a loop
// that vectorises. In double every result is the reference's bit for bit. In
// float (the mixed law) the same operations run on the batch's float inputs,
// twice the lanes a vector, but for the overlap: r_i + r_j - |d| in float
// would lose log2((r_i + r_j) / delta) of its 24 bits (about twelve at a
// bed's 1 um overlaps), so it is (r_i + r_j)^2 - |d|^2, taken in double by the
// filter, over r_i + r_j + |d|: the same quantity to a few float roundings of
// itself.
template <bool kRolling, typename Real>
[[gnu::always_inline]] inline void batch_law(const DemConfig& cfg, std::uint32_t m, PairBatch<Real>& b) {
    const LawCoefficients<Real> law = make_law_coefficients<Real>(cfg.particle, cfg.dt_s);
    const Real mu_r = static_cast<Real>(cfg.particle.rolling_friction);
    const Real one = 1;
    // whole blocks of kLawLanes, the lanes past m padded: a count GCC knows
    // to be a multiple of the vector's lanes needs no remainder loop
    pad_law_inputs<kRolling>(b, m);
    const std::uint32_t lanes = (m + kLawLanes - 1) & ~(kLawLanes - 1);
    // vectorised by GCC as it stands: under `omp simd` the kernel's locals
    // passed by reference would become per-lane arrays (lowered before inlining)
    for (std::uint32_t e = 0; e < lanes; ++e) {
        const Real rsum = b.rsum[e];
        const Real dist = std::sqrt(b.dist2[e]);
        const Real inv_dist = one / dist;
        const Real overlap = kMixedLaw<Real> ? b.gap2[e] / (rsum + dist) : rsum - dist;
        const Real3<Real> n{b.dx0[e] * inv_dist, b.dx1[e] * inv_dist, b.dx2[e] * inv_dist};
        const Real3<Real> vr = pair_contact_velocity<Real>({b.dv0[e], b.dv1[e], b.dv2[e]}, {b.q0[e], b.q1[e], b.q2[e]}, n);
        // m* = 1 / (w_i + w_j), w = 0 for a fixed sphere
        const Real sqrt_m = one / std::sqrt(b.inv_m_sum[e]);
        Real3<Real> xi{b.s0[e], b.s1[e], b.s2[e]};
        const LawForce<Real> lf = contact_kernel<SlidingSpring::kTimesInverse>(n, overlap, vr, sqrt_m, law, xi);
        b.s0[e] = xi.x, b.s1[e] = xi.y, b.s2[e] = xi.z;
        const Real fn = lf.normal_N;
        const Real3<Real> ft{lf.tangential_N.x, lf.tangential_N.y, lf.tangential_N.z};
        b.f0[e] = fn * n.x + ft.x;
        b.f1[e] = fn * n.y + ft.y;
        b.f2[e] = fn * n.z + ft.z;
        const Real ri = b.ri[e], rj = b.rj[e];
        const Real3<Real> c = cross(n, ft);
        const Real3<Real> tqi = tangential_torque(ri, c), tqj = tangential_torque(rj, c);
        Real ti0 = tqi.x, ti1 = tqi.y, ti2 = tqi.z;
        Real tj0 = tqj.x, tj1 = tqj.y, tj2 = tqj.z;
        if constexpr (kRolling) {
            const Real r0 = b.dw0[e], r1 = b.dw1[e], r2 = b.dw2[e];
            const Real w_len = std::sqrt(r0 * r0 + r1 * r1 + r2 * r2);
            const Real cr = rolling_coefficient(mu_r, ri, rj, rsum, fn, w_len);
            ti0 = w_len > 0 ? ti0 - cr * r0 : ti0;
            ti1 = w_len > 0 ? ti1 - cr * r1 : ti1;
            ti2 = w_len > 0 ? ti2 - cr * r2 : ti2;
            tj0 = w_len > 0 ? tj0 + cr * r0 : tj0;
            tj1 = w_len > 0 ? tj1 + cr * r1 : tj1;
            tj2 = w_len > 0 ? tj2 + cr * r2 : tj2;
        }
        b.ti0[e] = ti0, b.ti1[e] = ti1, b.ti2[e] = ti2;
        b.tj0[e] = tj0, b.tj1[e] = tj1, b.tj2[e] = tj2;
    }
}

// The law compiled for SSE2 (any x86-64) and for AVX2 / AVX-512, picked at
// load time by the CPU. The same IEEE operations in each (no FMA
// contraction: this file is built with -ffp-contract=off), so the results do
// not depend on which one runs.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__SANITIZE_ADDRESS__)
#define SNOWDEM_LAW_CLONES [[gnu::target_clones("default", "avx2", "arch=x86-64-v4")]]
#else
#define SNOWDEM_LAW_CLONES
#endif
SNOWDEM_LAW_CLONES void batch_law_plain(const DemConfig& cfg, std::uint32_t m, PairBatch<double>& b) {
    batch_law<false>(cfg, m, b);
}
SNOWDEM_LAW_CLONES void batch_law_rolling(const DemConfig& cfg, std::uint32_t m, PairBatch<double>& b) {
    batch_law<true>(cfg, m, b);
}
SNOWDEM_LAW_CLONES void batch_law_plain(const DemConfig& cfg, std::uint32_t m, PairBatch<float>& b) {
    batch_law<false>(cfg, m, b);
}
SNOWDEM_LAW_CLONES void batch_law_rolling(const DemConfig& cfg, std::uint32_t m, PairBatch<float>& b) {
    batch_law<true>(cfg, m, b);
}

// Sums pair by pair in list order, as the reference does, and writes the
// touching pairs' springs back. One flat loop, like the filter.
template <typename Real>
void scatter_pairs(DemState& s, std::uint32_t own_end, std::uint32_t m, const PairBatch<Real>& __restrict b,
                   double* __restrict f, double* __restrict tq, std::vector<BoundaryForce>& out) {
    float* __restrict spring = s.neighbors.spring_m.data();
    for (std::uint32_t e = 0; e < m; ++e) {
        const std::size_t i = b.i[e], j = b.j[e], k = b.k[e];
        // each particle's three components through one pointer: one address
        // computation a particle, not one a component
        float* sk = spring + 3 * k;
        sk[0] = static_cast<float>(b.s0[e]), sk[1] = static_cast<float>(b.s1[e]), sk[2] = static_cast<float>(b.s2[e]);
        const double f0 = b.f0[e], f1 = b.f1[e], f2 = b.f2[e];
        const double tj0 = b.tj0[e], tj1 = b.tj1[e], tj2 = b.tj2[e];
        double* fi = f + 3 * i;
        double* ti = tq + 3 * i;
        fi[0] += f0, fi[1] += f1, fi[2] += f2;
        ti[0] += static_cast<double>(b.ti0[e]), ti[1] += static_cast<double>(b.ti1[e]);
        ti[2] += static_cast<double>(b.ti2[e]);
        if (j < own_end) [[likely]] {
            double* fj = f + 3 * j;
            double* tqj = tq + 3 * j;
            fj[0] -= f0, fj[1] -= f1, fj[2] -= f2;
            tqj[0] += tj0, tqj[1] += tj1, tqj[2] += tj2;
        } else {
            leave_for_owner(out, static_cast<std::uint32_t>(j), -f0, -f1, -f2, tj0, tj1, tj2);
        }
    }
}

// Rows [begin, end) in batches: filter, law, sums.
template <typename Real>
void batched_rows(const DemConfig& cfg, DemState& s, std::uint32_t begin, std::uint32_t end, std::uint32_t own_end,
                  double* f, double* tq, std::vector<BoundaryForce>& out) {
    const std::uint32_t* row = s.neighbors.row_start.data();
    const bool rolling = cfg.particle.rolling_friction > 0;
    const bool sleepers = !s.awake.empty();
    const bool vector = cfg.fast.vector_pair_filter && vector_pair_filter_available();
    PairBatch<Real> b;
    for (std::uint32_t r0 = begin; r0 < end;) {
        // rows while their pairs fit the batch
        std::uint32_t r1 = r0;
        while (r1 < end && r1 - r0 < kBatch && row[r1 + 1] - row[r0] <= kBatch) ++r1;
        if (r1 == r0) {  // one row longer than a batch (a dense clump): pair by pair, in double
            reference_rows(cfg, s, r0, r0 + 1, own_end, f, tq, out);
            r0 = r0 + 1;
            continue;
        }
        const std::uint32_t m = vector ? filter_pairs_vector(s, r0, r1, b, sleepers, rolling)
                                       : gather_pairs(s, r0, r1, b, sleepers, rolling);
        if (rolling)
            batch_law_rolling(cfg, m, b);
        else
            batch_law_plain(cfg, m, b);
        scatter_pairs(s, own_end, m, b, f, tq, out);
        r0 = r1;
    }
}

}  // namespace

void pair_forces_reference(const DemConfig& cfg, DemState& s, std::uint32_t begin, std::uint32_t end, double* f,
                           double* tq, std::vector<BoundaryForce>& out) {
    reference_rows(cfg, s, begin, end, end, f, tq, out);
}

void pair_forces(const DemConfig& cfg, DemState& s, std::uint32_t begin, std::uint32_t end, double* f, double* tq,
                 std::vector<BoundaryForce>& out) {
    pair_forces(cfg, s, begin, end, end, f, tq, out);
}

void pair_forces(const DemConfig& cfg, DemState& s, std::uint32_t begin, std::uint32_t end, std::uint32_t own_end,
                 double* f, double* tq, std::vector<BoundaryForce>& out) {
    if (cfg.pair_precision == PairPrecision::kMixed)
        batched_rows<float>(cfg, s, begin, end, own_end, f, tq, out);
    else
        batched_rows<double>(cfg, s, begin, end, own_end, f, tq, out);
}

}  // namespace snowdem::solver
