#pragma once
// Beds built by hand for the run tests: no settling, the same bed every time.
#include "solver/snow_bed.h"
#include "solver/time_step.h"

#include <cmath>

namespace snowdem::test {

// A "bed" that is only the rough floor: fixed 20 mm spheres in a square
// lattice, tops level, on the slope plane. The board slides on it like a block.
inline solver::SnowBed floor_bed(double length_m, double width_m) {
    solver::SnowBed bed;
    bed.bed.length_m = length_m;
    bed.bed.width_m = width_m;
    const double d = bed.snow.particle_diameter_m;
    for (double x = d / 2; x < length_m; x += d)
        for (double y = -width_m / 2 + d / 2; y < width_m / 2; y += d)
            bed.particles.add(x, y, d / 2, d / 2, solver::sphere_mass(bed.snow, d), solver::kFixed);
    bed.surface_height_m = d;
    bed.key = "floor";
    return bed;
}

// The floor with a layer of loose spheres in its hollows, each touching the
// four fixed ones under it (over 4096 particles on 2 m x 0.6 m, so the
// step runs in blocks).
inline solver::SnowBed loose_layer_bed(double length_m, double width_m) {
    solver::SnowBed bed = floor_bed(length_m, width_m);
    const double d = bed.snow.particle_diameter_m;
    const double z = d / 2 + d * std::sqrt(0.5);  // resting on four spheres of a square lattice
    for (double x = d; x + d / 2 < length_m; x += d)
        for (double y = -width_m / 2 + d; y + d / 2 < width_m / 2; y += d)
            bed.particles.add(x, y, z, d / 2, solver::sphere_mass(bed.snow, d), solver::kMobile);
    bed.surface_height_m = z + d / 2;
    bed.key = "loose-layer";
    return bed;
}

}  // namespace snowdem::test
