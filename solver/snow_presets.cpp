#include "snow_presets.h"

#include <algorithm>

namespace snowdem::solver {

namespace {

// Loose spheres, no bonds: today's default snow.
SnowParams powder() { return SnowParams{}; }

// Necks of half the grain radius, a bond about as stiff as the contact
// (k A = 1e9 x 7.9e-5 = 7.9e4 N/m at 20 mm). Its strength, 2 MPa, is a
// calibration: the weakest that keeps the penetration test's force linear
// in the displaced volume over two diameters (docs/validation.md); it is
// above ice's because a dense sphere bed has no pores to collapse into.
SnowParams soft_groomed() {
    SnowParams s;
    s.bond_radius_ratio = 0.5;
    s.bond_normal_stiffness_N_m3 = 1.0e9;
    s.bond_shear_stiffness_N_m3 = 4.0e8;
    s.bond_tensile_strength_Pa = 2.0e6;
    s.bond_shear_strength_Pa = 2.0e6;
    s.bond_gap_m = 1.0e-3;
    return s;
}

// Thicker necks, contacts and bonds ten times stiffer (the time step 3.3x
// shorter) and ten times stronger: the soft preset's force scaled tenfold.
SnowParams hard_groomed() {
    SnowParams s = soft_groomed();
    s.normal_stiffness_N_m = 1.0e6;
    s.bond_radius_ratio = 0.8;
    s.bond_normal_stiffness_N_m3 = 4.0e9;
    s.bond_shear_stiffness_N_m3 = 1.6e9;
    s.bond_tensile_strength_Pa = 2.0e7;
    s.bond_shear_strength_Pa = 2.0e7;
    return s;
}

}  // namespace

std::span<const SnowPreset> snow_presets() {
    static const SnowPreset presets[] = {
        {"powder", powder()},
        {"soft_groomed", soft_groomed()},
        {"hard_groomed", hard_groomed()},
    };
    return presets;
}

const SnowParams* find_snow_preset(std::string_view name) {
    const auto all = snow_presets();
    const auto it = std::find_if(all.begin(), all.end(), [&](const SnowPreset& p) { return p.name == name; });
    return it == all.end() ? nullptr : &it->snow;
}

}  // namespace snowdem::solver
