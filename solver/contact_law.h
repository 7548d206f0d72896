#pragma once
// The Voigt (spring-dashpot) contact with Coulomb friction (docs/model.md):
// its parameters, and the law (contact_kernel.h) on a contact's geometry for
// the board's contacts.
#include "contact_kernel.h"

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

/// The law's coefficients in the working precision Real, for contact_kernel().
template <typename Real>
LawCoefficients<Real> make_law_coefficients(const ContactParams& p, double dt_s) {
    return {static_cast<Real>(p.normal_stiffness_N_m),
            static_cast<Real>(p.tangential_stiffness_N_m),
            static_cast<Real>(1.0 / p.tangential_stiffness_N_m),
            static_cast<Real>(p.friction),
            static_cast<Real>(p.normal_damping_per_sqrt_kg),
            static_cast<Real>(p.tangential_damping_per_sqrt_kg),
            static_cast<Real>(dt_s)};
}

/// One step of the contact law (contact_kernel(), the sliding spring divided
/// by k_t). `spring_m` is the tangential spring displacement xi kept for this
/// contact (updated in place).
[[gnu::always_inline]] inline ContactForce contact_force(const ContactGeometry& g, const ContactParams& p, double dt_s,
                                                         Eigen::Vector3d& spring_m) {
    const Real3<double> n{g.normal.x(), g.normal.y(), g.normal.z()};
    const Real3<double> vr{g.relative_velocity.x(), g.relative_velocity.y(), g.relative_velocity.z()};
    Real3<double> xi{spring_m.x(), spring_m.y(), spring_m.z()};
    const LawForce<double> f = contact_kernel<SlidingSpring::kDivide>(
        n, g.overlap_m, vr, std::sqrt(g.effective_mass_kg), make_law_coefficients<double>(p, dt_s), xi);
    spring_m = Eigen::Vector3d(xi.x, xi.y, xi.z);
    return {f.normal_N * g.normal, Eigen::Vector3d(f.tangential_N.x, f.tangential_N.y, f.tangential_N.z), f.sliding};
}

}  // namespace snowdem::solver
