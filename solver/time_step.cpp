#include "time_step.h"

#include "contact_law.h"

#include <numbers>

namespace snowdem::solver {

double sphere_mass(const SnowParams& snow, double diameter_m) {
    return snow.density_kg_m3 * std::numbers::pi / 6.0 * diameter_m * diameter_m * diameter_m;
}

double shortest_contact_time(const SnowParams& snow) {
    const double m_min = sphere_mass(snow, snow.particle_diameter_m * (1 - snow.diameter_spread));
    return contact_duration(snow.normal_stiffness_N_m, 0.5 * m_min, damping_ratio_from_restitution(snow.restitution));
}

}  // namespace snowdem::solver
