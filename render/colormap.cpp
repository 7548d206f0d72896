#include "colormap.h"

#include <algorithm>
#include <cmath>

namespace snowdem::render {

namespace {
struct Stop {
    double s, r, g, b;
};
// Chosen so that every step is visible on white snow and none looks like the
// board's orange top.
constexpr Stop kStops[] = {
    {0.00, 0.94, 0.96, 1.00},  // snow
    {0.06, 0.94, 0.96, 1.00},  // still snow: a settled bed creeps a little everywhere
    {0.15, 0.62, 0.84, 0.98},  // light blue
    {0.40, 0.18, 0.45, 0.90},  // blue
    {0.70, 0.52, 0.18, 0.72},  // violet
    {1.00, 0.86, 0.08, 0.24},  // crimson
};
}  // namespace

Rgba displacement_colour(double s) {
    if (!(s > 0)) s = 0;  // also NaN
    s = std::min(s, 1.0);
    int k = 0;
    while (k + 2 < static_cast<int>(std::size(kStops)) && s > kStops[k + 1].s) ++k;
    const Stop& a = kStops[k];
    const Stop& b = kStops[k + 1];
    const double u = (s - a.s) / (b.s - a.s);
    auto mix = [u](double p, double q) { return static_cast<std::uint8_t>(std::lround(255.0 * (p + u * (q - p)))); };
    return {mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b), 255};
}

}  // namespace snowdem::render
