#pragma once
// The Voigt (spring-dashpot) contact with Coulomb friction (DESIGN.md §3),
// as a pure function of the contact's geometry, its parameters and its
// tangential spring history. Used for particle-particle and particle-board.
#include <Eigen/Core>

namespace snowdem::solver {

/// Coefficients of one kind of contact, validated once.
struct ContactParams {
    double normal_stiffness_N_m = 0;      ///< k_n (N/m)
    double tangential_stiffness_N_m = 0;  ///< k_t (N/m)
    double damping_ratio = 0;             ///< zeta, from the restitution
    double friction = 0;                  ///< Coulomb mu
    double rolling_friction = 0;          ///< mu_r
};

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
inline ContactForce contact_force(const ContactGeometry& g, const ContactParams& p, double dt_s,
                                  Eigen::Vector3d& spring_m) {
    const Eigen::Vector3d& n = g.normal;
    const double vn = g.relative_velocity.dot(n);  // < 0 while approaching
    const Eigen::Vector3d vt = g.relative_velocity - vn * n;
    const double sqrt_m = std::sqrt(g.effective_mass_kg);
    // eta = 2 zeta sqrt(m* k)  (critical damping scaled by zeta)
    const double eta_n = 2.0 * p.damping_ratio * sqrt_m * std::sqrt(p.normal_stiffness_N_m);
    const double eta_t = 2.0 * p.damping_ratio * sqrt_m * std::sqrt(p.tangential_stiffness_N_m);

    // Voigt normal: F_n = k_n delta - eta_n v_n, never pulling (F_n >= 0).
    double fn = p.normal_stiffness_N_m * g.overlap_m - eta_n * vn;
    if (fn < 0) fn = 0;

    // Cundall-Strack spring: rotate xi into the current tangent plane keeping
    // its length, then add the tangential displacement of this step.
    const double xi_len0 = spring_m.norm();
    spring_m -= spring_m.dot(n) * n;
    const double xi_len1 = spring_m.norm();
    if (xi_len1 > 0) spring_m *= xi_len0 / xi_len1;
    spring_m += vt * dt_s;

    // F_t = -k_t xi - eta_t v_t, capped at mu F_n (sliding: xi shrinks to match).
    Eigen::Vector3d ft = -p.tangential_stiffness_N_m * spring_m - eta_t * vt;
    const double ft_len = ft.norm();
    const double cap = p.friction * fn;
    bool sliding = false;
    if (ft_len > cap) {
        sliding = true;
        ft *= ft_len > 0 ? cap / ft_len : 0.0;
        spring_m = -(ft + eta_t * vt) / p.tangential_stiffness_N_m;
    }
    return {fn * n, ft, sliding};
}

}  // namespace snowdem::solver
