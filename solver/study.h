#pragma once
// A whole study: every board on each of K beds, and the comparison table.
#include "board_run.h"
#include "snow_bed.h"
#include "study_comparison.h"

#include <limits>
#include <string>
#include <vector>

namespace snowdem::solver {

/// One metric over the beds: mean, spread and the mean's interval (at the
/// study's comparison level, 95 % for a fixed study).
struct Stat {
    double mean = 0, stddev = 0;
    int n = 0;  ///< beds with a finite value
    double ci_low = std::numeric_limits<double>::quiet_NaN();   ///< -inf with fewer than two beds
    double ci_high = std::numeric_limits<double>::quiet_NaN();  ///< +inf with fewer than two beds
};

/// One row of the study table.
struct BoardStats {
    std::string board_name;
    Stat final_lateral_m, max_lateral_m, max_abs_force_Y_N, mean_attack_angle_deg,
        mean_edge_angle_deg, sink_m, turn_radius_m;
    int left_slope_count = 0;
};

struct StudyResult {
    std::vector<RunRecord> runs;  ///< look by look; within a look board-major
    std::vector<BoardStats> table;
    std::vector<MetricComparison> comparisons;
};

/// Non-finite values are left out; `level` is the interval's coverage.
Stat make_stat(const std::vector<double>& values, double level = 0.95);
/// Table rows from finished runs (board-major order).
std::vector<BoardStats> study_table(const Study& study, const std::vector<RunRecord>& runs);
/// Runs every board on every bed (adding beds look by look when the study
/// compares until resolved); beds come from the cache.
StudyResult run_study(const Study& study, const BedCache& cache, const Observer& observer = {});

}  // namespace snowdem::solver
