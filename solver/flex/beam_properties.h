#pragma once
// The board as a beam along its length x (body frame, origin at the centre,
// x to the nose): bending w(x) normal to the base, twist phi(x) about x.
// Properties are tables along the length; the beam spans [-L/2, L/2].
#include "profile_table.h"

#include <string>

namespace snowdem::solver::flex {

struct BeamProperties {
    double length_m = 1.5;                   ///< tip to tail (m)
    ProfileTable bending_stiffness_Nm2;      ///< EI(x) (N m^2)
    ProfileTable torsional_stiffness_Nm2;    ///< GJ(x) (N m^2)
    ProfileTable mass_per_length_kg_m;       ///< rho A(x) (kg/m)
    ProfileTable torsional_inertia_kg_m;     ///< rho J(x), polar inertia per length (kg m)
    ProfileTable camber_m;                   ///< unloaded base height z0(x): camber > 0, rocker < 0 (m)
};

/// The beam's default discretisation: 30 elements, 31 nodes (5 cm on 1.5 m).
inline constexpr int kDefaultBeamElements = 30;

/// A beam of uniform properties, flat (no camber).
BeamProperties uniform_beam(double length_m, double bending_stiffness_Nm2, double torsional_stiffness_Nm2,
                            double mass_per_length_kg_m, double torsional_inertia_kg_m);

/// "" when valid, else "field: message" (stiffnesses and inertias > 0).
std::string check(const BeamProperties& beam);

}  // namespace snowdem::solver::flex
