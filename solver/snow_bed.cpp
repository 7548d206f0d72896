// Deposition and settling of a snow bed (docs/model.md, the slope and the bed).
#include "snow_bed.h"

#include "bonds/bond_set.h"
#include "dem_world.h"
#include "errors.h"
#include "rng.h"
#include "time_step.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numeric>

namespace snowdem::solver {

namespace {

/// The deposition lattice: a square base of fixed spheres (spacing = mean
/// diameter) and `layers` loose layers on a lattice wide enough that the
/// largest spheres do not overlap, odd layers shifted by half a cell.
struct Lattice {
    double base_spacing_m, spacing_m;
    long base_nx, base_ny, nx, ny;
};

Lattice lattice(const SnowParams& snow, const BedParams& bed) {
    Lattice l;
    l.base_spacing_m = snow.particle_diameter_m;
    l.spacing_m = snow.particle_diameter_m * (1 + snow.diameter_spread) * 1.04;
    l.base_nx = std::max(1L, std::lround(bed.length_m / l.base_spacing_m));
    l.base_ny = std::max(1L, std::lround(bed.width_m / l.base_spacing_m));
    l.nx = std::max(1L, static_cast<long>(bed.length_m / l.spacing_m));
    l.ny = std::max(1L, static_cast<long>(bed.width_m / l.spacing_m));
    return l;
}

long layer_count(const Lattice& l, int layer) { return layer % 2 ? (l.nx - 1) * (l.ny - 1) : l.nx * l.ny; }

// Mean over 5 cm columns (10 cm from the bed's sides) of the highest sphere top (m).
double surface_height(const Particles& p, const BedParams& bed) {
    const double col = 0.05, margin = 0.1;
    const long nx = std::max(1L, static_cast<long>((bed.length_m - 2 * margin) / col));
    const long ny = std::max(1L, static_cast<long>((bed.width_m - 2 * margin) / col));
    std::vector<double> top(nx * ny, -1e9);
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.flag[i] == kLost) continue;
        const long cx = static_cast<long>(std::floor((p.position_m[3 * i] - margin) / col));
        const long cy = static_cast<long>(std::floor((p.position_m[3 * i + 1] + bed.width_m / 2 - margin) / col));
        if (cx < 0 || cy < 0 || cx >= nx || cy >= ny) continue;
        top[cx * ny + cy] = std::max(top[cx * ny + cy], p.position_m[3 * i + 2] + p.radius_m[i]);
    }
    double sum = 0;
    long count = 0;
    for (double h : top)
        if (h > -1e8) sum += h, ++count;
    return count ? sum / count : 0.0;
}

Particles deposit(const SnowParams& snow, const BedParams& bed, std::uint64_t seed) {
    const Lattice l = lattice(snow, bed);
    Rng rng(seed);
    Particles p;
    const double d0 = snow.particle_diameter_m, s = snow.diameter_spread;
    auto radius = [&] { return 0.5 * d0 * rng.uniform(1 - s, 1 + s); };
    // rough floor: fixed spheres with jittered heights
    for (long ix = 0; ix < l.base_nx; ++ix)
        for (long iy = 0; iy < l.base_ny; ++iy) {
            const double r = radius();
            p.add((ix + 0.5) * l.base_spacing_m, -bed.width_m / 2 + (iy + 0.5) * l.base_spacing_m,
                  r * (1 + rng.uniform(-0.15, 0.15)), r, sphere_mass(snow, 2 * r), kFixed);
        }
    // loose layers, lowest first
    const double z0 = d0 * (1 + s) * 1.2 + 0.5 * l.spacing_m;
    for (int k = 0; k < bed.layers; ++k) {
        const double shift = k % 2 ? 0.5 * l.spacing_m : 0.0;
        const long nx = k % 2 ? l.nx - 1 : l.nx, ny = k % 2 ? l.ny - 1 : l.ny;
        const double x0 = 0.5 * (bed.length_m - l.nx * l.spacing_m) + 0.5 * l.spacing_m + shift;
        const double y0 = -0.5 * l.ny * l.spacing_m + 0.5 * l.spacing_m + shift;
        const double jitter = 0.01 * l.spacing_m;
        for (long ix = 0; ix < nx; ++ix)
            for (long iy = 0; iy < ny; ++iy) {
                const double r = radius();
                p.add(x0 + ix * l.spacing_m + rng.uniform(-jitter, jitter),
                      y0 + iy * l.spacing_m + rng.uniform(-jitter, jitter), z0 + k * l.spacing_m, r,
                      sphere_mass(snow, 2 * r), kMobile);
            }
    }
    return p;
}

// Touching pairs of the list, with their springs.
std::vector<ContactRecord> touching_pairs(const Particles& p, const NeighborList& nl) {
    std::vector<ContactRecord> out;
    for (std::uint32_t i = 0; i + 1 < nl.row_start.size(); ++i)
        for (std::uint32_t k = nl.row_start[i]; k < nl.row_start[i + 1]; ++k) {
            const float* s = &nl.spring_m[3 * k];
            if (s[0] == 0 && s[1] == 0 && s[2] == 0) continue;
            const std::uint32_t j = nl.neighbor[k];
            if (p.flag[i] == kLost || p.flag[j] == kLost) continue;
            out.push_back({i, j, {s[0], s[1], s[2]}});
        }
    return out;
}

// Drops lost particles and puts the rest in cell order (x, then y, then z
// cells of one diameter) for locality; contacts follow their particles.
void compact_and_sort(SnowBed& bed) {
    Particles& p = bed.particles;
    const double cell = bed.snow.particle_diameter_m;
    std::vector<std::uint32_t> order;
    std::vector<long> key(p.size());
    for (std::uint32_t i = 0; i < p.size(); ++i) {
        if (p.flag[i] == kLost) continue;
        order.push_back(i);
        const long cx = static_cast<long>(std::floor(p.position_m[3 * i] / cell)) + (1L << 20);
        const long cy = static_cast<long>(std::floor(p.position_m[3 * i + 1] / cell)) + (1L << 20);
        const long cz = static_cast<long>(std::floor(p.position_m[3 * i + 2] / cell)) + (1L << 20);
        key[i] = (cx << 42) | (cy << 21) | cz;
    }
    std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return key[a] < key[b]; });
    std::vector<std::uint32_t> new_index(p.size(), UINT32_MAX);
    for (std::uint32_t k = 0; k < order.size(); ++k) new_index[order[k]] = k;
    p.permute(order);
    std::iota(p.id.begin(), p.id.end(), 0u);
    std::vector<ContactRecord> contacts;
    for (ContactRecord c : bed.contacts) {
        const std::uint32_t a = new_index[c.i], b = new_index[c.j];
        if (a == UINT32_MAX || b == UINT32_MAX) continue;
        if (a < b) {
            c.i = a, c.j = b;
        } else {  // the spring is for the force on the first particle: flip it
            c.i = b, c.j = a;
            for (double& s : c.spring_m) s = -s;
        }
        contacts.push_back(c);
    }
    std::sort(contacts.begin(), contacts.end(),
              [](const ContactRecord& x, const ContactRecord& y) { return x.i != y.i ? x.i < y.i : x.j < y.j; });
    bed.contacts.swap(contacts);
}

// Loose spheres that rolled off the bed's open sides and dropped below the
// base take no further part (they would fall forever).
void drop_fallen(Particles& p, const BedParams& bed, double base_top_m) {
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.flag[i] != kMobile) continue;
        const double x = p.position_m[3 * i], y = p.position_m[3 * i + 1], z = p.position_m[3 * i + 2];
        const bool off_bed = x < 0 || x > bed.length_m || std::abs(y) > bed.width_m / 2;
        if (off_bed && z < base_top_m) p.flag[i] = kLost;
    }
}

// Mean kinetic energy of the loose spheres at least `margin_m` inside the
// bed's open edges, where the board runs; the edges slump for a while (J).
double interior_kinetic_energy(const Particles& p, const BedParams& bed, double margin_m) {
    double e = 0;
    long count = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.flag[i] != kMobile) continue;
        const double x = p.position_m[3 * i], y = p.position_m[3 * i + 1];
        if (x < margin_m || x > bed.length_m - margin_m || std::abs(y) > bed.width_m / 2 - margin_m) continue;
        double v2 = 0, w2 = 0;
        for (int d = 0; d < 3; ++d) {
            v2 += p.velocity_m_s[3 * i + d] * p.velocity_m_s[3 * i + d];
            w2 += p.angular_velocity_rad_s[3 * i + d] * p.angular_velocity_rad_s[3 * i + d];
        }
        e += 0.5 * p.mass_kg[i] * (v2 + 0.4 * p.radius_m[i] * p.radius_m[i] * w2);
        ++count;
    }
    return count ? e / count : mean_kinetic_energy(p);
}

}  // namespace

// Springs of the bed's settled contacts as a neighbour list to hand over.
NeighborList neighbor_list_from_contacts(std::size_t n, const std::vector<ContactRecord>& contacts) {
    NeighborList nl;
    nl.row_start.assign(n + 1, 0);
    for (const auto& c : contacts) ++nl.row_start[c.i + 1];
    for (std::size_t i = 0; i < n; ++i) nl.row_start[i + 1] += nl.row_start[i];
    nl.neighbor.resize(contacts.size());
    nl.spring_m.resize(3 * contacts.size());
    std::vector<std::uint32_t> fill(nl.row_start.begin(), nl.row_start.end() - 1);
    for (const auto& c : contacts) {  // contacts are sorted by (i, j)
        const std::uint32_t k = fill[c.i]++;
        nl.neighbor[k] = c.j;
        for (int d = 0; d < 3; ++d) nl.spring_m[3 * k + d] = static_cast<float>(c.spring_m[d]);
    }
    return nl;
}

ParticleCount estimate_particle_count(const SnowParams& snow, const BedParams& bed) {
    const Lattice l = lattice(snow, bed);
    ParticleCount c;
    c.fixed = l.base_nx * l.base_ny;
    for (int k = 0; k < bed.layers; ++k) c.mobile += layer_count(l, k);
    return c;
}

// friction_board is left out: it does not change the bed, and designs that
// differ only in it must run on the same bed.
std::string bed_key(const SnowParams& snow, const BedParams& bed, std::uint64_t seed) {
    char text[1024];
    std::snprintf(text, sizeof text,
                  "snowbed v%u|d=%.17g|s=%.17g|rho=%.17g|kn=%.17g|kt=%.17g|e=%.17g|mu=%.17g|mur=%.17g|"
                  "theta=%.17g|L=%.17g|W=%.17g|layers=%d|settle=%.17g,%.17g|seed=%llu|blocks=%d",
                  kBedFormatVersion, snow.particle_diameter_m, snow.diameter_spread, snow.density_kg_m3,
                  snow.normal_stiffness_N_m, snow.tangential_stiffness_ratio, snow.restitution,
                  snow.friction_particle, snow.rolling_friction, bed.slope_angle_rad,
                  bed.length_m, bed.width_m, bed.layers, bed.settle_max_time_s, bed.settle_kinetic_energy_J,
                  static_cast<unsigned long long>(seed), kBedForceBlocks);
    // a bonded bed's bond material (unbonded beds keep the key they had)
    if (bonded(snow)) {
        const std::size_t used = std::strlen(text);
        std::snprintf(text + used, sizeof text - used, "|bond=%.17g,%.17g,%.17g,%.17g,%.17g,%.17g",
                      snow.bond_radius_ratio, snow.bond_normal_stiffness_N_m3, snow.bond_shear_stiffness_N_m3,
                      snow.bond_tensile_strength_Pa, snow.bond_shear_strength_Pa, snow.bond_gap_m);
    }
    // FNV-1a, 64 bit
    std::uint64_t h = 1469598103934665603ull;
    for (const char* c = text; *c; ++c) h = (h ^ static_cast<unsigned char>(*c)) * 1099511628211ull;
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
    return hex;
}

SnowBed build_bed(const SnowParams& snow, const BedParams& bed_params, std::uint64_t seed, const Observer& observer) {
    SnowBed bed;
    bed.snow = snow;
    bed.bed = bed_params;
    bed.seed = seed;
    bed.key = bed_key(snow, bed_params, seed);

    DemConfig cfg;
    cfg.particle = particle_contact_params(snow);
    cfg.board = board_contact_params(snow);
    const double theta = bed_params.slope_angle_rad;
    cfg.gravity_m_s2 = 9.81 * Eigen::Vector3d(std::sin(theta), 0, -std::cos(theta));
    cfg.dt_s = shortest_contact_time(snow) / 20;
    cfg.skin_m = 0.1 * snow.particle_diameter_m;
    cfg.force_blocks = kBedForceBlocks;
    // the settling keeps the double law: the beds, and so their cache keys,
    // are those of the versions before the mixed law (the bed is a tenth of
    // a study's time)
    cfg.pair_precision = PairPrecision::kDouble;

    DemState s;
    s.particles = deposit(snow, bed_params, seed);
    dem_initialize(cfg, s);

    // settle in two stages (kinetic energy measured inside the slumping edges). 1: with background damping (time constant 1/c),
    // which stops spheres rolling about on the slope, at least until the top
    // layer has landed and then until the kinetic energy is below the
    // threshold. 2: the true contact law alone for relax_s, so the bed is at
    // rest under the physics of the run; it must stay below the threshold.
    const double fall_s = std::sqrt(2 * bed_params.layers * snow.particle_diameter_m * 1.2 / 9.81) + 0.05;
    const double relax_s = 0.05;
    const auto start = std::chrono::steady_clock::now();
    const long n_mobile = static_cast<long>(s.particles.count(kMobile));
    const long check_every = std::max(1L, static_cast<long>(0.005 / cfg.dt_s));
    const double total_s = bed_params.settle_max_time_s + relax_s;
    cfg.background_damping_per_s = 30.0;
    double relax_until = -1;
    while (true) {
        dem_steps(cfg, s, check_every - s.step % check_every);
        drop_fallen(s.particles, bed_params, snow.particle_diameter_m);
        const double margin_m = std::min({0.15, bed_params.length_m / 4, bed_params.width_m / 4});
        const double ke = interior_kinetic_energy(s.particles, bed_params, margin_m);
        if (relax_until < 0 && s.t_s >= fall_s &&
            (ke < bed_params.settle_kinetic_energy_J || s.t_s >= bed_params.settle_max_time_s)) {
            cfg.background_damping_per_s = 0;
            relax_until = s.t_s + relax_s;
        }
        if (relax_until >= 0 && s.t_s >= relax_until) break;
        if (observer.on_progress) {
            const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            Progress pr;
            char what[96];
            std::snprintf(what, sizeof what, "settle bed (seed %llu, KE %.1e J)", static_cast<unsigned long long>(seed), ke);
            pr.phase = what;
            pr.fraction = std::min(1.0, s.t_s / total_s);
            pr.particle_steps_per_s = elapsed > 0 ? n_mobile * s.step / elapsed : 0;
            pr.eta_s = pr.fraction > 0 ? elapsed * (1 - pr.fraction) / pr.fraction : 0;
            if (!observer.on_progress(pr)) throw Cancelled();
        }
    }
    bed.settle_time_s = s.t_s;
    bed.contacts = touching_pairs(s.particles, s.neighbors);
    bed.particles = std::move(s.particles);
    compact_and_sort(bed);
    Particles& p = bed.particles;
    std::fill(p.velocity_m_s.begin(), p.velocity_m_s.end(), 0.0);
    std::fill(p.angular_velocity_rad_s.begin(), p.angular_velocity_rad_s.end(), 0.0);
    std::fill(p.force_N.begin(), p.force_N.end(), 0.0);
    std::fill(p.torque_Nm.begin(), p.torque_Nm.end(), 0.0);
    p.settled_position_m.assign(p.position_m.begin(), p.position_m.end());
    bed.surface_height_m = surface_height(p, bed_params);
    // sintering: the settled bed bonds where spheres touch or nearly do
    if (bonded(snow)) bed.bonds = form_bonds(p, snow.bond_gap_m);
    return bed;
}

}  // namespace snowdem::solver
