#pragma once
// Colour of a snow particle by its displacement from the settled bed: untouched
// snow is near-white, the groove runs light blue -> blue -> violet -> crimson.
// The same map draws the particles and the legend.
#include "image.h"

namespace snowdem::render {

/// Colour at s in [0, 1] (clamped): 0 = untouched, 1 = full scale and beyond.
Rgba displacement_colour(double s);

/// Colour of a displacement (m) on a scale whose top is full_scale_m (m).
inline Rgba displacement_colour(double displacement_m, double full_scale_m) {
    return displacement_colour(full_scale_m > 0 ? displacement_m / full_scale_m : 0.0);
}

}  // namespace snowdem::render
