#include "beam_properties.h"

#include <algorithm>
#include <cmath>

namespace snowdem::solver::flex {

BeamProperties uniform_beam(double length_m, double ei_Nm2, double gj_Nm2, double mass_kg_m, double inertia_kg_m) {
    BeamProperties b;
    b.length_m = length_m;
    b.bending_stiffness_Nm2 = uniform_profile(ei_Nm2);
    b.torsional_stiffness_Nm2 = uniform_profile(gj_Nm2);
    b.mass_per_length_kg_m = uniform_profile(mass_kg_m);
    b.torsional_inertia_kg_m = uniform_profile(inertia_kg_m);
    b.camber_m = uniform_profile(0.0);
    return b;
}

std::string check(const BeamProperties& b) {
    if (!(b.length_m > 0) || !std::isfinite(b.length_m)) return "length_m: must be positive";
    const std::pair<const ProfileTable*, const char*> positive[] = {
        {&b.bending_stiffness_Nm2, "bending_stiffness_Nm2"},
        {&b.torsional_stiffness_Nm2, "torsional_stiffness_Nm2"},
        {&b.mass_per_length_kg_m, "mass_per_length_kg_m"},
        {&b.torsional_inertia_kg_m, "torsional_inertia_kg_m"},
    };
    for (const auto& [table, name] : positive) {
        if (std::string why = check(*table); !why.empty()) return name + (": " + why);
        if (!std::all_of(table->value.begin(), table->value.end(), [](double v) { return v > 0; }))
            return std::string(name) + ": values must be positive";
    }
    if (std::string why = check(b.camber_m); !why.empty()) return "camber_m: " + why;
    return "";
}

}  // namespace snowdem::solver::flex
