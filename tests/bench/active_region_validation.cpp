// Validation of the active region, a program and not a test: runs
// every board of a study on its first bed with full stepping and with the
// active region, and prints the paper's metrics side by side with their
// differences; exit 0 when every metric agrees within tolerance (or, with
// --judge-resolved, when no difference is resolved outside it). With
// --compare precision it validates the mixed-precision pair law the same way:
// the double law in place of full stepping, the mixed law in place of the
// active region, both with the study's own active region setting. With
// --compare nudge it measures what the comparisons can tell: two modes that
// run the same physics, each member's start as it is and 1 nm further down.
//
// --help lists every option with its default; what the longer ones mean:
//   --csv DIR      DIR/<board>.csv: t, Y, F_Y, attack and edge angle of both runs
//                  (the first member of each); with --ensemble also
//                  DIR/<board>-bins.csv: each 0.1 s bin's members' means of
//                  both modes (F_Y, Y, attack and edge angle) and the standard
//                  error of their difference, to see when the modes part
//                  (with --active-only the full columns are nan: compare
//                  with a full run's bins at hand). Each member's wall time
//                  goes to stderr as it ends.
//   --active-only  skips full stepping (to try a setting against full figures
//                  at hand: the table's full column is then empty, nothing is
//                  judged, and the exit is 0 once the runs are done); with
//                  --compare precision it skips the double law the same way
//   --ensemble K   runs each board K times in each mode, member k starting
//                  k micrometres further down the slope (physically nothing,
//                  but the bed is chaotic: a round-off's difference grows to
//                  the bed's own spread within ~0.1 s, so one run against one
//                  run compares two draws). Judges the members' means, and
//                  prints each mode's spread and the standard error of the
//                  difference of the means (what K runs can resolve).
//   --first-member F  members F .. F+K-1 instead of 0 .. K-1 (starting F um
//                  further down): a second invocation adds K new members to
//                  a first one's, whose printed values can then be pooled.
//   --compare precision  the two modes are run.mixed_precision false
//                  ("double", the table's first column) and true ("mixed",
//                  the second; in the CSV files the "full" columns are the
//                  double law's and the "active" ones the mixed law's), each
//                  with the study's run.active_region; --margin, --wake-speed
//                  and --start-margin then set both modes' active region.
//                  Default: active (run.active_region false, then true).
//   --compare nudge  the null comparison: both modes the study as it is
//                  (its own active region setting and law), the second
//                  ("nudged") with each member's start a further 1 nm down
//                  the slope, a perturbation far below anything physical (a
//                  float's rounding of a position 1 m out is 60 nm) at the
//                  same starts as the first ("plain"). What its table shows
//                  is the chaos alone: a difference the other comparisons
//                  put outside 2 % means something only where this one,
//                  with as many members, does not. With --active-only it
//                  skips the plain runs (an active-region run's active
//                  members, or a precision run's double ones, are they).
//   --judge-resolved  with --ensemble: exit 1 only where a difference is
//                  outside tolerance by more than 2 se (the members resolve
//                  it), not where its 2-se interval straddles the tolerance.
//                  A consistency check for beds whose angles K members
//                  cannot resolve to 2 % (the quick study's ctest); every
//                  row prints its 2-se verdict (within / OUTSIDE / unresolved)
//                  either way, and without it the exit is by the 2 % test.
//
// e.g. (docs/validation.md; ~1.5 min a full board of the paper bed on two
// quiet cores):
//   OMP_WAIT_POLICY=passive OMP_NUM_THREADS=2 build/tests/bench/active_region_validation
//       tests/paper/paper_validation.json bed-cache
#include "mode_comparison.h"
#include "mode_series_csv.h"
#include "run_metrics.h"

#include "schema/scenario_codec.h"
#include "service/cli/option_help.h"
#include "solver/board_run.h"
#include "solver/snow_bed.h"

#include <CLI/CLI.hpp>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace {

using namespace snowdem::bench;
using snowdem::solver::RunRecord;
using snowdem::service::existing_file;
using snowdem::service::one_of;
using snowdem::service::within;

constexpr double kNudge_m = 1e-9;  ///< --compare nudge: the second mode's extra start offset (m)

// The command line; NaN leaves the study's own value.
struct Options {
    std::string study_path;
    std::string bed_cache = "bed-cache";
    double duration_s = NAN;
    std::string boards;  ///< NAME,NAME,...
    std::string csv_dir;
    int members = 1, first_member = 0;
    bool active_only = false;     // a trial setting against full-stepping figures already at hand
    std::string compare = "active";
    bool judge_resolved = false;  // exit by the 2-se verdicts: fail only on a difference the members resolve
    double margin_m = NAN, wake_m_s = NAN;
    std::pair<double, double> start_margin{NAN, 0};  ///< M (m) until S (s)
};

std::set<std::string> split_names(const std::string& list) {
    std::set<std::string> names;
    std::stringstream in(list);
    for (std::string name; std::getline(in, name, ',');)
        if (!name.empty()) names.insert(name);
    return names;
}

void add_options(CLI::App& app, Options& o) {
    app.add_option("STUDY", o.study_path, "the study (JSON, schema/scenario.schema.json)")->required()->check(existing_file());
    app.add_option("BED_CACHE_DIR", o.bed_cache, "settled beds, built there the first time")->type_name("DIR");
    app.add_option("DURATION_S", o.duration_s, "run.duration_s of every run (s)")->type_name("S")->default_str("the study's");
    app.add_option("--boards", o.boards, "only these boards of the study")->type_name("NAME,...")->default_str("all");
    app.add_option("--csv", o.csv_dir, "write each board's series (and with --ensemble its bins) to DIR")->type_name("DIR")
        ->default_str("none");
    app.add_option("--ensemble", o.members, "runs of each board in each mode, member k starting k um further down")
        ->type_name("K")->check(within(1, 1e6));
    app.add_option("--first-member", o.first_member, "members F .. F+K-1, to add to an earlier invocation's")
        ->type_name("F")->check(within(0, 1e6));
    app.add_flag("--active-only", o.active_only, "skip the first mode's runs; nothing is judged");
    app.add_option("--compare", o.compare, "the two modes: full against active region, double against mixed "
                                           "pair law, or the study against itself nudged 1 nm")
        ->type_name("MODES")->check(one_of({"active", "precision", "nudge"}));
    app.add_option("--margin", o.margin_m, "run.active_region_margin_m of the active runs (m)")->type_name("M")
        ->default_str("the study's");
    app.add_option("--wake-speed", o.wake_m_s, "run.active_region_wake_speed_m_s of the active runs (m/s)")
        ->type_name("V")->default_str("the study's");
    app.add_option("--start-margin", o.start_margin,
                   "run.active_region_start_margin_m = M (m) for the first S seconds (run.active_region_start_s)")
        ->type_name("M S")->default_str("the study's");
    app.add_flag("--judge-resolved", o.judge_resolved,
                 "with --ensemble: exit 1 only where a difference is outside tolerance by more than 2 se");
}

}  // namespace

int main(int argc, char** argv) {
    Options o;
    CLI::App app("runs every board of a study in two modes and compares the paper's metrics",
                 "active_region_validation");
    snowdem::service::use_house_help(app);
    add_options(app, o);
    if (const auto code = snowdem::service::parse_command_line(app, argc, argv)) return *code;
    const std::set<std::string> only = split_names(o.boards);
    const std::string& csv_dir = o.csv_dir;
    const int members = o.members, first_member = o.first_member;
    const bool active_only = o.active_only, judge_resolved = o.judge_resolved;
    const bool compare_precision = o.compare == "precision";  // the modes: the double law, the mixed law
    const bool compare_nudge = o.compare == "nudge";  // the modes: the study as it is, each start 1 nm further down
    if (judge_resolved && (members < 2 || active_only)) {
        std::fprintf(stderr, "--judge-resolved needs --ensemble K with K >= 2 of both modes (no --active-only): "
                             "it judges the standard error of their difference\n");
        return 2;
    }
    std::ifstream in(o.study_path);
    std::stringstream text;
    text << in.rdbuf();
    auto decoded = snowdem::schema::decode_study_text(text.str());
    if (!decoded.ok()) {
        std::fprintf(stderr, "%s\n", snowdem::schema::format_errors(decoded.errors).c_str());
        return 2;
    }
    snowdem::solver::Study study = *decoded.value;
    if (!std::isnan(o.duration_s)) study.run.duration_s = o.duration_s;
    if (!std::isnan(o.margin_m)) study.run.active_region_margin_m = o.margin_m;
    if (!std::isnan(o.wake_m_s)) study.run.active_region_wake_speed_m_s = o.wake_m_s;
    if (!std::isnan(o.start_margin.first)) {
        study.run.active_region_start_margin_m = o.start_margin.first;
        study.run.active_region_start_s = o.start_margin.second;
    }
    if (!csv_dir.empty()) std::filesystem::create_directories(csv_dir);
    const snowdem::solver::BedCache cache(o.bed_cache);
    const snowdem::solver::SnowBed bed = cache.get(study.snow, study.bed, study.bed.seed);
    const char* mode_name[2] = {"full", "active"};
    if (compare_precision) mode_name[0] = "double", mode_name[1] = "mixed";
    if (compare_nudge) mode_name[0] = "plain", mode_name[1] = "nudged";
    std::printf("%s validation: %s, bed %s (%zu particles), %.2f s, %d threads\n",
                compare_precision ? "mixed precision" : compare_nudge ? "null (nudge)" : "active region",
                o.study_path.c_str(),
                bed.key.c_str(), bed.particles.size(), study.run.duration_s, omp_get_max_threads());
    const auto& run = study.run;
    if (compare_precision)
        std::printf("modes: the pair law in double (double), in float on double differences (mixed); active region %s\n",
                    run.active_region ? "on in both" : "off in both");
    if (compare_nudge)
        std::printf("modes: the same physics, each member's start as it is (plain) and 1 nm further down (nudged); "
                    "active region %s, pair law %s in both\n",
                    run.active_region ? "on" : "off", run.mixed_precision ? "mixed" : "double");
    std::printf("active region: margin %.3f m (%.3f m while t < %.2f s), wake speed %.4f m/s\n",
                run.active_region_margin_m, run.active_region_start_margin_m, run.active_region_start_s,
                run.active_region_wake_speed_m_s);
    std::printf("pass: |difference| <= 2 %% of the %s value, or <= the absolute tolerance\n",
                compare_precision ? "double law's" : compare_nudge ? "plain runs'" : "full-stepping");
    std::printf("(0.002 m for Y, 2 N for F_Y, 0.1 deg for angles, 1 mm for sink: near zero a relative figure means nothing)\n");
    if (members > 1)
        std::printf("ensemble: %d runs a mode (members %d to %d), member k starting k um further down; %s and "
                    "%s are the members' means, sd their spread, se the standard error of the difference\n",
                    members, first_member, first_member + members - 1, mode_name[0], mode_name[1]);
    Verdicts verdicts;
    int ran = 0;
    double wall_full = 0, wall_active = 0;
    for (const auto& board : study.boards) {
        if (!only.empty() && !only.count(board.name)) continue;
        ++ran;
        // the first member of each mode is kept whole (CSV, path gap)
        RunRecord runs[2];  // full, active
        AwakeMeter awake[2];
        std::vector<double> values[2][kMetricCount];
        std::vector<std::vector<snowdem::solver::AverageBin>> bins[2];  // every member's, for the bins CSV
        double wall[2] = {0, 0};
        bool left[2] = {false, false};
        const double start_m = study.run.start_from_uphill_m;
        for (int mode = 0; mode < 2; ++mode)
            for (int k = 0; k < (mode == 0 && active_only ? 0 : members); ++k) {
                if (compare_precision)
                    study.run.mixed_precision = mode == 1;
                else if (!compare_nudge)
                    study.run.active_region = mode == 1;
                study.run.start_from_uphill_m =
                    start_m + 1e-6 * (first_member + k) + (compare_nudge && mode == 1 ? kNudge_m : 0.0);
                RunRecord r = snowdem::solver::run_board(study, board, bed, 0, awake[mode].observer());
                // progress on stderr: a board's ten full members take most of an hour on 2 cores
                std::fprintf(stderr, "%s, %s, member %d (%d of %d): %.1f s\n", board.name.c_str(),
                             compare_precision || compare_nudge ? mode_name[mode]
                             : mode                              ? "active region"
                                                                 : "full stepping",
                             first_member + k, k + 1, members,
                             r.summary.wall_s);
                const std::vector<double> m = metrics_of(r);
                for (int q = 0; q < kMetricCount; ++q) values[mode][q].push_back(m[q]);
                wall[mode] += r.summary.wall_s;
                left[mode] = left[mode] || r.summary.left_slope;
                bins[mode].push_back(r.averages);
                if (k == 0) runs[mode] = std::move(r);
            }
        study.run.start_from_uphill_m = start_m;
        wall_full += wall[0];
        wall_active += wall[1];
        std::printf("\n%s: wall %s %.1f s, %s %.1f s (%.2fx); mobile particles moving: %.0f %% (%s), "
                    "%.0f %% (%s)\n",
                    board.name.c_str(), mode_name[0], wall[0], mode_name[1], wall[1], wall[0] / wall[1],
                    100 * awake[0].mean(), mode_name[0], 100 * awake[1].mean(), mode_name[1]);
        std::printf("  %-26s %12s %12s %11s %9s  %-7s", "metric", mode_name[0], mode_name[1], "diff", "rel", "");
        if (members > 1)
            std::printf(" %10s %10s %10s %8s  %s", (std::string("sd ") + mode_name[0]).c_str(),
                        (std::string("sd ") + mode_name[1]).c_str(), "se diff",
                        (std::string("(of ") + mode_name[0] + ")").c_str(), "at 2 se");
        std::printf("\n");
        for (int q = 0; q < kMetricCount; ++q) print_row(kMetrics[q], values[0][q], values[1][q], verdicts);
        if (members > 1)
            for (int q = 0; q < kMetricCount; ++q) {
                std::printf("  (members) %-24s", kMetrics[q].name);
                for (int mode = 0; mode < 2; ++mode) {
                    std::printf(mode ? " | %s" : " %s", mode_name[mode]);
                    for (double v : values[mode][q]) std::printf(" %.5g", v);
                }
                std::printf("\n");
            }
        std::printf("  left slope: %s %s, %s %s\n", mode_name[0], left[0] ? "yes" : "no", mode_name[1],
                    left[1] ? "yes" : "no");
        std::printf("  (not judged) largest |Y_%s(t) - Y_%s(t)| over the run: %.5f m", mode_name[1], mode_name[0],
                    max_path_gap(runs[0], runs[1]));
        if (members > 1) std::printf(" (member %d of each)", first_member);
        std::printf("\n");
        verdicts.all_ok = verdicts.all_ok && left[0] == left[1];
        verdicts.none_outside = verdicts.none_outside && left[0] == left[1];
        if (!csv_dir.empty()) {
            write_csv(csv_dir + "/" + board.name + ".csv", runs[0], runs[1]);
            if (members > 1) write_bins_csv(csv_dir + "/" + board.name + "-bins.csv", bins);
        }
        std::fflush(stdout);
    }
    if (ran == 0) {
        std::fprintf(stderr, "no board of the study is named in --boards\n");
        return 2;
    }
    std::printf("\nall boards: wall %s %.1f s, %s %.1f s (%.2fx)\n", mode_name[0], wall_full, mode_name[1],
                wall_active, wall_full / wall_active);
    if (active_only) {  // the members are for pool_members.py, against first-mode members run before
        std::printf("NOT JUDGED (--active-only: no %s members; pool the printed members with "
                    "docs/notes/validation-runs/pool_members.py)\n",
                    mode_name[0]);
        return 0;
    }
    std::printf("%s\n", verdicts.all_ok ? "ALL WITHIN TOLERANCE" : "SOME METRICS OUTSIDE TOLERANCE");
    if (members > 1)
        std::printf("at 2 se: %s (%d metrics unresolved)\n",
                    verdicts.none_outside ? "no difference outside tolerance" : "SOME DIFFERENCES OUTSIDE TOLERANCE",
                    verdicts.unresolved);
    if (judge_resolved) return verdicts.none_outside ? 0 : 1;
    return verdicts.all_ok ? 0 : 1;
}
