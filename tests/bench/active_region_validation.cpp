// Validation of the active region (issue 5), a program and not a test: runs
// every board of a study on its first bed with full stepping and with the
// active region, and prints the paper's metrics side by side with their
// differences. usage: active_region_validation STUDY.json [BED_CACHE_DIR] [DURATION_S]
#include "schema/scenario_codec.h"
#include "solver/board_run.h"
#include "solver/snow_bed.h"

#include <omp.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

namespace {

using snowdem::solver::RunRecord;

constexpr double kDeg = 180.0 / 3.14159265358979323846;

// Lateral displacement Y(t) - Y(0) at the sample nearest t (m).
double lateral_at(const RunRecord& r, double t_s) {
    const auto& s = r.samples;
    std::size_t best = 0;
    for (std::size_t k = 0; k < s.size(); ++k)
        if (std::abs(s[k].t_s - t_s) < std::abs(s[best].t_s - t_s)) best = k;
    return s[best].position_m.y() - s.front().position_m.y();
}

struct Row {
    const char* name;
    double full, active, tolerance_abs;  // pass: |diff| <= 2 % of |full| or <= tolerance_abs
};

void print_row(const Row& r, bool& all_ok) {
    const double diff = r.active - r.full;
    const double rel = r.full != 0 ? diff / std::abs(r.full) : 0;
    const bool ok = std::abs(rel) <= 0.02 || std::abs(diff) <= r.tolerance_abs;
    all_ok = all_ok && ok;
    std::printf("  %-26s %12.5f %12.5f %+11.5f %+8.2f%%  %s\n", r.name, r.full, r.active, diff, 100 * rel,
                ok ? "ok" : "OUTSIDE");
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: %s STUDY.json [BED_CACHE_DIR] [DURATION_S]\n", argv[0]);
        return 2;
    }
    std::ifstream in(argv[1]);
    std::stringstream text;
    text << in.rdbuf();
    auto decoded = snowdem::schema::decode_study_text(text.str());
    if (!decoded.ok()) {
        std::fprintf(stderr, "%s\n", snowdem::schema::format_errors(decoded.errors).c_str());
        return 2;
    }
    snowdem::solver::Study study = *decoded.value;
    if (argc > 3) study.run.duration_s = std::stod(argv[3]);
    const snowdem::solver::BedCache cache(argc > 2 ? argv[2] : "bed-cache");
    const snowdem::solver::SnowBed bed = cache.get(study.snow, study.bed, study.bed.seed);
    std::printf("active region validation: %s, bed %s (%zu particles), %.2f s, %d threads\n", argv[1], bed.key.c_str(),
                bed.particles.size(), study.run.duration_s, omp_get_max_threads());
    std::printf("pass: |difference| <= 2 %% of the full-stepping value, or <= the absolute tolerance\n");
    std::printf("(0.002 m for Y, 2 N for F_Y, 0.1 deg for angles: near zero a relative figure means nothing)\n");
    bool all_ok = true;
    for (const auto& board : study.boards) {
        RunRecord runs[2];
        for (int mode = 0; mode < 2; ++mode) {
            study.run.active_region = mode == 1;
            runs[mode] = snowdem::solver::run_board(study, board, bed, 0);
        }
        const auto &a = runs[0].summary, &b = runs[1].summary;
        std::printf("\n%s: wall full %.1f s, active region %.1f s (%.2fx)\n", board.name.c_str(), a.wall_s, b.wall_s,
                    a.wall_s / b.wall_s);
        std::printf("  %-26s %12s %12s %11s %9s\n", "metric", "full", "active", "diff", "rel");
        print_row({"Y(0.6 s) (m)", lateral_at(runs[0], 0.6), lateral_at(runs[1], 0.6), 0.002}, all_ok);
        print_row({"Y(0.8 s) (m)", lateral_at(runs[0], 0.8), lateral_at(runs[1], 0.8), 0.002}, all_ok);
        print_row({"final Y (m)", a.final_lateral_m, b.final_lateral_m, 0.002}, all_ok);
        print_row({"max |F_Y| (N)", a.max_abs_force_Y_N, b.max_abs_force_Y_N, 2.0}, all_ok);
        print_row({"mean attack angle (deg)", a.mean_attack_angle_rad * kDeg, b.mean_attack_angle_rad * kDeg, 0.1},
                  all_ok);
        print_row({"mean edge angle (deg)", a.mean_edge_angle_rad * kDeg, b.mean_edge_angle_rad * kDeg, 0.1}, all_ok);
        print_row({"sink (m)", a.sink_m, b.sink_m, 0.001}, all_ok);
        std::printf("  left slope: full %s, active %s\n", a.left_slope ? "yes" : "no", b.left_slope ? "yes" : "no");
        all_ok = all_ok && a.left_slope == b.left_slope;
    }
    std::printf("\n%s\n", all_ok ? "ALL WITHIN TOLERANCE" : "SOME METRICS OUTSIDE TOLERANCE");
    return all_ok ? 0 : 1;
}
