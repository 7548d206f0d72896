#include "time_step.h"

#include "contact_law.h"

#include <numbers>

namespace snowdem::solver {

double sphere_mass(const SnowParams& snow, double diameter_m) {
    return snow.density_kg_m3 * std::numbers::pi / 6.0 * diameter_m * diameter_m * diameter_m;
}

double shortest_contact_time(const SnowParams& snow) {
    const double d_min = snow.particle_diameter_m * (1 - snow.diameter_spread);
    const double m_min = sphere_mass(snow, d_min);
    // a bonded pair's spring is the contact's and the bond's side by side:
    // k_n + k_bond A, A = pi (lambda r_min)^2 (bonds/bond_law.h)
    const double bond_radius_m = snow.bond_radius_ratio * 0.5 * d_min;
    const double k_bond = snow.bond_radius_ratio > 0
                              ? snow.bond_normal_stiffness_N_m3 * std::numbers::pi * bond_radius_m * bond_radius_m
                              : 0.0;
    return contact_duration(snow.normal_stiffness_N_m + k_bond, 0.5 * m_min,
                            damping_ratio_from_restitution(snow.restitution));
}

}  // namespace snowdem::solver
