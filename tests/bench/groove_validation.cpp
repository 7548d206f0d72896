// A board on each snow: the study's default board, a short run on a small
// bed of each preset (powder and soft_groomed by default). Prints whether it
// ran, how deep it sank, the groove it left behind it (the surface's drop
// across its track, from t = 0 to the end, where it drops most),
// the bonds broken and the run's cost. A program and not a test; its output:
// docs/notes/groove/.
#include "service/cli/option_help.h"
#include "solver/board_run.h"
#include "solver/errors.h"
#include "solver/snow_bed.h"
#include "solver/snow_presets.h"

#include <CLI/CLI.hpp>
#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace snowdem;
using namespace snowdem::solver;
using Eigen::Vector3d;

namespace {

// What a frame leaves for the groove: the spheres' tops and where the tail is.
struct Snapshot {
    double t_s = 0;
    std::vector<double> x_m, y_m, top_m;  ///< (mobile particles) centre x, y and z + r (m)
    long bonds = 0, bonds_broken = 0;
};

struct TailPoint {
    double x_m, y_m;
};

Snapshot snapshot(const FrameView& v) {
    Snapshot s;
    s.t_s = v.t_s;
    const Particles& p = *v.particles;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.flag[i] != kMobile) continue;
        s.x_m.push_back(p.position_m[3 * i]);
        s.y_m.push_back(p.position_m[3 * i + 1]);
        s.top_m.push_back(p.position_m[3 * i + 2] + p.radius_m[i]);
    }
    s.bonds = v.bonds, s.bonds_broken = v.bonds_broken;
    return s;
}

// The tail's y where it passed x (the path is interpolated between frames).
double track_y(const std::vector<TailPoint>& path, double x_m) {
    for (std::size_t k = 1; k < path.size(); ++k)
        if (path[k].x_m >= x_m) {
            const double u = (x_m - path[k - 1].x_m) / std::max(1e-12, path[k].x_m - path[k - 1].x_m);
            return path[k - 1].y_m + std::clamp(u, 0.0, 1.0) * (path[k].y_m - path[k - 1].y_m);
        }
    return path.back().y_m;
}

// Mean of the 20 mm columns' highest tops at each offset across the tail's
// path (m), for --profile-csv: (2 (half_width + 0.2) / 20 mm) values.
std::vector<double> cross_profile(const Snapshot& s, const std::vector<TailPoint>& path, double x0, double x1,
                                  double half_width) {
    const double col = 0.02;
    const int nx = std::max(1, static_cast<int>((x1 - x0) / col)), ny = static_cast<int>(2 * (half_width + 0.2) / col);
    std::vector<double> top(static_cast<std::size_t>(nx) * ny, -1e9), mean(ny, 0.0);
    for (std::size_t i = 0; i < s.x_m.size(); ++i) {
        const int cx = static_cast<int>(std::floor((s.x_m[i] - x0) / col));
        if (cx < 0 || cx >= nx) continue;
        const int cy = static_cast<int>(std::floor((s.y_m[i] - track_y(path, x0 + (cx + 0.5) * col) + half_width + 0.2) / col));
        if (cy < 0 || cy >= ny) continue;
        double& t = top[static_cast<std::size_t>(cx) * ny + cy];
        t = std::max(t, s.top_m[i]);
    }
    for (int cy = 0; cy < ny; ++cy) {
        int n = 0;
        for (int cx = 0; cx < nx; ++cx)
            if (const double t = top[static_cast<std::size_t>(cx) * ny + cy]; t > -1e8) mean[cy] += t, ++n;
        mean[cy] = n ? mean[cy] / n : std::nan("");
    }
    return mean;
}

// The groove: the surface's largest drop from t = 0 to the end across the
// track (|offset| <= half_width + 40 mm), the drop averaged over three 20 mm
// offsets (the profiles are means along the track already); an edged board
// cuts with its lower edge, off the path's centre line. (m)
double largest_drop(const std::vector<double>& start, const std::vector<double>& end, double half_width) {
    double best = -INFINITY;
    for (std::size_t k = 1; k + 1 < end.size(); ++k) {
        const double offset = (k + 0.5) * 0.02 - half_width - 0.2;
        if (std::abs(offset) > half_width + 0.04) continue;
        double drop = 0;
        for (std::size_t j = k - 1; j <= k + 1; ++j) drop += (start[j] - end[j]) / 3;
        best = std::max(best, drop);
    }
    return best;
}

struct Outcome {
    bool failed = false;
    std::vector<double> profile_start_m, profile_end_m;
    std::string failure;
    RunRecord record;
    double bed_s = 0, dt_s = 0, groove_m = std::nan("");
    double track_from_m = 0, track_to_m = 0;  ///< the stretch measured, behind the tail at the end (m)
    long bonds = 0, bonds_broken = 0;
};

Outcome run_one(const SnowParams& snow, const Study& study, std::uint64_t seed, const std::string& cache_dir) {
    Outcome out;
    const auto t0 = std::chrono::steady_clock::now();
    const SnowBed bed = cache_dir.empty() ? build_bed(snow, study.bed, seed)
                                          : BedCache(cache_dir).get(snow, study.bed, seed);
    out.bed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const BoardDesign& board = study.boards.front();
    out.dt_s = choose_time_step(bed.snow, board, study.run);
    Snapshot first, last;
    std::vector<TailPoint> path;
    Observer observer;
    observer.frame_interval_s = 0.01;
    observer.on_frame = [&](const FrameView& v) {
        const Vector3d tail = v.board_position_m + v.board_attitude * Vector3d(-board.length_m / 2, 0, 0);
        path.push_back({tail.x(), tail.y()});
        (v.t_s == 0 ? first : last) = snapshot(v);
    };
    Study one = study;
    one.snow = snow;
    try {
        out.record = run_board(one, board, bed, 0, observer);
    } catch (const NumericalFailure& e) {
        out.failed = true;
        out.failure = e.what();
        return out;
    }
    // the track the tail has left: from its start to where it is now, 50 mm in from each end
    const double x0 = path.front().x_m + 0.05, x1 = path.back().x_m - 0.05;
    out.track_from_m = path.back().x_m - x0, out.track_to_m = path.back().x_m - x1;
    const double half_width = board.width_m / 2;
    out.bonds = last.bonds, out.bonds_broken = last.bonds_broken;
    out.profile_start_m = cross_profile(first, path, x0, x1, half_width);
    out.profile_end_m = cross_profile(last, path, x0, x1, half_width);
    out.groove_m = largest_drop(out.profile_start_m, out.profile_end_m, half_width);
    return out;
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<std::string> presets;
    Study study;
    study.bed.length_m = 2.6;
    study.bed.width_m = 1.0;
    study.run.duration_s = 0.5;
    std::uint64_t seed = 1;
    std::string cache_dir;
    CLI::App app("the study's default board on a small bed of each snow: sink, groove, bonds broken, cost",
                 "groove_validation");
    service::use_house_help(app);
    app.add_option("--preset", presets, "a snow preset, repeatable")
        ->type_name("NAME")->allow_extra_args(false)->default_str("powder and soft_groomed");
    app.add_option("--duration", study.run.duration_s, "simulated time (s)")->type_name("S")
        ->check(service::within(0.05, 5));
    app.add_option("--length", study.bed.length_m, "bed length (m)")->type_name("M")->check(service::within(2, 20));
    app.add_option("--width", study.bed.width_m, "bed width (m)")->type_name("M")->check(service::within(0.8, 5));
    app.add_option("--layers", study.bed.layers, "layers of the bed")->type_name("N")->check(service::within(1, 50));
    app.add_option("--seed", seed, "the bed's seed")->type_name("N");
    app.add_option("--bed-cache", cache_dir, "settled beds kept here (built in memory without)")
        ->type_name("DIR")->default_str("none");
    std::string profile_csv;
    app.add_option("--profile-csv", profile_csv,
                   "the surface across the track at t = 0 and at the end to FILE (preset,dy_m,top_start_m,top_end_m)")
        ->type_name("FILE")->default_str("none");
    if (const auto code = service::parse_command_line(app, argc, argv)) return *code;
    FILE* profile = profile_csv.empty() ? nullptr : std::fopen(profile_csv.c_str(), "w");
    if (profile) std::fprintf(profile, "preset,dy_m,top_start_m,top_end_m\n");
    if (presets.empty()) presets = {"powder", "soft_groomed"};
    std::printf("the default board (%.2f m, %.2f m wide, %.0f kg with the rider), %.2f s from %.1f m/s; "
                "bed %.1f x %.1f m, %d layers, seed %llu\n",
                study.boards.front().length_m, study.boards.front().width_m,
                study.boards.front().board_mass_kg + study.boards.front().rider_mass_kg, study.run.duration_s,
                study.run.initial_speed_m_s, study.bed.length_m, study.bed.width_m, study.bed.layers,
                static_cast<unsigned long long>(seed));
    double powder_wall = std::nan(""), powder_steps = std::nan("");
    int failures = 0;
    for (const std::string& name : presets) {
        const SnowParams* preset = find_snow_preset(name);
        if (!preset) {
            std::fprintf(stderr, "unknown preset %s\n", name.c_str());
            return 2;
        }
        const Outcome o = run_one(*preset, study, seed, cache_dir);
        std::printf("\n== %s: bed %s in %.1f s, dt %.3g s\n", name.c_str(), cache_dir.empty() ? "built" : "ready",
                    o.bed_s, o.dt_s);
        if (o.failed) {
            std::printf("%s FAILED: %s\n", name.c_str(), o.failure.c_str());
            ++failures;
            continue;
        }
        const RunSummary& m = o.record.summary;
        std::printf("%s ran %.3f s: %ld steps, %ld mobile particles, wall %.1f s, %.3g particle-steps/s%s\n",
                    name.c_str(), o.record.samples.back().t_s, m.steps, m.particles, m.wall_s,
                    m.particle_steps_per_s, m.left_slope ? " (left the bed)" : "");
        std::printf("%s sink_mm=%.2f groove_mm=%.2f (the track's surface, %.2f to %.2f m behind the tail's end, "
                    "at its lowest against t = 0)\n",
                    name.c_str(), m.sink_m * 1e3, o.groove_m * 1e3, o.track_from_m, o.track_to_m);
        std::printf("%s bonds broken %ld of %ld; final Y %.1f mm, mean edge angle %.1f deg\n", name.c_str(),
                    o.bonds_broken, o.bonds, m.final_lateral_m * 1e3, m.mean_edge_angle_rad * 180 / 3.14159265358979);
        if (profile)
            for (std::size_t k = 0; k < o.profile_end_m.size(); ++k)
                std::fprintf(profile, "%s,%.3f,%.5f,%.5f\n", name.c_str(), (k + 0.5) * 0.02 - study.boards.front().width_m / 2 - 0.2,
                             o.profile_start_m[k], o.profile_end_m[k]);
        if (name == "powder") powder_wall = m.wall_s, powder_steps = static_cast<double>(m.steps);
        else if (!std::isnan(powder_wall))
            std::printf("%s run wall time %.2f x powder's, its steps %.2f x, a step %.2f x\n", name.c_str(),
                        m.wall_s / powder_wall, m.steps / powder_steps,
                        m.wall_s / powder_wall * powder_steps / m.steps);
    }
    if (profile) std::fclose(profile);
    return failures ? 1 : 0;
}
