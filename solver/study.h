#pragma once
// A whole study: every board on each of K beds, and the comparison table.
#include "board_run.h"
#include "snow_bed.h"

#include <string>
#include <vector>

namespace snowdem::solver {

/// mean +- standard deviation of one metric over the beds.
struct Stat {
    double mean = 0, stddev = 0;
    int n = 0;
};

/// One row of the study table.
struct BoardStats {
    std::string board_name;
    Stat final_lateral_m, max_lateral_m, max_abs_force_Y_N, mean_attack_angle_deg,
        mean_edge_angle_deg, sink_m, turn_radius_m;
    int left_slope_count = 0;
};

struct StudyResult {
    std::vector<RunRecord> runs;  ///< board-major: runs[b * bed_count + k]
    std::vector<BoardStats> table;
};

Stat make_stat(const std::vector<double>& values);
/// Table rows from finished runs (board-major order).
std::vector<BoardStats> study_table(const Study& study, const std::vector<RunRecord>& runs);
/// Runs every board on every bed; beds come from the cache.
StudyResult run_study(const Study& study, const BedCache& cache, const Observer& observer = {});

}  // namespace snowdem::solver
