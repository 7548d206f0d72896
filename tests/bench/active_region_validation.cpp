// Validation of the active region (issue 5), a program and not a test: runs
// every board of a study on its first bed with full stepping and with the
// active region, and prints the paper's metrics side by side with their
// differences; exit 0 when every metric agrees within tolerance.
//
// usage: active_region_validation STUDY.json [BED_CACHE_DIR] [DURATION_S]
//                                 [--boards NAME,NAME,...] [--csv DIR] [--noise-threads N]
//   BED_CACHE_DIR  settled beds (default ./bed-cache); built there the first time
//   DURATION_S     overrides run.duration_s
//   --boards       only these boards of the study
//   --csv DIR      DIR/<board>.csv: t, Y, F_Y, attack and edge angle of both runs
//   --noise-threads N  also runs full stepping on N threads: the same physics
//                  with the forces summed in another order, so its difference
//                  from the first full run is the round-off (chaos) floor that
//                  no approximation can beat. Printed, not judged (and its
//                  series in DIR/<board>-noise.csv with --csv).
//
// e.g. (README, Performance; the paper bed's four boards took 40 min on the
// shared 2-core VM at load 8-13, ~1.5 min a full board on quiet cores):
//   OMP_WAIT_POLICY=passive OMP_NUM_THREADS=2 build/tests/bench/active_region_validation
//       tests/paper/paper_validation.json bed-cache
#include "schema/scenario_codec.h"
#include "solver/board_run.h"
#include "solver/snow_bed.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

using snowdem::solver::RunRecord;

constexpr double kDeg = 180.0 / 3.14159265358979323846;

// Lateral displacement Y(t) - Y(0) at the sample nearest t (m).
double lateral_at(const RunRecord& r, double t_s) {
    const auto& s = r.samples;
    if (s.empty()) return NAN;  // a run not made (no --noise-threads)
    std::size_t best = 0;
    for (std::size_t k = 0; k < s.size(); ++k)
        if (std::abs(s[k].t_s - t_s) < std::abs(s[best].t_s - t_s)) best = k;
    return s[best].position_m.y() - s.front().position_m.y();
}

// Largest |Y_a(t) - Y_b(t)| over the samples both runs have (m): how far apart
// the paths get at any time, not only at the three instants of the table.
double max_path_gap(const RunRecord& a, const RunRecord& b) {
    const std::size_t n = std::min(a.samples.size(), b.samples.size());
    double gap = 0;
    for (std::size_t k = 0; k < n; ++k)
        gap = std::max(gap, std::abs((a.samples[k].position_m.y() - a.samples.front().position_m.y()) -
                                     (b.samples[k].position_m.y() - b.samples.front().position_m.y())));
    return gap;
}

// Counts, at every frame, the mobile particles that move at all: a sleeping
// particle has exactly zero velocity and spin, an integrated one practically
// never. The mean over the frames is the awake fraction (1 for full stepping).
struct AwakeMeter {
    double sum = 0;
    int frames = 0;

    snowdem::solver::Observer observer() {
        snowdem::solver::Observer o;
        o.frame_interval_s = 0.02;
        o.on_frame = [this](const snowdem::solver::FrameView& v) {
            const auto& p = *v.particles;
            long mobile = 0, moving = 0;
            for (std::size_t i = 0; i < p.size(); ++i) {
                if (p.flag[i] != snowdem::solver::kMobile) continue;
                ++mobile;
                bool zero = true;
                for (int d = 0; d < 3; ++d)
                    zero = zero && p.velocity_m_s[3 * i + d] == 0 && p.angular_velocity_rad_s[3 * i + d] == 0;
                moving += !zero;
            }
            if (v.t_s > 0 && mobile > 0) {  // at t = 0 the bed is at rest in both modes
                sum += static_cast<double>(moving) / mobile;
                ++frames;
            }
        };
        return o;
    }
    double mean() const { return frames ? sum / frames : NAN; }
};

struct Row {
    const char* name;
    double full, active, tolerance_abs;  // pass: |diff| <= 2 % of |full| or <= tolerance_abs
    double noise = NAN;                  // full stepping on other threads, if run
};

void print_row(const Row& r, bool& all_ok) {
    const double diff = r.active - r.full;
    const double rel = r.full != 0 ? diff / std::abs(r.full) : 0;
    const bool ok = std::abs(rel) <= 0.02 || std::abs(diff) <= r.tolerance_abs;
    all_ok = all_ok && ok;
    std::printf("  %-26s %12.5f %12.5f %+11.5f %+8.2f%%  %-7s", r.name, r.full, r.active, diff, 100 * rel,
                ok ? "ok" : "OUTSIDE");
    if (!std::isnan(r.noise)) std::printf(" %+11.5f", r.noise - r.full);
    std::printf("\n");
}

// The two runs' series side by side; `other` names the second ("active" or "noise").
void write_csv(const std::string& path, const RunRecord& full, const RunRecord& active, const std::string& other) {
    std::ofstream out(path);
    const std::string o = other;
    out << "t_s,y_full_m,y_" + o + "_m,F_Y_full_N,F_Y_" + o + "_N,attack_full_deg,attack_" + o +
               "_deg,edge_full_deg,edge_" + o + "_deg,contacts_full,contacts_" + o + "\n";
    const std::size_t n = std::min(full.samples.size(), active.samples.size());
    char line[320];
    for (std::size_t k = 0; k < n; ++k) {
        const auto &a = full.samples[k], &b = active.samples[k];
        std::snprintf(line, sizeof line, "%.4f,%.6f,%.6f,%.3f,%.3f,%.4f,%.4f,%.4f,%.4f,%d,%d\n", a.t_s,
                      a.position_m.y() - full.samples.front().position_m.y(),
                      b.position_m.y() - active.samples.front().position_m.y(), a.snow_force_N.y(),
                      b.snow_force_N.y(), a.attack_angle_rad * kDeg, b.attack_angle_rad * kDeg,
                      a.edge_angle_rad * kDeg, b.edge_angle_rad * kDeg, a.contacts, b.contacts);
        out << line;
    }
}

std::set<std::string> split_names(const std::string& list) {
    std::set<std::string> names;
    std::stringstream in(list);
    for (std::string name; std::getline(in, name, ',');)
        if (!name.empty()) names.insert(name);
    return names;
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<std::string> positional;
    std::set<std::string> only;
    std::string csv_dir;
    int noise_threads = 0;
    for (int k = 1; k < argc; ++k) {
        if (!std::strcmp(argv[k], "--boards") && k + 1 < argc) only = split_names(argv[++k]);
        else if (!std::strcmp(argv[k], "--csv") && k + 1 < argc) csv_dir = argv[++k];
        else if (!std::strcmp(argv[k], "--noise-threads") && k + 1 < argc) noise_threads = std::stoi(argv[++k]);
        else positional.emplace_back(argv[k]);
    }
    if (positional.empty() || positional.size() > 3) {
        std::fprintf(stderr,
                     "usage: %s STUDY.json [BED_CACHE_DIR] [DURATION_S] [--boards NAME,...] [--csv DIR] "
                     "[--noise-threads N]\n",
                     argv[0]);
        return 2;
    }
    std::ifstream in(positional[0]);
    std::stringstream text;
    text << in.rdbuf();
    auto decoded = snowdem::schema::decode_study_text(text.str());
    if (!decoded.ok()) {
        std::fprintf(stderr, "%s\n", snowdem::schema::format_errors(decoded.errors).c_str());
        return 2;
    }
    snowdem::solver::Study study = *decoded.value;
    if (positional.size() > 2) study.run.duration_s = std::stod(positional[2]);
    if (!csv_dir.empty()) std::filesystem::create_directories(csv_dir);
    const snowdem::solver::BedCache cache(positional.size() > 1 ? positional[1] : "bed-cache");
    const snowdem::solver::SnowBed bed = cache.get(study.snow, study.bed, study.bed.seed);
    std::printf("active region validation: %s, bed %s (%zu particles), %.2f s, %d threads\n", positional[0].c_str(),
                bed.key.c_str(), bed.particles.size(), study.run.duration_s, omp_get_max_threads());
    std::printf("pass: |difference| <= 2 %% of the full-stepping value, or <= the absolute tolerance\n");
    std::printf("(0.002 m for Y, 2 N for F_Y, 0.1 deg for angles, 1 mm for sink: near zero a relative figure means nothing)\n");
    bool all_ok = true;
    int ran = 0;
    double wall_full = 0, wall_active = 0;
    for (const auto& board : study.boards) {
        if (!only.empty() && !only.count(board.name)) continue;
        ++ran;
        RunRecord runs[3];  // full, active, full on noise_threads
        AwakeMeter awake[3];
        const int threads = omp_get_max_threads();
        for (int mode = 0; mode < (noise_threads > 0 ? 3 : 2); ++mode) {
            study.run.active_region = mode == 1;
            omp_set_num_threads(mode == 2 ? noise_threads : threads);
            runs[mode] = snowdem::solver::run_board(study, board, bed, 0, awake[mode].observer());
        }
        omp_set_num_threads(threads);
        const bool noise = noise_threads > 0;
        const auto &a = runs[0].summary, &b = runs[1].summary, &c = runs[2].summary;
        wall_full += a.wall_s;
        wall_active += b.wall_s;
        std::printf("\n%s: wall full %.1f s, active region %.1f s (%.2fx); mobile particles moving: %.0f %% (full), "
                    "%.0f %% (active)\n",
                    board.name.c_str(), a.wall_s, b.wall_s, a.wall_s / b.wall_s, 100 * awake[0].mean(),
                    100 * awake[1].mean());
        std::printf("  %-26s %12s %12s %11s %9s  %-7s", "metric", "full", "active", "diff", "rel", "");
        if (noise) std::printf(" noise (full on %d thread%s - full)", noise_threads, noise_threads > 1 ? "s" : "");
        std::printf("\n");
        const auto nz = [&](double value) { return noise ? value : NAN; };
        print_row({"Y(0.6 s) (m)", lateral_at(runs[0], 0.6), lateral_at(runs[1], 0.6), 0.002, nz(lateral_at(runs[2], 0.6))},
                  all_ok);
        print_row({"Y(0.8 s) (m)", lateral_at(runs[0], 0.8), lateral_at(runs[1], 0.8), 0.002, nz(lateral_at(runs[2], 0.8))},
                  all_ok);
        print_row({"final Y (m)", a.final_lateral_m, b.final_lateral_m, 0.002, nz(c.final_lateral_m)}, all_ok);
        print_row({"max |F_Y| (N)", a.max_abs_force_Y_N, b.max_abs_force_Y_N, 2.0, nz(c.max_abs_force_Y_N)}, all_ok);
        print_row({"mean attack angle (deg)", a.mean_attack_angle_rad * kDeg, b.mean_attack_angle_rad * kDeg, 0.1,
                   nz(c.mean_attack_angle_rad * kDeg)},
                  all_ok);
        print_row({"mean edge angle (deg)", a.mean_edge_angle_rad * kDeg, b.mean_edge_angle_rad * kDeg, 0.1,
                   nz(c.mean_edge_angle_rad * kDeg)},
                  all_ok);
        print_row({"sink (m)", a.sink_m, b.sink_m, 0.001, nz(c.sink_m)}, all_ok);
        std::printf("  left slope: full %s, active %s\n", a.left_slope ? "yes" : "no", b.left_slope ? "yes" : "no");
        std::printf("  (not judged) largest |Y_active(t) - Y_full(t)| over the run: %.5f m", max_path_gap(runs[0], runs[1]));
        if (noise) std::printf("; full on %d vs full: %.5f m", noise_threads, max_path_gap(runs[0], runs[2]));
        std::printf("\n");
        all_ok = all_ok && a.left_slope == b.left_slope;
        if (!csv_dir.empty()) {
            write_csv(csv_dir + "/" + board.name + ".csv", runs[0], runs[1], "active");
            if (noise) write_csv(csv_dir + "/" + board.name + "-noise.csv", runs[0], runs[2], "noise");
        }
        std::fflush(stdout);
    }
    if (ran == 0) {
        std::fprintf(stderr, "no board of the study is named in --boards\n");
        return 2;
    }
    std::printf("\nall boards: wall full %.1f s, active region %.1f s (%.2fx)\n", wall_full, wall_active,
                wall_full / wall_active);
    std::printf("%s\n", all_ok ? "ALL WITHIN TOLERANCE" : "SOME METRICS OUTSIDE TOLERANCE");
    return all_ok ? 0 : 1;
}
