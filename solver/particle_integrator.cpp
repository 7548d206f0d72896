#include "particle_integrator.h"

#include "active_region.h"
#include "block_claims.h"
#include "kick_coefficients.h"
#include "predict_vector.h"
#include "stepped_rows.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace snowdem::solver {

namespace {

// The kick of particle i (three components); returns its squared speed if
// integrated, else 0 (NaN as infinite). A waking particle becomes awake.
template <bool kSleepers>
[[gnu::always_inline]] inline double kick_one(const KickCoefficients& c, std::size_t i, bool mobile, double inv_m,
                                              double inv_i, const double* __restrict f_new,
                                              const double* __restrict t_new, const double* f_old,
                                              const double* t_old, std::uint8_t* __restrict awake,
                                              double* __restrict v, double* __restrict w) {
    bool integrate = mobile;
    if constexpr (kSleepers) {
        integrate = integrate && awake[i] == kAwake;
        if (awake[i] == kWaking) awake[i] = kAwake;  // at rest, its forces complete from here on
    }
    double v2 = 0;
    // the particle's three components through pointers: one address
    // computation a particle, not one a component
    const std::size_t o = 3 * i;
    const double* fn = f_new + o;
    const double* tn = t_new + o;
    const double* fo = f_old + o;
    const double* to = t_old + o;
    double* vi = v + o;
    double* wi = w + o;
#pragma GCC unroll 3
    for (int k = 0; k < 3; ++k) {
        double vk = vi[k] + c.half_dt_s * (fn[k] - fo[k]) * inv_m;
        double wk = wi[k] + c.half_dt_s * (tn[k] - to[k]) * inv_i;
        if (c.damp) {
            vk *= c.decay;
            wk *= c.decay;
        }
        vi[k] = integrate ? vk : vi[k];
        wi[k] = integrate ? wk : wi[k];
        v2 += vi[k] * vi[k];
    }
    return !integrate ? 0.0 : v2 == v2 ? v2 : std::numeric_limits<double>::infinity();
}

// Predict of rows [lo, hi), after the pending kick with kKick. Branch-free:
// fixed and mobile particles interleave in cell order, so a branch on the
// flag would mispredict often. Returns the largest squared displacement from
// the list's reference (kRef) and the largest squared speed after the kick.
template <bool kSleepers, bool kRef, bool kKick>
RowPredict predict_rows(const DemConfig& cfg, DemState& s, std::size_t lo, std::size_t hi) {
    Particles& p = s.particles;
    const double dt = cfg.dt_s;
    const KickCoefficients c = kick_coefficients(cfg);
    const double g0 = cfg.gravity_m_s2.x(), g1 = cfg.gravity_m_s2.y(), g2 = cfg.gravity_m_s2.z();
    const double* __restrict f_old = s.work.force_old_N.data();  // forces at t (at t for the kick: its a_new)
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
    double moved2 = 0, speed2 = 0, speed = 0, old_force = 0;
    for (std::size_t i = lo; i < hi; ++i) {
        // a sleeper is neither kicked nor moved, and nothing reads its forces:
        // skipped. A waking one (kWaking) is not: its forces are reset here,
        // before the force pass that first counts them. In a stepped block
        // sleepers come in runs (rows before the awake ones that list them),
        // so this branch is seldom mispredicted.
        if constexpr (kSleepers)
            if (awake[i] == kAsleep) continue;
        const bool mobile = flag[i] == kMobile;
        const double inv_m = inv_mass[i];
        const double inv_i = inv_m / (0.4 * rad[i] * rad[i]);
        if constexpr (kKick)
            speed2 =
                std::max(speed2, kick_one<kSleepers>(c, i, mobile, inv_m, inv_i, f_old, t_old, f, tq, awake, v, w));
        const bool integrate = mobile && (!kSleepers || awake[i] == kAwake);
        double d2 = 0;
        const std::size_t o = 3 * i;  // (pointers to the components, as in the kick)
        const double* fo = f_old + o;
        const double* to = t_old + o;
        double* xi = x + o;
        double* vi = v + o;
        double* wi = w + o;
#pragma GCC unroll 3
        for (int k = 0; k < 3; ++k) {
            const double a = fo[k] * inv_m;
            const double xk = xi[k] + (vi[k] + 0.5 * a * dt) * dt;
            const double vk = vi[k] + a * dt, wk = wi[k] + to[k] * inv_i * dt;
            xi[k] = integrate ? xk : xi[k];
            vi[k] = integrate ? vk : vi[k];
            wi[k] = integrate ? wk : wi[k];
            speed = std::max(speed, std::fabs(vi[k]));
            old_force = std::max(old_force, std::fabs(fo[k]));
            if constexpr (kRef) d2 += (xi[k] - ref[o + k]) * (xi[k] - ref[o + k]);  // (ref is empty without)
        }
        moved2 = std::max(moved2, integrate ? d2 : 0.0);
        double* fi = f + o;
        double* ti = tq + o;
        fi[0] = mobile ? mass[i] * g0 : 0.0;
        fi[1] = mobile ? mass[i] * g1 : 0.0;
        fi[2] = mobile ? mass[i] * g2 : 0.0;
        ti[0] = ti[1] = ti[2] = 0.0;
    }
    return {moved2, speed2, speed, old_force};
}

template <bool kSleepers, bool kRef>
RowPredict predict_rows(const DemConfig& cfg, DemState& s, std::size_t lo, std::size_t hi, bool kick) {
    return kick ? predict_rows<kSleepers, kRef, true>(cfg, s, lo, hi)
                : predict_rows<kSleepers, kRef, false>(cfg, s, lo, hi);
}

template <bool kSleepers>
double kick_rows(const DemConfig& cfg, DemState& s, std::uint32_t lo, std::uint32_t hi) {
    Particles& p = s.particles;
    const KickCoefficients c = kick_coefficients(cfg);
    const double* __restrict fp = p.force_N.data();
    const double* __restrict tp = p.torque_Nm.data();
    const double* __restrict f_old = s.work.force_old_N.data();
    const double* __restrict t_old = s.work.torque_old_Nm.data();
    const double* __restrict inv_mass = s.work.inverse_mass_per_kg.data();
    const double* __restrict rad = p.radius_m.data();
    const std::uint8_t* __restrict flag = p.flag.data();
    std::uint8_t* __restrict awake = s.awake.data();
    double* __restrict v = p.velocity_m_s.data();
    double* __restrict w = p.angular_velocity_rad_s.data();
    double worst2 = 0;
    for (std::size_t i = lo; i < hi; ++i) {
        if constexpr (kSleepers)
            if (awake[i] == kAsleep) continue;  // (as in the predict)
        const double inv_m = inv_mass[i];
        const double inv_i = inv_m / (0.4 * rad[i] * rad[i]);
        worst2 = std::max(worst2, kick_one<kSleepers>(c, i, flag[i] == kMobile, inv_m, inv_i, fp, tp, f_old, t_old,
                                                      awake, v, w));
    }
    return worst2;
}

}  // namespace

RowPredict predict_row_range(const DemConfig& cfg, DemState& s, std::size_t lo, std::size_t hi, bool pending_kick,
                             bool measure_moved) {
    const bool have_ref = measure_moved && s.neighbors.reference_position_m.size() == 3 * s.particles.size();
    const bool sleepers = !s.awake.empty();
    RowPredict v{0, 0, 0, 0};
    if (cfg.fast.vector_predict && hi - lo >= 8 && vector_predict_available()) {  // blocks of eight, then the rest one at a time
        const VectorPredictResult r = predict_rows_vector(cfg, s, lo, hi, sleepers, have_ref, pending_kick);
        v = {r.moved2_m2, r.speed2_m2_s2, r.speed_m_s, r.old_force_N};
        lo = r.end;
    }
    RowPredict r;
    if (sleepers)
        r = have_ref ? predict_rows<true, true>(cfg, s, lo, hi, pending_kick)
                     : predict_rows<true, false>(cfg, s, lo, hi, pending_kick);
    else
        r = have_ref ? predict_rows<false, true>(cfg, s, lo, hi, pending_kick)
                     : predict_rows<false, false>(cfg, s, lo, hi, pending_kick);
    return {std::max(v.moved2_m2, r.moved2_m2), std::max(v.kick_speed2_m2_s2, r.kick_speed2_m2_s2),
            std::max(v.speed_m_s, r.speed_m_s), std::max(v.old_force_N, r.old_force_N)};
}

PredictResult predict_particles(const DemConfig& cfg, DemState& s, bool pending_kick) {
    const bool have_ref = s.neighbors.reference_position_m.size() == 3 * s.particles.size();
    const int blocks = static_cast<int>(s.work.particle_split.size()) - 1;
    double moved2 = 0, speed2 = 0, speed = 0, old_force = 0;
    BlockClaims claims(blocks);
    // the blocks of stepped rows (StepWorkspace::particle_split), taken as
    // block_claims.h says: a particle's predict does not depend on its block
#pragma omp parallel num_threads(std::min(blocks, omp_get_max_threads())) \
    reduction(max : moved2, speed2, speed, old_force)
    for_claimed_blocks(claims, [&](int t) {
        for_active_rows(s, s.work.particle_split[t], s.work.particle_split[t + 1], [&](std::size_t lo, std::size_t hi) {
            const RowPredict r = predict_row_range(cfg, s, lo, hi, pending_kick, true);
            moved2 = std::max(moved2, r.moved2_m2);
            speed2 = std::max(speed2, r.kick_speed2_m2_s2);
            speed = std::max(speed, r.speed_m_s), old_force = std::max(old_force, r.old_force_N);
        });
    });
    return {have_ref ? std::sqrt(moved2) : std::numeric_limits<double>::infinity(), speed2, speed, old_force};
}

double largest_force_component_N(const DemState& s, std::size_t lo, std::size_t hi) {
    const double* f = s.particles.force_N.data();
    if (vector_predict_available()) return largest_magnitude_vector(f, 3 * lo, 3 * hi);
    double m = 0;  // (a NaN is caught by the speed check: a max that skips it is enough here)
#pragma omp simd reduction(max : m)
    for (std::size_t k = 3 * lo; k < 3 * hi; ++k) m = std::max(m, std::fabs(f[k]));
    return m;
}

double next_move_bound_m(const DemConfig& cfg, const MoveBoundTerms& t) {
    const double dt = cfg.dt_s, sqrt3 = std::sqrt(3.0);
    return dt * sqrt3 * (t.speed_m_s + dt * t.inverse_mass_per_kg * (t.force_N + 0.5 * t.old_force_N));
}

double kick_particles(const DemConfig& cfg, DemState& s, std::uint32_t lo, std::uint32_t hi) {
    return s.awake.empty() ? kick_rows<false>(cfg, s, lo, hi) : kick_rows<true>(cfg, s, lo, hi);
}

double kick_all_particles(const DemConfig& cfg, DemState& s) {
    const int blocks = static_cast<int>(s.work.particle_split.size()) - 1;
    double worst2 = 0;
    BlockClaims claims(blocks);
#pragma omp parallel num_threads(std::min(blocks, omp_get_max_threads())) reduction(max : worst2)
    for_claimed_blocks(claims, [&](int t) {
        for_active_rows(s, s.work.particle_split[t], s.work.particle_split[t + 1],
            [&](std::uint32_t lo, std::uint32_t hi) {
            worst2 = std::max(worst2, kick_particles(cfg, s, lo, hi));
        });
    });
    return worst2;
}

}  // namespace snowdem::solver
