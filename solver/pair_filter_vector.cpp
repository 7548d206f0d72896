#include "pair_filter_vector.h"

#include "active_region.h"

#include <algorithm>

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define SNOWDEM_VECTOR_FILTER 1
#endif

namespace snowdem::solver {

#if SNOWDEM_VECTOR_FILTER

namespace {

#define SNOWDEM_AVX512 [[gnu::target("avx512f,avx512dq,avx512vl,bmi2")]]
#define SNOWDEM_AVX512_INLINE [[gnu::target("avx512f,avx512dq,avx512vl,bmi2"), gnu::always_inline]] inline

// The lanes of a block of eight that hold one of `left` items.
SNOWDEM_AVX512_INLINE __mmask8 first_lanes(std::uint32_t left) {
    return left >= 8 ? static_cast<__mmask8>(0xff) : static_cast<__mmask8>((1u << left) - 1);
}

// The lanes whose pair (ie[l], je[l]) has a lost particle.
SNOWDEM_AVX512_INLINE __mmask8 lost_lanes(const std::uint8_t* flag, const std::uint32_t* ie, const std::uint32_t* je,
                                          __mmask8 lanes) {
    unsigned bits = 0;
    for (int l = 0; l < 8; ++l)
        if ((lanes >> l) & 1) bits |= static_cast<unsigned>(((flag[ie[l]] | flag[je[l]]) & kLost) != 0) << l;
    return static_cast<__mmask8>(bits);
}

// The lanes whose two particles both sleep.
SNOWDEM_AVX512_INLINE __mmask8 asleep_lanes(const std::uint8_t* awake, const std::uint32_t* ie, const std::uint32_t* je,
                                            __mmask8 lanes) {
    unsigned bits = 0;
    for (int l = 0; l < 8; ++l) {
        const std::size_t i = (lanes >> l) & 1 ? ie[l] : ie[0], j = (lanes >> l) & 1 ? je[l] : je[0];
        bits |= static_cast<unsigned>(!(awake[i] | awake[j])) << l;
    }
    return static_cast<__mmask8>(bits & lanes);
}

// A particle's (n x 3) triple as four doubles, the fourth zero (masked: it may lie past the array).
SNOWDEM_AVX512_INLINE __m256d load_triple(const double* base, std::size_t i) {
    return _mm256_maskz_loadu_pd(0x7, base + 3 * i);
}

// Eight triples (x, y, z, -) as three vectors: x of the eight, y, z.
struct Components {
    __m512d c[3];
};

SNOWDEM_AVX512_INLINE Components transpose(const __m256d (&a)[8]) {
    const __m512d a01 = _mm512_insertf64x4(_mm512_castpd256_pd512(a[0]), a[1], 1);
    const __m512d a23 = _mm512_insertf64x4(_mm512_castpd256_pd512(a[2]), a[3], 1);
    const __m512d a45 = _mm512_insertf64x4(_mm512_castpd256_pd512(a[4]), a[5], 1);
    const __m512d a67 = _mm512_insertf64x4(_mm512_castpd256_pd512(a[6]), a[7], 1);
    // x0 x1 x2 x3 y0 y1 y2 y3 (index bit 3: the second vector), and z0 z1 z2 z3 ...
    const __m512i xy = _mm512_setr_epi64(0, 4, 8, 12, 1, 5, 9, 13);
    const __m512i zz = _mm512_setr_epi64(2, 6, 10, 14, 2, 6, 10, 14);
    const __m512d xy03 = _mm512_permutex2var_pd(a01, xy, a23), xy47 = _mm512_permutex2var_pd(a45, xy, a67);
    const __m512d z03 = _mm512_permutex2var_pd(a01, zz, a23), z47 = _mm512_permutex2var_pd(a45, zz, a67);
    return {{_mm512_shuffle_f64x2(xy03, xy47, 0x44), _mm512_shuffle_f64x2(xy03, xy47, 0xee),
             _mm512_shuffle_f64x2(z03, z47, 0x44)}};
}

// Each lane's x_i - x_j as a triple, its radii, and (kFlags) the or of all
// sixteen particles' flags (a lost one is rare: its lane is found apart;
// without kFlags, 0: no listed particle is lost). Lanes outside `lanes`
// (kFull: none) repeat the first pair.
template <bool kFull, bool kFlags>
SNOWDEM_AVX512_INLINE unsigned lane_geometry(const double* x, const double* rad, const std::uint8_t* flag,
                                             const std::uint32_t* ie, const std::uint32_t* je, __mmask8 lanes,
                                             __m256d (&d)[8], double (&ri)[8], double (&rj)[8]) {
    unsigned flags = 0;
    for (int l = 0; l < 8; ++l) {
        const bool in = kFull || ((lanes >> l) & 1);
        const std::size_t i = in ? ie[l] : ie[0], j = in ? je[l] : je[0];
        d[l] = _mm256_sub_pd(load_triple(x, i), load_triple(x, j));
        ri[l] = rad[i], rj[l] = rad[j];
        if constexpr (kFlags) flags |= flag[i] | flag[j];
    }
    return flags;
}

// The lanes in `keep`, in order, stored from dst[0] on (all eight lanes are
// written: the batch's arrays have kBatchSlack lanes to spare).
SNOWDEM_AVX512_INLINE void store_kept(double* dst, __mmask8 keep, __m512d v) {
    _mm512_storeu_pd(dst, _mm512_maskz_compress_pd(keep, v));
}
SNOWDEM_AVX512_INLINE void store_kept(float* dst, __mmask8 keep, __m512d v) {  // (the mixed law's batch)
    _mm256_storeu_ps(dst, _mm512_cvtpd_ps(_mm512_maskz_compress_pd(keep, v)));
}
SNOWDEM_AVX512_INLINE void store_kept(float* dst, __mmask8 keep, __m256 v) {
    _mm256_storeu_ps(dst, _mm256_maskz_compress_ps(keep, v));
}
SNOWDEM_AVX512_INLINE void store_kept(std::uint32_t* dst, __mmask8 keep, __m256i v) {
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(dst), _mm256_maskz_compress_epi32(keep, v));
}

// Component c of eight pairs' springs, from their 24 interleaved floats
// (a: floats 0..15, b: 16..23).
SNOWDEM_AVX512_INLINE __m256 spring_component(__m512 a, __m512 b, int c) {
    const __m512i idx = _mm512_add_epi32(_mm512_setr_epi32(0, 3, 6, 9, 12, 15, 18, 21, 0, 0, 0, 0, 0, 0, 0, 0),
                                         _mm512_set1_epi32(c));
    return _mm512_castps512_ps256(_mm512_permutex2var_ps(a, idx, b));
}

// Eight lanes into a batch of Real: as they are (float), or widened to double.
SNOWDEM_AVX512_INLINE __m512d in_batch(double*, __m256 v) { return _mm512_cvtps_pd(v); }
SNOWDEM_AVX512_INLINE __m256 in_batch(float*, __m256 v) { return v; }

// Eight doubles stored to a batch of Real (float: rounded once).
SNOWDEM_AVX512_INLINE void store8(double* dst, __m512d v) { _mm512_storeu_pd(dst, v); }
SNOWDEM_AVX512_INLINE void store8(float* dst, __m512d v) { _mm256_storeu_ps(dst, _mm512_cvtpd_ps(v)); }
SNOWDEM_AVX512_INLINE void store_zeros8(double* dst) { _mm512_storeu_pd(dst, _mm512_setzero_pd()); }
SNOWDEM_AVX512_INLINE void store_zeros8(float* dst) { _mm256_storeu_ps(dst, _mm256_setzero_ps()); }
SNOWDEM_AVX512_INLINE __m512d load8(const double* src) { return _mm512_loadu_pd(src); }
SNOWDEM_AVX512_INLINE __m512d load8(const float* src) { return _mm512_cvtps_pd(_mm256_loadu_ps(src)); }

// Software prefetches. They change no bit: they only bring lines into the
// caches early. The hardware prefetchers did not keep ahead of this filter's
// loads, which are masked (which they may not learn from): the springs' load
// alone had 21 % of its samples. Fetched ahead by hand, the 100 k bench ran
// about 1.4x as fast on one thread and 1.2x on two. The scalar filter's plain
// loads need no help: the same prefetches gained it nothing
// (docs/notes/performance-log.md). Both helpers stay here,
// inlined with this file's AVX-512 target: moved to a header as plain inline
// functions, the leading edge's loop vanished from the compiled filter
// (objdump: 3 prefetches left of 51) and the bench lost ~10 %.
constexpr std::uint32_t kListAheadPairs = 128;  ///< list and springs: this many listed pairs ahead

// Listed pair e + kListAheadPairs of a batch's `spring` and `neighbor`
// arrays: its springs (to be written) and its partner's index. Called every
// eight pairs: two lines cover eight pairs' 96 bytes of springs, one their 32
// bytes of indices. The addresses may lie past the arrays' ends, where a
// prefetch does nothing: computed as integers, not as pointers past an array.
SNOWDEM_AVX512_INLINE void prefetch_list_ahead(const float* spring, const std::uint32_t* neighbor, std::uint32_t e) {
    const std::uintptr_t s = reinterpret_cast<std::uintptr_t>(spring) + 3 * sizeof(float) * (e + kListAheadPairs);
    const std::uintptr_t j = reinterpret_cast<std::uintptr_t>(neighbor) + sizeof(std::uint32_t) * (e + kListAheadPairs);
    __builtin_prefetch(reinterpret_cast<const void*>(s), 1);
    __builtin_prefetch(reinterpret_cast<const void*>(s + 64), 1);
    __builtin_prefetch(reinterpret_cast<const void*>(j), 0);
}

// The particles that the next batch of rows (as many rows as [r0, r1)) is the
// first to reach: a row lists partners j <= i + reach, so those past
// r1 + reach. Their position, velocity and spin: the filter's and
// load_motion()'s loads (prefetching the force and torque that the sums add
// to as well gained nothing measurable).
SNOWDEM_AVX512_INLINE void prefetch_leading_edge(const DemState& s, std::uint32_t r0, std::uint32_t r1) {
    const Particles& p = s.particles;
    const std::size_t n = p.size();
    const std::size_t lo = std::min<std::size_t>(n, std::size_t{r1} + s.neighbors.reach);
    const std::size_t hi = std::min<std::size_t>(n, lo + (r1 - r0));
    const double* arrays[] = {p.position_m.data(), p.velocity_m_s.data(), p.angular_velocity_rad_s.data()};
    for (std::size_t q = 3 * lo; q < 3 * hi; q += 8)  // eight doubles a cache line
        for (const double* a : arrays) __builtin_prefetch(a + q, 0);
}

// The touching pairs of the listed ones: their particles, list index,
// geometry and springs; every listed spring cleared but a sleeping pair's.
// kLostListed: some listed particle may be lost (StepWorkspace::lost_may_be_listed),
// so each block's flags are read; without it they are not (sixteen byte
// loads a block of eight pairs fewer: the 100 k bench about 2.5 % sooner).
template <bool kSleepers, bool kLostListed, typename Real>
SNOWDEM_AVX512 std::uint32_t keep_touching(DemState& s, std::uint32_t r0, std::uint32_t r1, PairBatch<Real>& b) {
    const Particles& p = s.particles;
    const double* x = p.position_m.data();
    const double* rad = p.radius_m.data();
    const std::uint8_t* flag = p.flag.data();
    const std::uint8_t* awake = s.awake.data();
    const std::uint32_t* row = s.neighbors.row_start.data();
    fill_row_of(row, r0, r1, b.row_of);
    const std::uint32_t base = row[r0], listed = row[r1] - base;
    const std::uint32_t* nb = s.neighbors.neighbor.data() + base;
    float* spring = s.neighbors.spring_m.data() + 3 * static_cast<std::size_t>(base);
    const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
    prefetch_leading_edge(s, r0, r1);
    std::uint32_t m = 0;
    for (std::uint32_t e = 0; e < listed; e += 8) {
        prefetch_list_ahead(spring, nb, e);
        const __mmask8 lanes = first_lanes(listed - e);
        const std::uint32_t* ie = b.row_of + e;
        const std::uint32_t* je = nb + e;
        const __m256i vi = _mm256_maskz_loadu_epi32(lanes, ie);
        const __m256i vj = _mm256_maskz_loadu_epi32(lanes, je);
        // x_i - x_j lane by lane (the same subtraction), then as three vectors
        __m256d d[8];
        double ri_l[8], rj_l[8];
        const unsigned flags = lanes == 0xff
                                   ? lane_geometry<true, kLostListed>(x, rad, flag, ie, je, lanes, d, ri_l, rj_l)
                                   : lane_geometry<false, kLostListed>(x, rad, flag, ie, je, lanes, d, ri_l, rj_l);
        const Components dx = transpose(d);
        const __m512d dx0 = dx.c[0], dx1 = dx.c[1], dx2 = dx.c[2];
        const __m512d ri = _mm512_setr_pd(ri_l[0], ri_l[1], ri_l[2], ri_l[3], ri_l[4], ri_l[5], ri_l[6], ri_l[7]);
        const __m512d rj = _mm512_setr_pd(rj_l[0], rj_l[1], rj_l[2], rj_l[3], rj_l[4], rj_l[5], rj_l[6], rj_l[7]);
        const __m512d dist2 =
            _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(dx0, dx0), _mm512_mul_pd(dx1, dx1)), _mm512_mul_pd(dx2, dx2));
        const __m512d rsum = _mm512_add_pd(ri, rj);
        // !(dist2 >= rsum^2), as the scalar filter tests it
        const __m512d rsum2 = _mm512_mul_pd(rsum, rsum);
        __mmask8 keep = _mm512_mask_cmp_pd_mask(lanes, dist2, rsum2, _CMP_NGE_UQ);
        if (flags & kLost) [[unlikely]] keep &= static_cast<__mmask8>(~lost_lanes(flag, ie, je, lanes));
        __mmask8 sleeping = 0;
        if constexpr (kSleepers) {
            sleeping = asleep_lanes(awake, ie, je, lanes);
            keep &= static_cast<__mmask8>(~sleeping);
        }
        // the springs: 3 floats a pair, 24 a block
        float* sp = spring + 3 * static_cast<std::size_t>(e);
        const std::uint32_t floats = 3 * (listed - e < 8 ? listed - e : 8);
        const auto in_a = static_cast<__mmask16>(floats >= 16 ? 0xffffu : (1u << floats) - 1);
        const auto in_b = static_cast<__mmask8>(floats > 16 ? (1u << (floats - 16)) - 1 : 0u);
        const __m512 sa = _mm512_maskz_loadu_ps(in_a, sp);
        const __m512 sb = _mm512_zextps256_ps512(_mm256_maskz_loadu_ps(in_b, sp + 16));
        const auto s0 = in_batch(b.s0, spring_component(sa, sb, 0));
        const auto s1 = in_batch(b.s1, spring_component(sa, sb, 1));
        const auto s2 = in_batch(b.s2, spring_component(sa, sb, 2));
        // cleared in the list but a sleeping pair's (its three floats: bits 3l, 3l + 1, 3l + 2)
        const std::uint32_t kept_floats = kSleepers ? _pdep_u32(sleeping, 0x249249u) * 7u : 0u;
        _mm512_mask_storeu_ps(sp, static_cast<__mmask16>(in_a & ~kept_floats), _mm512_setzero_ps());
        _mm256_mask_storeu_ps(sp + 16, static_cast<__mmask8>(in_b & ~(kept_floats >> 16)), _mm256_setzero_ps());
        store_kept(b.i + m, keep, vi);
        store_kept(b.j + m, keep, vj);
        store_kept(b.k + m, keep, _mm256_add_epi32(_mm256_set1_epi32(static_cast<int>(base + e)), lane));
        store_kept(b.dx0 + m, keep, dx0), store_kept(b.dx1 + m, keep, dx1), store_kept(b.dx2 + m, keep, dx2);
        store_kept(b.dist2 + m, keep, dist2), store_kept(b.rsum + m, keep, rsum);
        if constexpr (kMixedLaw<Real>) store_kept(b.gap2 + m, keep, _mm512_sub_pd(rsum2, dist2));
        store_kept(b.ri + m, keep, ri), store_kept(b.rj + m, keep, rj);
        store_kept(b.s0 + m, keep, s0), store_kept(b.s1 + m, keep, s1), store_kept(b.s2 + m, keep, s2);
        m += static_cast<std::uint32_t>(__builtin_popcount(keep));
    }
    // the lanes past the last touching pair read particle 0 (radii 0) in load_motion()
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(b.i + m), _mm256_setzero_si256());
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(b.j + m), _mm256_setzero_si256());
    store_zeros8(b.ri + m), store_zeros8(b.rj + m);
    return m;
}

// The m touching pairs' motion: the law's other inputs.
template <bool kRolling, typename Real>
SNOWDEM_AVX512 void load_motion(const DemState& s, std::uint32_t m, PairBatch<Real>& b) {
    const double* v = s.particles.velocity_m_s.data();
    const double* w = s.particles.angular_velocity_rad_s.data();
    const double* inv_m = s.work.inverse_mass_per_kg.data();
    for (std::uint32_t e = 0; e < m; e += 8) {
        __m256d dv[8], wi[8], wj[8];
        alignas(64) double inv_m_l[8];
        for (int l = 0; l < 8; ++l) {
            const std::size_t i = b.i[e + l], j = b.j[e + l];  // (0 past the last pair: keep_touching())
            dv[l] = _mm256_sub_pd(load_triple(v, i), load_triple(v, j));
            wi[l] = load_triple(w, i), wj[l] = load_triple(w, j);
            inv_m_l[l] = inv_m[i] + inv_m[j];
        }
        const Components dvc = transpose(dv), wic = transpose(wi), wjc = transpose(wj);
        const __m512d ri = load8(b.ri + e), rj = load8(b.rj + e);
        Real* dvo[3] = {b.dv0 + e, b.dv1 + e, b.dv2 + e};
        Real* q[3] = {b.q0 + e, b.q1 + e, b.q2 + e};
        Real* dw[3] = {b.dw0 + e, b.dw1 + e, b.dw2 + e};
        for (int c = 0; c < 3; ++c) {
            store8(dvo[c], dvc.c[c]);
            store8(q[c], _mm512_add_pd(_mm512_mul_pd(ri, wic.c[c]), _mm512_mul_pd(rj, wjc.c[c])));
            if constexpr (kRolling) store8(dw[c], _mm512_sub_pd(wic.c[c], wjc.c[c]));
        }
        store8(b.inv_m_sum + e, _mm512_load_pd(inv_m_l));
    }
}

}  // namespace

bool vector_pair_filter_available() {
    return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
           __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("bmi2");
}

template <typename Real>
std::uint32_t filter_pairs_vector(DemState& s, std::uint32_t r0, std::uint32_t r1, PairBatch<Real>& b, bool sleepers,
                                  bool rolling) {
    const bool lost = s.work.lost_may_be_listed;
    std::uint32_t m;
    if (sleepers)
        m = lost ? keep_touching<true, true>(s, r0, r1, b) : keep_touching<true, false>(s, r0, r1, b);
    else
        m = lost ? keep_touching<false, true>(s, r0, r1, b) : keep_touching<false, false>(s, r0, r1, b);
    if (rolling)
        load_motion<true>(s, m, b);
    else
        load_motion<false>(s, m, b);
    return m;
}

#else  // no x86-64 vector unit to use: pair_forces.cpp's scalar filter runs

bool vector_pair_filter_available() { return false; }

template <typename Real>
std::uint32_t filter_pairs_vector(DemState&, std::uint32_t, std::uint32_t, PairBatch<Real>&, bool, bool) {
    return 0;
}

#endif

template std::uint32_t filter_pairs_vector(DemState&, std::uint32_t, std::uint32_t, PairBatch<double>&, bool, bool);
template std::uint32_t filter_pairs_vector(DemState&, std::uint32_t, std::uint32_t, PairBatch<float>&, bool, bool);

}  // namespace snowdem::solver
