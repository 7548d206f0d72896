#pragma once
// The Voigt (spring-dashpot) contact with Coulomb friction, written once for
// every caller: the board's contacts (contact_force(), contact_law.h), the
// particle pairs one at a time (pair_forces_reference()) and the pair batch's
// vectorised loop, in double or float (pair_forces.cpp). Its branches are
// selects, so that the batch's loop vectorises; for each lane the selected
// value is the one the branchy formula computes, operation for operation
// (IEEE +, *, /, sqrt in the same order), so a caller's results do not depend
// on which loop it sits in. tests/solver/contact_kernel_test.cpp checks it bit
// for bit against the plain formula.
#include <cmath>

namespace snowdem::solver {

/// Three components of a vector in the law's working precision.
template <typename Real>
struct Real3 {
    Real x, y, z;
};

/// How a sliding contact's spring is set from the capped force, xi = -(F_t +
/// eta_t v_t) / k_t: divided by k_t, or times 1/k_t rounded once (one division
/// a law, not one a contact; the pair paths). Not the same bits.
enum class SlidingSpring { kDivide, kTimesInverse };

/// The law's coefficients in its working precision (make_law_coefficients()).
template <typename Real>
struct LawCoefficients {
    Real normal_stiffness_N_m;               ///< k_n
    Real tangential_stiffness_N_m;           ///< k_t
    Real inverse_tangential_stiffness_m_N;   ///< 1/k_t, taken in double
    Real friction;                           ///< mu
    Real normal_damping_per_sqrt_kg;         ///< 2 zeta sqrt(k_n)
    Real tangential_damping_per_sqrt_kg;     ///< 2 zeta sqrt(k_t)
    Real dt_s;                               ///< the step (s)
};

/// One contact's forces on body i: F_n >= 0 along the normal and F_t.
template <typename Real>
struct LawForce {
    Real normal_N;        ///< F_n (N)
    Real3<Real> tangential_N;  ///< F_t (N)
    bool sliding;         ///< the Coulomb cap was active
};

/// One step of the law for a contact with unit normal n (from the other body
/// towards i), overlap delta > 0, contact-point relative velocity v_r (i minus
/// the other) and sqrt(m*). `spring_m`, the tangential spring xi, is updated
/// in place.
template <SlidingSpring kSpring, typename Real>
[[gnu::always_inline]] inline LawForce<Real> contact_kernel(const Real3<Real>& n, Real overlap_m,
                                                            const Real3<Real>& vr, Real sqrt_m,
                                                            const LawCoefficients<Real>& c, Real3<Real>& spring_m) {
    const Real one = 1, zero = 0;
    const Real vn = vr.x * n.x + vr.y * n.y + vr.z * n.z;  // < 0 while approaching
    const Real vt0 = vr.x - vn * n.x, vt1 = vr.y - vn * n.y, vt2 = vr.z - vn * n.z;
    // eta = 2 zeta sqrt(m* k)  (critical damping scaled by zeta)
    const Real eta_n = c.normal_damping_per_sqrt_kg * sqrt_m, eta_t = c.tangential_damping_per_sqrt_kg * sqrt_m;
    // Voigt normal, no tension: F_n = max(k_n delta - eta_n v_n, 0)
    Real fn = c.normal_stiffness_N_m * overlap_m - eta_n * vn;
    fn = fn > 0 ? fn : zero;
    // Cundall-Strack: rotate xi into the tangent plane keeping its length,
    // then add this step's tangential displacement
    Real s0 = spring_m.x, s1 = spring_m.y, s2 = spring_m.z;
    const Real xi_n = s0 * n.x + s1 * n.y + s2 * n.z;
    const Real len2_before = s0 * s0 + s1 * s1 + s2 * s2;
    const Real p0 = s0 - xi_n * n.x, p1 = s1 - xi_n * n.y, p2 = s2 - xi_n * n.z;
    const Real len2_after = p0 * p0 + p1 * p1 + p2 * p2;
    const bool rotate = xi_n != 0;
    const Real keep_any = std::sqrt(len2_before / len2_after);
    const Real keep = (rotate & (len2_after > 0)) ? keep_any : one;
    s0 = rotate ? p0 * keep : s0;
    s1 = rotate ? p1 * keep : s1;
    s2 = rotate ? p2 * keep : s2;
    const Real dt = c.dt_s;
    s0 += vt0 * dt;
    s1 += vt1 * dt;
    s2 += vt2 * dt;
    // F_t = -k_t xi - eta_t v_t, capped at mu F_n (sliding: xi shrinks to match)
    const Real kt = c.tangential_stiffness_N_m;
    Real f0 = -kt * s0 - eta_t * vt0, f1 = -kt * s1 - eta_t * vt1, f2 = -kt * s2 - eta_t * vt2;
    const Real ft2 = f0 * f0 + f1 * f1 + f2 * f2;
    const Real cap = c.friction * fn;
    const bool slide = ft2 > cap * cap;
    const Real cut = cap / std::sqrt(ft2);
    f0 = slide ? f0 * cut : f0;
    f1 = slide ? f1 * cut : f1;
    f2 = slide ? f2 * cut : f2;
    Real sl0, sl1, sl2;
    if constexpr (kSpring == SlidingSpring::kDivide) {
        sl0 = -(f0 + eta_t * vt0) / kt, sl1 = -(f1 + eta_t * vt1) / kt, sl2 = -(f2 + eta_t * vt2) / kt;
    } else {
        const Real inv_kt = c.inverse_tangential_stiffness_m_N;
        sl0 = -(f0 + eta_t * vt0) * inv_kt, sl1 = -(f1 + eta_t * vt1) * inv_kt, sl2 = -(f2 + eta_t * vt2) * inv_kt;
    }
    spring_m.x = slide ? sl0 : s0;
    spring_m.y = slide ? sl1 : s1;
    spring_m.z = slide ? sl2 : s2;
    return {fn, {f0, f1, f2}, slide};
}

/// Contact-point relative velocity of a sphere pair: v_i + w_i x (-r_i n)
/// minus v_j + w_j x (r_j n) = dv - q x n, with dv = v_i - v_j and
/// q = r_i w_i + r_j w_j.
template <typename Real>
[[gnu::always_inline]] inline Real3<Real> pair_contact_velocity(const Real3<Real>& dv, const Real3<Real>& q,
                                                                const Real3<Real>& n) {
    return {dv.x - (q.y * n.z - q.z * n.y), dv.y - (q.z * n.x - q.x * n.z), dv.z - (q.x * n.y - q.y * n.x)};
}

/// Torque on a sphere of radius r from the tangential force at its contact
/// point: -r (n x F_t), with (n x F_t) given.
template <typename Real>
[[gnu::always_inline]] inline Real3<Real> tangential_torque(Real r_m, const Real3<Real>& n_cross_ft) {
    return {-r_m * n_cross_ft.x, -r_m * n_cross_ft.y, -r_m * n_cross_ft.z};
}

/// a x b.
template <typename Real>
[[gnu::always_inline]] inline Real3<Real> cross(const Real3<Real>& a, const Real3<Real>& b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

/// Rolling resistance of a pair: the torque on i is -c (w_i - w_j), on j +c (w_i - w_j),
/// c = mu_r R* F_n / |w_i - w_j| with R* = r_i r_j / (r_i + r_j); only where |w_i - w_j| > 0.
template <typename Real>
[[gnu::always_inline]] inline Real rolling_coefficient(Real rolling_friction, Real ri_m, Real rj_m, Real rsum_m,
                                                       Real fn_N, Real w_len_rad_s) {
    return rolling_friction * (ri_m * rj_m / rsum_m) * fn_N / w_len_rad_s;
}

}  // namespace snowdem::solver
