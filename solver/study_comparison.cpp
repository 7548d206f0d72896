#include "study_comparison.h"

#include "study_metrics.h"

#include <algorithm>
#include <limits>

namespace snowdem::solver {

std::vector<BoardPair> compared_pairs(const Study& study) {
    if (!study.compare.pairs.empty()) return study.compare.pairs;
    std::vector<BoardPair> pairs;
    for (std::size_t i = 1; i < study.boards.size(); ++i) pairs.push_back({study.boards[i].name, study.boards[i - 1].name});
    return pairs;
}

bool until_resolved(const Study& study) {
    return study.bed_count >= 2 && study.compare.max_bed_count > study.bed_count;
}

stats::SequentialPlan sequential_plan(const Study& study) {
    const int last = std::max(study.bed_count, study.compare.max_bed_count);
    return {std::max(2, study.bed_count), std::max(2, last), study.compare.bed_step};
}

double comparison_level(const Study& study) {
    return until_resolved(study) ? stats::per_look_level(sequential_plan(study)) : 0.95;
}

namespace {

/// One board's values of a metric, indexed by bed (nan where it has no run).
std::vector<double> by_bed(const std::vector<RunRecord>& runs, const std::string& board, const StudyMetric& m,
                           int beds) {
    std::vector<double> v(beds, std::numeric_limits<double>::quiet_NaN());
    for (const RunRecord& r : runs)
        if (r.board_name == board && r.bed_index < beds) v[r.bed_index] = m.value(r.summary);
    return v;
}

}  // namespace

std::vector<MetricComparison> compare_boards(const Study& study, const std::vector<RunRecord>& runs) {
    int beds = 0;
    for (const RunRecord& r : runs) beds = std::max(beds, r.bed_index + 1);
    const double level = comparison_level(study);
    std::vector<MetricComparison> out;
    for (const BoardPair& p : compared_pairs(study))
        for (const StudyMetric& m : study_metrics()) {
            const std::vector<double> a = by_bed(runs, p.a, m, beds), b = by_bed(runs, p.b, m, beds);
            out.push_back({p.a, p.b, m.key, stats::compare_paired(a, b, study.compare.margins.*m.margin, level)});
        }
    return out;
}

bool decided(const CompareParams& compare, const std::vector<MetricComparison>& comparisons) {
    for (const MetricComparison& c : comparisons) {
        const bool decides = std::find(compare.decide_on.begin(), compare.decide_on.end(), c.metric) != compare.decide_on.end();
        if (decides && c.result.verdict == stats::Verdict::unresolved) return false;
    }
    return true;
}

int next_bed_count(const Study& study, int beds_run, const std::vector<MetricComparison>& comparisons) {
    if (!until_resolved(study) || decided(study.compare, comparisons)) return 0;
    for (int n : stats::look_members(sequential_plan(study)))
        if (n > beds_run) return n;
    return 0;
}

}  // namespace snowdem::solver
