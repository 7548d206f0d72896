#pragma once
// The Voigt (spring-dashpot) contact with Coulomb friction (DESIGN.md §3),
// as a pure function of the contact's geometry, its parameters and its
// tangential spring history. Used for particle-particle and particle-board.
#include <Eigen/Core>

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

}  // namespace snowdem::solver
