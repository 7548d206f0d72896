#pragma once
#include "scenario.h"

namespace snowdem::solver {

/// Duration of the stiffest contact of the snow (docs/model.md): particle-particle,
/// with its bond where the snow is bonded,
/// between the two smallest spheres, m* = m_min / 2 (s).
double shortest_contact_time(const SnowParams& snow);

/// Mass of a sphere of diameter d (kg).
double sphere_mass(const SnowParams& snow, double diameter_m);

}  // namespace snowdem::solver
