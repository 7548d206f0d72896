// The penetration test's run (penetration_probe.h): the bed, the probe
// driven at constant speed, the force binned by depth.
#include "penetration_probe.h"

#include "penetration_lammps.h"

#include "solver/board_shape.h"
#include "solver/dem_world.h"
#include "solver/snow_bed.h"
#include "solver/time_step.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace snowdem::bench {

using namespace snowdem::solver;
using Eigen::Vector3d;

namespace {

BoardDesign probe_design(const PenetrationSetup& u) {
    BoardDesign d;
    d.name = "probe";
    d.length_m = d.width_m = u.probe_width_m;
    d.effective_edge_m = u.probe_width_m - 2e-5;  // its ends along x: half-ellipses 10 um deep
    d.kick_height_m = 0;
    d.thickness_m = 0.01;
    return d;
}

// The probe's planform (BoardShape, straight): the rectangle between the
// contact points and the two half-ellipse caps of semi-axes a = (L - L_e) / 2
// and w / 2, pi a w / 2 together (m^2).
double footprint_area_m2(const BoardDesign& d) {
    const double a = 0.5 * (d.length_m - d.effective_edge_m);
    return d.effective_edge_m * d.width_m + std::numbers::pi * a * d.width_m / 2;
}

// Mean over 10 mm columns of the probe's footprint of the highest sphere top (m).
double footprint_top(const Particles& p, const Vector3d& centre, double width_m) {
    const int n = std::max(1, static_cast<int>(width_m / 0.01));
    std::vector<double> top(n * n, -1e9);
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.flag[i] == kLost) continue;
        const double x = p.position_m[3 * i] - centre.x() + width_m / 2, y = p.position_m[3 * i + 1] - centre.y() + width_m / 2;
        if (x < 0 || y < 0 || x >= width_m || y >= width_m) continue;
        const int c = static_cast<int>(x / width_m * n) * n + static_cast<int>(y / width_m * n);
        top[c] = std::max(top[c], p.position_m[3 * i + 2] + p.radius_m[i]);
    }
    double sum = 0;
    int count = 0;
    for (const double t : top)
        if (t > -1e8) sum += t, ++count;
    return count ? sum / count : 0.0;
}

// Spheres that left the bed's square (off its open sides) take no further part.
void drop_escaped(Particles& p, double side_m) {
    for (std::size_t i = 0; i < p.size(); ++i) {
        const double x = p.position_m[3 * i], y = p.position_m[3 * i + 1];
        if (p.flag[i] == kMobile && (x < 0 || x > side_m || std::abs(y) > side_m / 2)) p.flag[i] = kLost;
    }
}

void overlaps(const DemState& s, double diameter_m, Penetration& out) {
    const Particles& p = s.particles;
    double sum = 0;
    long n = 0;
    for (std::uint32_t i = 0; i + 1 < s.neighbors.row_start.size(); ++i)
        for (std::uint32_t k = s.neighbors.row_start[i]; k < s.neighbors.row_start[i + 1]; ++k) {
            const std::uint32_t j = s.neighbors.neighbor[k];
            if (!pair_interacts(p.flag[i], p.flag[j])) continue;
            const double d = (Eigen::Map<const Vector3d>(&p.position_m[3 * i]) -
                              Eigen::Map<const Vector3d>(&p.position_m[3 * j])).norm();
            const double o = (p.radius_m[i] + p.radius_m[j] - d) / diameter_m;
            if (o <= 0) continue;
            sum += o, ++n;
            out.max_pair_overlap = std::max(out.max_pair_overlap, o);
        }
    out.mean_pair_overlap = n ? sum / n : 0;
    const BoardBody& b = *s.board;
    const Eigen::Matrix3d r = b.state.attitude.toRotationMatrix();
    sum = 0, n = 0;
    for (const std::uint32_t i : b.candidates) {
        const SurfaceQuery q = b.shape.query(r.transpose() * (Eigen::Map<const Vector3d>(&p.position_m[3 * i]) - b.state.position_m));
        const double o = (p.radius_m[i] - q.distance_m) / diameter_m;
        if (o <= 0) continue;
        sum += o, ++n;
        out.max_probe_overlap = std::max(out.max_probe_overlap, o);
    }
    out.mean_probe_overlap = n ? sum / n : 0;
    out.probe_contacts = n;
}

}  // namespace

Penetration penetrate(const SnowParams& snow, const PenetrationSetup& u) {
    BedParams bp;
    bp.slope_angle_rad = 0;
    bp.length_m = bp.width_m = u.bed_side_m;
    bp.layers = u.layers;
    const SnowBed bed = build_bed(snow, bp, u.seed);

    DemConfig cfg;
    cfg.particle = particle_contact_params(snow);
    cfg.board = board_contact_params(snow);
    cfg.bond = bond_params(snow);
    cfg.gravity_m_s2 = Vector3d(0, 0, -9.81);
    cfg.dt_s = shortest_contact_time(snow) / 20;
    cfg.skin_m = 0.1 * snow.particle_diameter_m;
    DemState s;
    s.particles = bed.particles;
    // the settled springs, or none (as LAMMPS, which reads no springs, starts)
    s.neighbors = neighbor_list_from_contacts(s.particles.size(),
                                              u.fresh_springs ? std::vector<ContactRecord>{} : bed.contacts);
    s.bonds.bonds = bed.bonds;

    const BoardDesign design = probe_design(u);
    BoardBody probe{BoardShape(design), {}, {}, {}, {}, {}, 0, {}, {}, {}};
    // driven: so heavy that a step's kick from the snow is nil (the contacts
    // see the probe's velocity at the step's end, kicked by F dt / m)
    probe.props.mass_kg = 1e6;
    probe.props.inertia_kg_m2 = Vector3d(1e6, 1e6, 1e6);
    const Vector3d centre(u.bed_side_m / 2, 0, 0);
    // the first contact: the base at the highest sphere top under the probe
    double top = 0;
    for (std::size_t i = 0; i < s.particles.size(); ++i) {
        const double x = s.particles.position_m[3 * i] - centre.x(), y = s.particles.position_m[3 * i + 1];
        if (s.particles.flag[i] == kLost || std::abs(x) > u.probe_width_m / 2 || std::abs(y) > u.probe_width_m / 2) continue;
        top = std::max(top, s.particles.position_m[3 * i + 2] + s.particles.radius_m[i]);
    }
    const double top_before = footprint_top(s.particles, centre, u.probe_width_m);
    const double z_start = top + design.thickness_m / 2 + 1e-4;  // centre height, 0.1 mm above
    const double z_touch = top + design.thickness_m / 2;
    probe.state.position_m = Vector3d(centre.x(), centre.y(), z_start);
    probe.state.velocity_m_s = Vector3d(0, 0, -u.speed_m_s);
    s.board = std::move(probe);
    dem_initialize(cfg, s);

    Penetration out;
    out.particles = static_cast<long>(s.particles.count(kMobile));
    out.bonds = static_cast<long>(s.bonds.bonds.size());
    out.dt_s = cfg.dt_s;
    const double travel = u.depth_m + 1e-4;
    const long steps = static_cast<long>(std::ceil(travel / u.speed_m_s / cfg.dt_s));
    if (!u.lammps_data.empty())
        write_lammps_penetration(bed, cfg,
                                 {centre, z_start, z_touch, u.probe_width_m, design.thickness_m,
                                  footprint_area_m2(design), u.speed_m_s, steps},
                                 u.lammps_data);
    const double bin_m = 1e-3;
    double bin_sum = 0;
    long bin_n = 0;
    int bin = 0;
    for (long k = 1; k <= steps; ++k) {
        dem_step(cfg, s);
        // driven at constant speed: the probe's state is set, whatever the snow's push
        BoardBody& b = *s.board;
        b.state.position_m = Vector3d(centre.x(), centre.y(), z_start - u.speed_m_s * s.t_s);
        b.state.velocity_m_s = Vector3d(0, 0, -u.speed_m_s);
        b.state.angular_momentum.setZero();
        b.state.attitude = Eigen::Quaterniond::Identity();
        const double depth = z_touch - b.state.position_m.z();
        if (depth < 0) continue;
        const int this_bin = static_cast<int>(depth / bin_m);
        if (this_bin != bin && bin_n > 0) {
            out.bins.push_back({(bin + 0.5) * bin_m, bin_sum / bin_n});
            bin_sum = 0, bin_n = 0;
        }
        bin = this_bin;
        bin_sum += b.snow_force_N.z(), ++bin_n;
    }
    overlaps(s, snow.particle_diameter_m, out);
    out.broken = s.bonds.broke_count;
    if (u.drag_m > 0) {
        // drag along x at the depth reached: the snow's resisting force is -F_x
        const double t0 = s.t_s, z_down = s.board->state.position_m.z();
        const long steps_drag = static_cast<long>(std::ceil(u.drag_m / u.speed_m_s / cfg.dt_s));
        double peak = 0;
        for (long k = 1; k <= steps_drag; ++k) {
            if (k % 100 == 0) drop_escaped(s.particles, u.bed_side_m);
            dem_step(cfg, s);
            BoardBody& b = *s.board;
            b.state.position_m = Vector3d(centre.x() + u.speed_m_s * (s.t_s - t0), centre.y(), z_down);
            b.state.velocity_m_s = Vector3d(u.speed_m_s, 0, 0);
            b.state.angular_momentum.setZero();
            b.state.attitude = Eigen::Quaterniond::Identity();
            peak = std::max(peak, -b.snow_force_N.x());
        }
        out.shear_peak_N = peak;
        out.shear_Sf_N_mm2 = peak / ((z_touch - z_down) * 1e3 * u.probe_width_m * 1e3);
    }
    if (u.withdraw) {
        // lift at the same speed to 20 mm above the start, then let the snow rest
        const double t_down = s.t_s, z_down = s.board->state.position_m.z();
        const long up_steps = static_cast<long>(std::ceil((z_start + 0.02 - z_down) / u.speed_m_s / cfg.dt_s));
        const long rest_steps = static_cast<long>(std::ceil(u.withdraw_rest_s / cfg.dt_s));
        for (long k = 1; k <= up_steps + rest_steps; ++k) {
            if (k % 100 == 0) drop_escaped(s.particles, u.bed_side_m);
            dem_step(cfg, s);
            BoardBody& b = *s.board;
            const double z = std::min(z_down + u.speed_m_s * (s.t_s - t_down), z_start + 0.02);
            b.state.position_m = Vector3d(centre.x(), centre.y(), z);
            b.state.velocity_m_s = Vector3d(0, 0, z < z_start + 0.02 ? u.speed_m_s : 0.0);
            b.state.angular_momentum.setZero();
            b.state.attitude = Eigen::Quaterniond::Identity();
        }
        const double pushed = z_touch - z_down;
        out.dent_kept = (top_before - footprint_top(s.particles, centre, u.probe_width_m)) / pushed;
    }
    std::vector<double> v_mm3, f_N;
    const double area_mm2 = u.probe_width_m * u.probe_width_m * 1e6;
    for (const DepthSample& b : out.bins) v_mm3.push_back(area_mm2 * b.depth_m * 1e3), f_N.push_back(b.force_N);
    out.fit = stats::fit_line(v_mm3, f_N);
    return out;
}

}  // namespace snowdem::bench
