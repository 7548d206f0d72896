#include "contact_law.h"

#include <cmath>
#include <numbers>

namespace snowdem::solver {

double damping_ratio_from_restitution(double restitution) {
    if (restitution >= 1.0) return 0.0;
    const double l = std::log(restitution);
    return -l / std::sqrt(std::numbers::pi * std::numbers::pi + l * l);
}

double contact_duration(double stiffness_N_m, double effective_mass_kg, double damping_ratio) {
    const double omega0 = std::sqrt(stiffness_N_m / effective_mass_kg);
    return std::numbers::pi / (omega0 * std::sqrt(1.0 - damping_ratio * damping_ratio));
}

}  // namespace snowdem::solver
