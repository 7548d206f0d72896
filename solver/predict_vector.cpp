#include "predict_vector.h"

#include "active_region.h"
#include "kick_coefficients.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define SNOWDEM_VECTOR_PREDICT 1
#endif

namespace snowdem::solver {

#if SNOWDEM_VECTOR_PREDICT

namespace {

#define SNOWDEM_AVX512 [[gnu::target("avx512f,avx512dq,bmi2"), gnu::always_inline]] inline

// Eight particles' (n x 3) components are 24 doubles, three vectors: lane l of
// vector q holds component (8q + l) % 3 of particle (8q + l) / 3.

// A per-particle value (one vector of eight) spread over the three component
// vectors: each particle's value three times.
struct Spread {
    __m512d q[3];
};

SNOWDEM_AVX512 Spread spread(__m512d per_particle) {
    const __m512i i0 = _mm512_setr_epi64(0, 0, 0, 1, 1, 1, 2, 2);
    const __m512i i1 = _mm512_setr_epi64(2, 3, 3, 3, 4, 4, 4, 5);
    const __m512i i2 = _mm512_setr_epi64(5, 5, 6, 6, 6, 7, 7, 7);
    return {{_mm512_permutexvar_pd(i0, per_particle), _mm512_permutexvar_pd(i1, per_particle),
             _mm512_permutexvar_pd(i2, per_particle)}};
}

// A per-particle mask (bit p: particle p) as the three component vectors' masks.
struct SpreadMask {
    __mmask8 q[3];
};

SNOWDEM_AVX512 SpreadMask spread(unsigned per_particle) {
    // bit p to bit 3p, then times 0b111 to bits 3p, 3p + 1, 3p + 2 (no carries)
    const std::uint32_t bits = _pdep_u32(per_particle, 0x249249u) * 7u;
    return {{static_cast<__mmask8>(bits), static_cast<__mmask8>(bits >> 8), static_cast<__mmask8>(bits >> 16)}};
}

// Each particle's (c_x + c_y) + c_z from the three component vectors, as the
// scalar loop sums a particle's squares (its first term added to 0 is itself:
// squares are not -0).
SNOWDEM_AVX512 __m512d sum_of_components(__m512d a, __m512d b, __m512d c) {
    // component k of particle p is element 3p + k of the 24: a holds 0..7, b 8..15, c 16..23;
    // permutex2var picks from two vectors (index bit 3: the second)
    const __m512d x_ab = _mm512_permutex2var_pd(a, _mm512_setr_epi64(0, 3, 6, 9, 12, 15, 0, 0), b);
    const __m512d x = _mm512_permutex2var_pd(x_ab, _mm512_setr_epi64(0, 1, 2, 3, 4, 5, 10, 13), c);
    const __m512d y_ab = _mm512_permutex2var_pd(a, _mm512_setr_epi64(1, 4, 7, 10, 13, 0, 0, 0), b);
    const __m512d y = _mm512_permutex2var_pd(y_ab, _mm512_setr_epi64(0, 1, 2, 3, 4, 8, 11, 14), c);
    const __m512d z_ab = _mm512_permutex2var_pd(a, _mm512_setr_epi64(2, 5, 8, 11, 14, 0, 0, 0), b);
    const __m512d z = _mm512_permutex2var_pd(z_ab, _mm512_setr_epi64(0, 1, 2, 3, 4, 9, 12, 15), c);
    return _mm512_add_pd(_mm512_add_pd(x, y), z);
}

// std::max(acc, v) lane by lane: (acc < v) ? v : acc, so a NaN v leaves acc.
SNOWDEM_AVX512 __m512d max_like_std(__m512d acc, __m512d v) {
    return _mm512_mask_blend_pd(_mm512_cmp_pd_mask(acc, v, _CMP_LT_OQ), acc, v);
}

// A byte per particle equal to `value`, as bits.
SNOWDEM_AVX512 unsigned bytes_equal(const std::uint8_t* p, std::uint8_t value) {
    const __m128i bytes = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(p));
    return static_cast<unsigned>(_mm_movemask_epi8(_mm_cmpeq_epi8(bytes, _mm_set1_epi8(static_cast<char>(value))))) &
           0xffu;
}

// The largest lane, combined as std::max would (no NaN reaches here).
SNOWDEM_AVX512 double largest(__m512d v) {
    alignas(64) double lanes[8];
    _mm512_store_pd(lanes, v);
    double m = 0;
    for (double l : lanes) m = m < l ? l : m;
    return m;
}

template <bool kSleepers, bool kRef, bool kKick>
[[gnu::target("avx512f,avx512dq,bmi2")]] VectorPredictResult predict_blocks(const DemConfig& cfg, DemState& s,
                                                                              std::size_t lo, std::size_t hi) {
    Particles& p = s.particles;
    const KickCoefficients kick = kick_coefficients(cfg);
    const bool damp = kick.damp;
    const __m512d v_dt = _mm512_set1_pd(cfg.dt_s), v_half_dt = _mm512_set1_pd(kick.half_dt_s);
    const __m512d v_half = _mm512_set1_pd(0.5), v_decay = _mm512_set1_pd(kick.decay);
    const __m512d v_04 = _mm512_set1_pd(0.4), zero = _mm512_setzero_pd();
    const __m512d v_inf = _mm512_set1_pd(std::numeric_limits<double>::infinity());
    // gravity per component vector: lane l of vector q is component (8q + l) % 3
    const double g0 = cfg.gravity_m_s2.x(), g1 = cfg.gravity_m_s2.y(), g2 = cfg.gravity_m_s2.z();
    const __m512d gravity[3] = {_mm512_setr_pd(g0, g1, g2, g0, g1, g2, g0, g1),
                                _mm512_setr_pd(g2, g0, g1, g2, g0, g1, g2, g0),
                                _mm512_setr_pd(g1, g2, g0, g1, g2, g0, g1, g2)};
    const double* __restrict f_old = s.work.force_old_N.data();  // forces at t (the kick's a_new)
    const double* __restrict t_old = s.work.torque_old_Nm.data();
    const double* __restrict ref = s.neighbors.reference_position_m.data();
    const double* __restrict inv_mass = s.work.inverse_mass_per_kg.data();
    const double* __restrict mass = p.mass_kg.data();
    const double* __restrict rad = p.radius_m.data();
    const std::uint8_t* __restrict flag = p.flag.data();
    std::uint8_t* __restrict awake = s.awake.data();
    double* __restrict x = p.position_m.data();
    double* __restrict v = p.velocity_m_s.data();
    double* __restrict w = p.angular_velocity_rad_s.data();
    double* __restrict f = p.force_N.data();  // the kick's a_old on entry, then the new forces' start
    double* __restrict tq = p.torque_Nm.data();
    __m512d moved2 = zero, speed2 = zero, speed = zero, old_force = zero;
    const std::size_t end = lo + (hi - lo) / 8 * 8;
    for (std::size_t i = lo; i < end; i += 8) {
        const unsigned mobile = bytes_equal(flag + i, kMobile);
        unsigned live = 0xffu, kicked = mobile, moved = mobile;
        if constexpr (kSleepers) {
            // a sleeper is neither kicked nor moved, nor are its forces reset
            live = ~bytes_equal(awake + i, kAsleep) & 0xffu;
            if (live == 0) continue;
            const unsigned is_awake = bytes_equal(awake + i, kAwake), waking = bytes_equal(awake + i, kWaking);
            kicked = mobile & is_awake;
            moved = mobile & (kKick ? (is_awake | waking) : is_awake);
            if (kKick && waking != 0)  // the kick makes a waking particle awake
                for (unsigned l = 0; l < 8; ++l)
                    if (waking >> l & 1u) awake[i + l] = kAwake;
        }
        const __m512d inv_m = _mm512_loadu_pd(inv_mass + i);
        const __m512d r = _mm512_loadu_pd(rad + i);
        const Spread im = spread(inv_m);
        const Spread ii = spread(_mm512_div_pd(inv_m, _mm512_mul_pd(_mm512_mul_pd(v_04, r), r)));
        const Spread m = spread(_mm512_loadu_pd(mass + i));
        const SpreadMask kick_k = spread(kicked), move_k = spread(moved), mobile_k = spread(mobile),
                         live_k = spread(live);
        __m512d v2[3], d2[3];
        const std::size_t o = 3 * i;
        for (int q = 0; q < 3; ++q) {
            const std::size_t c = o + 8 * static_cast<std::size_t>(q);
            const __m512d fn = _mm512_loadu_pd(f_old + c), tn = _mm512_loadu_pd(t_old + c);
            __m512d vq = _mm512_loadu_pd(v + c), wq = _mm512_loadu_pd(w + c);
            if constexpr (kKick) {
                // v += dt/2 (F_new - F_old) / m, w += dt/2 (T_new - T_old) / I
                __m512d vk = _mm512_add_pd(
                    vq, _mm512_mul_pd(_mm512_mul_pd(v_half_dt, _mm512_sub_pd(fn, _mm512_loadu_pd(f + c))), im.q[q]));
                __m512d wk = _mm512_add_pd(
                    wq, _mm512_mul_pd(_mm512_mul_pd(v_half_dt, _mm512_sub_pd(tn, _mm512_loadu_pd(tq + c))), ii.q[q]));
                if (damp) {
                    vk = _mm512_mul_pd(vk, v_decay);
                    wk = _mm512_mul_pd(wk, v_decay);
                }
                vq = _mm512_mask_blend_pd(kick_k.q[q], vq, vk);
                wq = _mm512_mask_blend_pd(kick_k.q[q], wq, wk);
                v2[q] = _mm512_mul_pd(vq, vq);
            }
            // x += (v + a dt/2) dt, v += a dt, w += (T / I) dt
            const __m512d a = _mm512_mul_pd(fn, im.q[q]);
            const __m512d xq = _mm512_loadu_pd(x + c);
            const __m512d xk =
                _mm512_add_pd(xq, _mm512_mul_pd(_mm512_add_pd(vq, _mm512_mul_pd(_mm512_mul_pd(v_half, a), v_dt)), v_dt));
            const __m512d vk = _mm512_add_pd(vq, _mm512_mul_pd(a, v_dt));
            const __m512d wk = _mm512_add_pd(wq, _mm512_mul_pd(_mm512_mul_pd(tn, ii.q[q]), v_dt));
            // (a kicked particle moves: kicked is a subset of moved)
            _mm512_mask_storeu_pd(v + c, move_k.q[q], vk);
            speed = _mm512_max_pd(speed, _mm512_abs_pd(_mm512_mask_blend_pd(move_k.q[q], vq, vk)));
            old_force = _mm512_max_pd(old_force, _mm512_abs_pd(fn));
            _mm512_mask_storeu_pd(w + c, move_k.q[q], wk);
            _mm512_mask_storeu_pd(x + c, move_k.q[q], xk);
            if constexpr (kRef) {
                const __m512d d = _mm512_sub_pd(_mm512_mask_blend_pd(move_k.q[q], xq, xk), _mm512_loadu_pd(ref + c));
                d2[q] = _mm512_mul_pd(d, d);
            }
            // the new forces start at gravity (mobile) or zero
            _mm512_mask_storeu_pd(f + c, live_k.q[q], _mm512_maskz_mul_pd(mobile_k.q[q], m.q[q], gravity[q]));
            _mm512_mask_storeu_pd(tq + c, live_k.q[q], zero);
        }
        if constexpr (kKick) {
            const __m512d sum = sum_of_components(v2[0], v2[1], v2[2]);
            const __m512d finite = _mm512_mask_blend_pd(_mm512_cmp_pd_mask(sum, sum, _CMP_EQ_OQ), v_inf, sum);
            speed2 = max_like_std(speed2, _mm512_maskz_mov_pd(static_cast<__mmask8>(kicked), finite));
        }
        if constexpr (kRef) {
            const __m512d sum = sum_of_components(d2[0], d2[1], d2[2]);
            moved2 = max_like_std(moved2, _mm512_maskz_mov_pd(static_cast<__mmask8>(moved), sum));
        }
    }
    return {end, largest(moved2), largest(speed2), largest(speed), largest(old_force)};
}

}  // namespace

[[gnu::target("avx512f,avx512dq,bmi2")]] double largest_magnitude_vector(const double* a, std::size_t lo, std::size_t hi) {
    __m512d m = _mm512_setzero_pd();
    for (std::size_t k = lo; k < hi; k += 8) {
        const __mmask8 lanes = hi - k >= 8 ? static_cast<__mmask8>(0xff) : static_cast<__mmask8>((1u << (hi - k)) - 1);
        m = _mm512_max_pd(m, _mm512_abs_pd(_mm512_maskz_loadu_pd(lanes, a + k)));
    }
    return largest(m);
}

bool vector_predict_available() {
    return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
           __builtin_cpu_supports("bmi2");
}

VectorPredictResult predict_rows_vector(const DemConfig& cfg, DemState& s, std::size_t lo, std::size_t hi,
                                        bool sleepers, bool ref, bool kick) {
    const int which = (sleepers ? 4 : 0) + (ref ? 2 : 0) + (kick ? 1 : 0);
    switch (which) {
        case 0: return predict_blocks<false, false, false>(cfg, s, lo, hi);
        case 1: return predict_blocks<false, false, true>(cfg, s, lo, hi);
        case 2: return predict_blocks<false, true, false>(cfg, s, lo, hi);
        case 3: return predict_blocks<false, true, true>(cfg, s, lo, hi);
        case 4: return predict_blocks<true, false, false>(cfg, s, lo, hi);
        case 5: return predict_blocks<true, false, true>(cfg, s, lo, hi);
        case 6: return predict_blocks<true, true, false>(cfg, s, lo, hi);
        default: return predict_blocks<true, true, true>(cfg, s, lo, hi);
    }
}

#else  // no x86-64 vector unit to use: the scalar predict does every row

bool vector_predict_available() { return false; }

VectorPredictResult predict_rows_vector(const DemConfig&, DemState&, std::size_t lo, std::size_t, bool, bool, bool) {
    return {lo, 0, 0, 0, 0};
}

double largest_magnitude_vector(const double*, std::size_t, std::size_t) { return 0; }

#endif

}  // namespace snowdem::solver
