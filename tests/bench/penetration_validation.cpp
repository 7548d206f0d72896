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
// shear test: Sf = peak force / (depth x probe length)). --lammps-data
// writes the same bed and probe for LAMMPS (penetration_lammps.py runs both).
#include "penetration_probe.h"

#include "service/cli/option_help.h"
#include "solver/errors.h"
#include "solver/snow_presets.h"

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

using namespace snowdem;
using namespace snowdem::solver;
using bench::Penetration;
using Setup = bench::PenetrationSetup;

namespace {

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
    std::string bins_csv;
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
    app.add_flag("--fresh-springs", u.fresh_springs,
                 "the bed's settled tangential springs zeroed first (as LAMMPS, which cannot read them, starts)");
    app.add_option("--lammps-data", u.lammps_data,
                   "also write the bed and the probe for LAMMPS (FILE, FILE.in.probe; one preset)")
        ->type_name("FILE")->default_str("none");
    app.add_option("--bins-csv", bins_csv, "each preset's force per mm of depth to FILE (preset,depth_mm,force_N)")
        ->type_name("FILE")->default_str("none");
    if (const auto code = service::parse_command_line(app, argc, argv)) return *code;
    if (small && !app.count("--side")) u.bed_side_m = 0.3;
    if (small && !app.count("--layers")) u.layers = 6;
    if (shear) u.drag_m = 0.05, u.depth_m = 0.02;
    if (check) u.bed_side_m = 0.3, u.layers = 6, presets = {"powder", "soft_groomed"};
    if (presets.empty()) presets = {"powder", "soft_groomed", "hard_groomed"};
    if (!u.lammps_data.empty() && presets.size() != 1) {
        std::fprintf(stderr, "--lammps-data writes one bed: name one --preset\n");
        return 2;
    }
    FILE* bins = bins_csv.empty() ? nullptr : std::fopen(bins_csv.c_str(), "w");
    if (!bins_csv.empty() && !bins) {
        std::fprintf(stderr, "cannot write %s\n", bins_csv.c_str());
        return 2;
    }
    if (bins) std::fprintf(bins, "preset,depth_mm,force_N\n");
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
            runs.push_back(bench::penetrate(snow, u));
        } catch (const NumericalFailure& e) {
            std::printf("\n== %s: %s\n", name.c_str(), e.what());
            if (check) return 1;
            continue;
        }
        print(name, runs.back(), u, !check);
        if (bins)
            for (const bench::DepthSample& b : runs.back().bins)
                std::fprintf(bins, "%s,%.4f,%.9g\n", name.c_str(), b.depth_m * 1e3, b.force_N);
    }
    if (bins) std::fclose(bins);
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
