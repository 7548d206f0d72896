#include "sweep_response.h"

#include "study_comparison.h"
#include "study_metrics.h"

namespace snowdem::solver {

std::vector<SweepResponse> sweep_responses(const Study& study, const std::vector<RunRecord>& runs) {
    std::vector<SweepResponse> out;
    if (study.sweep.field.empty() || study.sweep.values.size() != study.boards.size()) return out;
    const double level = comparison_level(study);
    for (const StudyMetric& m : study_metrics()) {
        SweepResponse r;
        r.metric = m.key;
        std::vector<double> xs, ys;
        for (std::size_t b = 0; b < study.boards.size(); ++b) {
            const double value = study.sweep.values[b];
            const double x = study.sweep.fit_inverse ? 1 / value : value;
            std::vector<double> ys_here;
            for (const RunRecord& run : runs)
                if (run.board_name == study.boards[b].name) ys_here.push_back(m.value(run.summary));
            for (double y : ys_here) xs.push_back(x), ys.push_back(y);
            r.points.push_back({value, x, make_stat(ys_here, level)});
        }
        r.fit = stats::fit_line(xs, ys, level);
        out.push_back(std::move(r));
    }
    return out;
}

}  // namespace snowdem::solver
