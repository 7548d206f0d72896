// The penetration test of Mossner et al. (J. Glaciology, measurement of
// mechanical properties of snow for simulation of skiing) on a small flat
// bed: a flat square probe pushed at constant speed; the force against the
// displaced volume V = probe area x depth, its least-squares slope HV
// (N/mm^3) and R^2, the contact overlaps and the bonds broken. Prints its
// figures; --check runs the small case (powder and soft_groomed) and fails
// unless F grows with depth, the bonded fit has R^2 >= 0.95 and the bonded
// HV exceeds powder's by the factor --margin. --withdraw then lifts the
// probe clear and prints the share of the dent the snow keeps; --shear
// pushes one diameter deep and drags the probe 50 mm along the surface (the
// shear test: Sf = peak force / (depth x probe length)).
#include "service/cli/option_help.h"
#include "solver/board_shape.h"
#include "solver/dem_world.h"
#include "solver/errors.h"
#include "solver/snow_bed.h"
#include "solver/snow_presets.h"
#include "solver/stats/linear_fit.h"
#include "solver/time_step.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

using namespace snowdem;
using namespace snowdem::solver;
using Eigen::Vector3d;

namespace {

struct Setup {
    double bed_side_m = 0.4;    ///< square bed (m)
    int layers = 8;
    double probe_width_m = 0.1; ///< 5 diameters (m)
    double depth_m = 0.04;      ///< 2 diameters (m)
    double speed_m_s = 0.1;     ///< (m/s)
    std::uint64_t seed = 1;
    bool withdraw = false;      ///< then lift the probe clear and measure the dent
    double drag_m = 0;          ///< > 0: then drag the probe this far along x at the same speed (the shear test) (m)
    double withdraw_rest_s = 0.05;  ///< (s) after the probe is clear
};

struct Sample {
    double depth_m, force_N;
};

struct Penetration {
    std::vector<Sample> bins;       ///< force averaged over 1 mm of depth
    stats::LineFit fit;             ///< F (N) against V (mm^3)
    double mean_pair_overlap = 0, max_pair_overlap = 0;    ///< / diameter, touching pairs, at full depth
    double mean_probe_overlap = 0, max_probe_overlap = 0;  ///< / diameter, probe contacts, at full depth
    long particles = 0, bonds = 0, broken = 0, probe_contacts = 0;
    double dt_s = 0;
    /// The dent left under the footprint once the probe is withdrawn and the
    /// snow has had withdraw_rest_s: the surface's drop over the depth pushed
    /// (1: kept whole, 0: sprung back or filled). NaN when not withdrawn.
    double dent_kept = std::nan("");
    /// The shear test: the largest resisting force while dragged at depth
    /// (N), and Sf = that / (depth x probe length) (N/mm^2). NaN when not dragged.
    double shear_peak_N = std::nan(""), shear_Sf_N_mm2 = std::nan("");
};

BoardDesign probe_design(const Setup& u) {
    BoardDesign d;
    d.name = "probe";
    d.length_m = d.width_m = u.probe_width_m;
    d.effective_edge_m = u.probe_width_m - 0.002;  // corners rounded by 1 mm
    d.kick_height_m = 0;
    d.thickness_m = 0.01;
    return d;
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

Penetration penetrate(const SnowParams& snow, const Setup& u) {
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
    s.neighbors = neighbor_list_from_contacts(s.particles.size(), bed.contacts);
    s.bonds.bonds = bed.bonds;

    const BoardDesign design = probe_design(u);
    BoardBody probe{BoardShape(design), {}, {}, {}, {}, {}, 0, {}, {}, {}};
    probe.props.mass_kg = 1.0;
    probe.props.inertia_kg_m2 = Vector3d(1, 1, 1);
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
    for (const Sample& b : out.bins) v_mm3.push_back(area_mm2 * b.depth_m * 1e3), f_N.push_back(b.force_N);
    out.fit = stats::fit_line(v_mm3, f_N);
    return out;
}

void print(const std::string& name, const Penetration& r, const Setup& u, bool table) {
    std::printf("\n== %s: %ld mobile particles, %ld bonds, dt %.3g s, probe %.0f mm square, %.0f mm at %.2f m/s\n",
                name.c_str(), r.particles, r.bonds, r.dt_s, u.probe_width_m * 1e3, u.depth_m * 1e3, u.speed_m_s);
    if (table) {
        std::printf("depth_mm  V_mm3     F_N\n");
        for (std::size_t k = 0; k < r.bins.size(); k += 4)
            std::printf("%6.1f  %9.0f  %9.3f\n", r.bins[k].depth_m * 1e3,
                        r.bins[k].depth_m * 1e3 * u.probe_width_m * u.probe_width_m * 1e6, r.bins[k].force_N);
    }
    std::printf("%s HV_N_mm3=%.4g R2=%.4f intercept_N=%.3g F_at_full_depth_N=%.4g\n", name.c_str(), r.fit.slope,
                r.fit.r_squared, r.fit.intercept, r.bins.empty() ? 0.0 : r.bins.back().force_N);
    std::printf("%s overlap/d pairs mean %.4f max %.4f; probe contacts %ld mean %.4f max %.4f; bonds broken %ld of %ld\n",
                name.c_str(), r.mean_pair_overlap, r.max_pair_overlap, r.probe_contacts, r.mean_probe_overlap,
                r.max_probe_overlap, r.broken, r.bonds);
    if (!std::isnan(r.shear_peak_N))
        std::printf("%s dragged %.0f mm at %.0f mm deep: peak resisting force %.4g N, Sf_N_mm2=%.4g\n", name.c_str(),
                    u.drag_m * 1e3, u.depth_m * 1e3, r.shear_peak_N, r.shear_Sf_N_mm2);
    if (!std::isnan(r.dent_kept))
        std::printf("%s withdrawn: dent kept %.3f of the depth pushed (after %.2f s at rest)\n", name.c_str(),
                    r.dent_kept, u.withdraw_rest_s);
}

// F grows with depth: the mean over the last third of the bins above the first third's.
bool grows(const Penetration& r) {
    const std::size_t n = r.bins.size(), third = n / 3;
    if (third == 0) return false;
    double first = 0, last = 0;
    for (std::size_t k = 0; k < third; ++k) first += r.bins[k].force_N, last += r.bins[n - 1 - k].force_N;
    return last > first && r.fit.slope > 0;
}

}  // namespace

int main(int argc, char** argv) {
    Setup u;
    bool check = false, small = false, shear = false;
    double margin = 3.0;
    std::vector<std::string> presets;
    double strength_Pa = 0, radius_ratio = 0, bond_stiffness = 0;  // 0: the preset's
    CLI::App app("the penetration test (Mossner et al.) on a small flat bed, for each snow preset",
                 "penetration_validation");
    service::use_house_help(app);
    app.add_flag("--check", check, "the ctest: powder and soft_groomed on the --small bed, judged");
    app.add_flag("--small", small, "a 0.3 m bed of 6 layers (--side and --layers override it)");
    app.add_option("--preset", presets, "a snow preset to push into, repeatable")
        ->type_name("NAME")->allow_extra_args(false)->default_str("powder, soft_groomed and hard_groomed");
    app.add_option("--margin", margin, "--check: soft_groomed's HV above this times powder's")->type_name("X");
    app.add_option("--layers", u.layers, "layers of the bed")->type_name("N")->check(service::within(1, 1000));
    app.add_option("--side", u.bed_side_m, "side of the square bed (m)")->type_name("M");
    app.add_option("--speed", u.speed_m_s, "the probe's speed (m/s)")->type_name("M_S");
    app.add_option("--seed", u.seed, "the bed's seed")->type_name("N");
    app.add_option("--strength", strength_Pa, "bonds' tensile and shear strength (Pa)")->type_name("PA")
        ->default_str("the preset's");
    app.add_option("--radius-ratio", radius_ratio, "bonds' radius / particle radius")->type_name("X")
        ->default_str("the preset's");
    app.add_option("--bond-stiffness", bond_stiffness, "bonds' normal stiffness (N/m^3), shear 0.4 x it")
        ->type_name("N_M3")->default_str("the preset's");
    app.add_flag("--withdraw", u.withdraw, "then lift the probe clear and measure the dent kept");
    app.add_flag("--shear", shear, "push one diameter deep and drag the probe 50 mm (the shear test)");
    if (const auto code = service::parse_command_line(app, argc, argv)) return *code;
    if (small && !app.count("--side")) u.bed_side_m = 0.3;
    if (small && !app.count("--layers")) u.layers = 6;
    if (shear) u.drag_m = 0.05, u.depth_m = 0.02;
    if (check) u.bed_side_m = 0.3, u.layers = 6, presets = {"powder", "soft_groomed"};
    if (presets.empty()) presets = {"powder", "soft_groomed", "hard_groomed"};
    std::printf("measured (Mossner et al.): HV 0.04 (soft) to 90 N/mm^3 (icy)\n");
    std::vector<Penetration> runs;
    for (const std::string& name : presets) {
        const SnowParams* preset = find_snow_preset(name);
        if (!preset) {
            std::fprintf(stderr, "unknown preset %s\n", name.c_str());
            return 2;
        }
        SnowParams snow = *preset;
        if (strength_Pa > 0) snow.bond_tensile_strength_Pa = snow.bond_shear_strength_Pa = strength_Pa;
        if (radius_ratio > 0 && snow.bond_radius_ratio > 0) snow.bond_radius_ratio = radius_ratio;
        if (bond_stiffness > 0) snow.bond_normal_stiffness_N_m3 = bond_stiffness, snow.bond_shear_stiffness_N_m3 = 0.4 * bond_stiffness;
        try {
            runs.push_back(penetrate(snow, u));
        } catch (const NumericalFailure& e) {
            std::printf("\n== %s: %s\n", name.c_str(), e.what());
            if (check) return 1;
            continue;
        }
        print(name, runs.back(), u, !check);
    }
    if (!check) return 0;
    const Penetration &powder = runs[0], &soft = runs[1];
    bool ok = true;
    const auto expect = [&](bool c, const char* what) {
        std::printf("%s: %s\n", c ? "ok  " : "FAIL", what);
        ok = ok && c;
    };
    expect(grows(powder), "powder: F grows with depth");
    expect(grows(soft), "soft_groomed: F grows with depth");
    expect(soft.fit.r_squared >= 0.95, "soft_groomed: F against V linear, R^2 >= 0.95");
    char what[96];
    std::snprintf(what, sizeof what, "soft_groomed HV above %.3g x powder's", margin);
    expect(soft.fit.slope > margin * powder.fit.slope, what);
    return ok ? 0 : 1;
}
