#pragma once
// The Voigt (spring-dashpot) contact with Coulomb friction (docs/model.md),
// as a pure function of the contact's geometry, its parameters and its
// tangential spring history. Used for particle-particle and particle-board.
#include <Eigen/Core>

#include <cmath>

namespace snowdem::solver {

/// Coefficients of one kind of contact; make with make_contact_params().
struct ContactParams {
    double normal_stiffness_N_m = 0;      ///< k_n (N/m)
    double tangential_stiffness_N_m = 0;  ///< k_t (N/m)
    double damping_ratio = 0;             ///< zeta, from the restitution
    double friction = 0;                  ///< Coulomb mu
    double rolling_friction = 0;          ///< mu_r
    // derived once: eta = 2 zeta sqrt(m* k) = c sqrt(m*)
    double normal_damping_per_sqrt_kg = 0;      ///< 2 zeta sqrt(k_n)
    double tangential_damping_per_sqrt_kg = 0;  ///< 2 zeta sqrt(k_t)
};

/// Validated coefficients with their derived constants.
ContactParams make_contact_params(double normal_stiffness_N_m, double tangential_stiffness_N_m,
                                  double damping_ratio, double friction, double rolling_friction = 0);

/// zeta = -ln e / sqrt(pi^2 + ln^2 e): the damping ratio of a linear
/// spring-dashpot whose restitution (contact ending at zero overlap) is e.
double damping_ratio_from_restitution(double restitution);

/// Contact duration of the linear spring-dashpot to zero overlap:
/// t_c = pi / (omega_0 sqrt(1 - zeta^2)), omega_0 = sqrt(k / m*).
double contact_duration(double stiffness_N_m, double effective_mass_kg, double damping_ratio);

/// The geometry of one contact, computed once by the caller.
struct ContactGeometry {
    Eigen::Vector3d normal;             ///< unit, from the other body towards body i
    double overlap_m;                   ///< delta > 0
    Eigen::Vector3d relative_velocity;  ///< contact-point velocity of i minus the other's (m/s)
    double effective_mass_kg;           ///< m* (kg)
};

/// Force on body i (the other body gets minus this).
struct ContactForce {
    Eigen::Vector3d normal_N;      ///< normal part (N)
    Eigen::Vector3d tangential_N;  ///< tangential part (N)
    bool sliding;                  ///< the Coulomb cap was active
};

/// One step of the contact law. `spring_m` is the tangential spring
/// displacement xi kept for this contact (updated in place).
[[gnu::always_inline]] inline ContactForce contact_force(const ContactGeometry& g, const ContactParams& p, double dt_s,
                                  Eigen::Vector3d& spring_m) {
    const Eigen::Vector3d& n = g.normal;
    const double vn = g.relative_velocity.dot(n);  // < 0 while approaching
    const Eigen::Vector3d vt = g.relative_velocity - vn * n;
    const double sqrt_m = std::sqrt(g.effective_mass_kg);
    // eta = 2 zeta sqrt(m* k)  (critical damping scaled by zeta)
    const double eta_n = p.normal_damping_per_sqrt_kg * sqrt_m;
    const double eta_t = p.tangential_damping_per_sqrt_kg * sqrt_m;

    // Voigt normal: F_n = k_n delta - eta_n v_n, never pulling (F_n >= 0).
    double fn = p.normal_stiffness_N_m * g.overlap_m - eta_n * vn;
    if (fn < 0) fn = 0;

    // Cundall-Strack spring: rotate xi into the current tangent plane keeping
    // its length, then add the tangential displacement of this step.
    const double xi_n = spring_m.dot(n);
    if (xi_n != 0) {
        const double len2_before = spring_m.squaredNorm();
        spring_m -= xi_n * n;
        const double len2_after = spring_m.squaredNorm();
        if (len2_after > 0) spring_m *= std::sqrt(len2_before / len2_after);
    }
    spring_m += vt * dt_s;

    // F_t = -k_t xi - eta_t v_t, capped at mu F_n (sliding: xi shrinks to match).
    Eigen::Vector3d ft = -p.tangential_stiffness_N_m * spring_m - eta_t * vt;
    const double ft2 = ft.squaredNorm();
    const double cap = p.friction * fn;
    bool sliding = false;
    if (ft2 > cap * cap) {
        sliding = true;
        ft *= cap / std::sqrt(ft2);
        spring_m = -(ft + eta_t * vt) / p.tangential_stiffness_N_m;
    }
    return {fn * n, ft, sliding};
}

/// The same law as contact_force(), written in plain doubles for the pair
/// loop: the caller hands in the normal n (unit, towards i), the overlap, the
/// contact-point relative velocity v_r and sqrt(m*); `spring_m` (3 doubles)
/// is updated in place. Writes the tangential force to ft_N and returns the
/// normal force magnitude F_n >= 0. Tested against contact_force() in
/// tests/solver/contact_kernel_test.cpp (the reference implementation).
[[gnu::always_inline]] inline double contact_force_fast(const double* n, double overlap_m, const double* vr,
                                                        double sqrt_m, const ContactParams& p, double dt_s,
                                                        double* spring_m, double* ft_N) {
    const double vn = vr[0] * n[0] + vr[1] * n[1] + vr[2] * n[2];
    const double vt0 = vr[0] - vn * n[0], vt1 = vr[1] - vn * n[1], vt2 = vr[2] - vn * n[2];
    const double eta_n = p.normal_damping_per_sqrt_kg * sqrt_m;
    const double eta_t = p.tangential_damping_per_sqrt_kg * sqrt_m;
    // Voigt normal, no tension
    double fn = p.normal_stiffness_N_m * overlap_m - eta_n * vn;
    fn = fn > 0 ? fn : 0;
    // Cundall-Strack: rotate xi into the tangent plane keeping its length
    double s0 = spring_m[0], s1 = spring_m[1], s2 = spring_m[2];
    const double xi_n = s0 * n[0] + s1 * n[1] + s2 * n[2];
    if (xi_n != 0) {
        const double len2_before = s0 * s0 + s1 * s1 + s2 * s2;
        s0 -= xi_n * n[0];
        s1 -= xi_n * n[1];
        s2 -= xi_n * n[2];
        const double len2_after = s0 * s0 + s1 * s1 + s2 * s2;
        if (len2_after > 0) {
            const double scale = std::sqrt(len2_before / len2_after);
            s0 *= scale;
            s1 *= scale;
            s2 *= scale;
        }
    }
    s0 += vt0 * dt_s;
    s1 += vt1 * dt_s;
    s2 += vt2 * dt_s;
    // F_t = -k_t xi - eta_t v_t, capped at mu F_n
    const double kt = p.tangential_stiffness_N_m;
    double f0 = -kt * s0 - eta_t * vt0, f1 = -kt * s1 - eta_t * vt1, f2 = -kt * s2 - eta_t * vt2;
    const double ft2 = f0 * f0 + f1 * f1 + f2 * f2;
    const double cap = p.friction * fn;
    if (ft2 > cap * cap) {
        const double scale = cap / std::sqrt(ft2);
        f0 *= scale;
        f1 *= scale;
        f2 *= scale;
        const double inv_kt = 1.0 / kt;  // one division, as in the batched law
        s0 = -(f0 + eta_t * vt0) * inv_kt;
        s1 = -(f1 + eta_t * vt1) * inv_kt;
        s2 = -(f2 + eta_t * vt2) * inv_kt;
    }
    spring_m[0] = s0;
    spring_m[1] = s1;
    spring_m[2] = s2;
    ft_N[0] = f0;
    ft_N[1] = f1;
    ft_N[2] = f2;
    return fn;
}

}  // namespace snowdem::solver
