#include "contact_law.h"

#include <cmath>
#include <numbers>

namespace snowdem::solver {

double damping_ratio_from_restitution(double restitution) {
    if (restitution >= 1.0) return 0.0;
    const double l = std::log(restitution);
    return -l / std::sqrt(std::numbers::pi * std::numbers::pi + l * l);
}

ContactParams make_contact_params(double kn, double kt, double zeta, double mu, double mu_r) {
    ContactParams p;
    p.normal_stiffness_N_m = kn;
    p.tangential_stiffness_N_m = kt;
    p.damping_ratio = zeta;
    p.friction = mu;
    p.rolling_friction = mu_r;
    p.normal_damping_per_sqrt_kg = 2 * zeta * std::sqrt(kn);
    p.tangential_damping_per_sqrt_kg = 2 * zeta * std::sqrt(kt);
    return p;
}

double contact_duration(double stiffness_N_m, double effective_mass_kg, double damping_ratio) {
    const double omega0 = std::sqrt(stiffness_N_m / effective_mass_kg);
    return std::numbers::pi / (omega0 * std::sqrt(1.0 - damping_ratio * damping_ratio));
}

}  // namespace snowdem::solver
