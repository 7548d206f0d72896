#include "study.h"

#include "stats/interval.h"

#include <cmath>
#include <numbers>

namespace snowdem::solver {

Stat make_stat(const std::vector<double>& v, double level) {
    const stats::MeanInterval m = stats::mean_interval(v, level);
    return {m.n ? m.mean : 0.0, m.stddev, m.n, m.ci_low, m.ci_high};
}

std::vector<BoardStats> study_table(const Study& study, const std::vector<RunRecord>& runs) {
    std::vector<BoardStats> table;
    const double deg = 180 / std::numbers::pi;
    const double level = comparison_level(study);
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
        row.final_lateral_m = make_stat(fin, level);
        row.max_lateral_m = make_stat(mx, level);
        row.max_abs_force_Y_N = make_stat(fy, level);
        row.mean_attack_angle_deg = make_stat(att, level);
        row.mean_edge_angle_deg = make_stat(edge, level);
        row.sink_m = make_stat(sink, level);
        row.turn_radius_m = make_stat(radius, level);
        table.push_back(row);
    }
    return table;
}

StudyResult run_study(const Study& study, const BedCache& cache, const Observer& observer) {
    StudyResult result;
    int beds = 0;
    for (int look = study.bed_count; look > 0; look = next_bed_count(study, beds, result.comparisons)) {
        for (; beds < look; ++beds) {
            const SnowBed bed = cache.get(study.snow, study.bed, study.bed.seed + beds, observer);
            for (const BoardDesign& b : study.boards) result.runs.push_back(run_board(study, b, bed, beds, observer));
        }
        result.comparisons = compare_boards(study, result.runs);
    }
    result.table = study_table(study, result.runs);
    return result;
}

}  // namespace snowdem::solver
