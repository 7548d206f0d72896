#include "study.h"

#include <cmath>
#include <numbers>

namespace snowdem::solver {

Stat make_stat(const std::vector<double>& v) {
    Stat s;
    s.n = static_cast<int>(v.size());
    if (v.empty()) return s;
    for (double x : v) s.mean += x;
    s.mean /= s.n;
    if (s.n > 1) {
        double ss = 0;
        for (double x : v) ss += (x - s.mean) * (x - s.mean);
        s.stddev = std::sqrt(ss / (s.n - 1));  // sample standard deviation
    }
    return s;
}

std::vector<BoardStats> study_table(const Study& study, const std::vector<RunRecord>& runs) {
    std::vector<BoardStats> table;
    const double deg = 180 / std::numbers::pi;
    for (const BoardDesign& b : study.boards) {
        std::vector<double> fin, mx, fy, att, edge, sink, radius;
        BoardStats row;
        row.board_name = b.name;
        for (const RunRecord& r : runs) {
            if (r.board_name != b.name) continue;
            const RunSummary& s = r.summary;
            fin.push_back(s.final_lateral_m);
            mx.push_back(s.max_lateral_m);
            fy.push_back(s.max_abs_force_Y_N);
            att.push_back(s.mean_attack_angle_rad * deg);
            edge.push_back(s.mean_edge_angle_rad * deg);
            sink.push_back(s.sink_m);
            if (std::isfinite(s.turn_radius_m)) radius.push_back(s.turn_radius_m);
            row.left_slope_count += s.left_slope;
        }
        row.final_lateral_m = make_stat(fin);
        row.max_lateral_m = make_stat(mx);
        row.max_abs_force_Y_N = make_stat(fy);
        row.mean_attack_angle_deg = make_stat(att);
        row.mean_edge_angle_deg = make_stat(edge);
        row.sink_m = make_stat(sink);
        row.turn_radius_m = make_stat(radius);
        table.push_back(row);
    }
    return table;
}

StudyResult run_study(const Study& study, const BedCache& cache, const Observer& observer) {
    std::vector<SnowBed> beds;
    for (int k = 0; k < study.bed_count; ++k) beds.push_back(cache.get(study.snow, study.bed, study.bed.seed + k, observer));
    StudyResult result;
    for (const BoardDesign& b : study.boards)
        for (int k = 0; k < study.bed_count; ++k) result.runs.push_back(run_board(study, b, beds[k], k, observer));
    result.table = study_table(study, result.runs);
    return result;
}

}  // namespace snowdem::solver
