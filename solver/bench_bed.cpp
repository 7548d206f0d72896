#include "bench_bed.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace snowdem::solver {

SnowBed make_bench_bed(const SnowParams& snow, long mobile_particles, const BedCache& cache, const Observer& observer) {
    BedParams patch_params;
    patch_params.length_m = 1.0;
    patch_params.width_m = 1.0;
    patch_params.layers = 5;
    patch_params.seed = 7;
    const SnowBed patch = cache.get(snow, patch_params, patch_params.seed, observer);
    const long per_patch = static_cast<long>(patch.particles.count(kMobile));
    const long tiles = std::max(1L, (mobile_particles + per_patch - 1) / per_patch);
    // tiles in a near-square grid, longer along x
    const long ny = std::max(1L, static_cast<long>(std::floor(std::sqrt(tiles / 2.0))));
    const long nx = (tiles + ny - 1) / ny;
    // pitch from the patch's true extent: its open edges slumped outwards
    double lo[2] = {1e9, 1e9}, hi[2] = {-1e9, -1e9};
    for (std::size_t i = 0; i < patch.particles.size(); ++i)
        for (int d = 0; d < 2; ++d) {
            lo[d] = std::min(lo[d], patch.particles.position_m[3 * i + d] - patch.particles.radius_m[i]);
            hi[d] = std::max(hi[d], patch.particles.position_m[3 * i + d] + patch.particles.radius_m[i]);
        }
    const double pitch_x = hi[0] - lo[0] + 0.2 * snow.particle_diameter_m;
    const double pitch_y = hi[1] - lo[1] + 0.2 * snow.particle_diameter_m;

    SnowBed bed;
    bed.snow = snow;
    bed.bed = patch_params;
    bed.bed.length_m = nx * pitch_x;
    bed.bed.width_m = ny * pitch_y;
    bed.seed = patch.seed;
    bed.surface_height_m = patch.surface_height_m;
    bed.key = patch.key + "-tiled-" + std::to_string(nx) + "x" + std::to_string(ny);
    const Particles& src = patch.particles;
    const std::size_t n0 = src.size();
    Particles& p = bed.particles;
    p.resize(n0 * nx * ny);
    std::size_t k = 0;
    for (long ix = 0; ix < nx; ++ix)
        for (long iy = 0; iy < ny; ++iy) {
            const double off[3] = {ix * pitch_x, (iy - 0.5 * (ny - 1)) * pitch_y, 0};
            for (std::size_t i = 0; i < n0; ++i, ++k) {
                for (int d = 0; d < 3; ++d) {
                    p.position_m[3 * k + d] = src.position_m[3 * i + d] + off[d];
                    p.settled_position_m[3 * k + d] = static_cast<float>(p.position_m[3 * k + d]);
                    p.velocity_m_s[3 * k + d] = p.angular_velocity_rad_s[3 * k + d] = 0;
                    p.force_N[3 * k + d] = p.torque_Nm[3 * k + d] = 0;
                }
                p.radius_m[k] = src.radius_m[i];
                p.mass_kg[k] = src.mass_kg[i];
                p.flag[k] = src.flag[i];
            }
            const std::uint32_t base = static_cast<std::uint32_t>(k - n0);
            for (ContactRecord c : patch.contacts) {
                c.i += base;
                c.j += base;
                bed.contacts.push_back(c);
            }
        }
    std::iota(p.id.begin(), p.id.end(), 0u);
    return bed;
}

}  // namespace snowdem::solver
