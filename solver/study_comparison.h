#pragma once
// A study's boards compared metric by metric, bed by bed, with the verdict
// each difference's interval allows.
#include "run_record.h"
#include "scenario.h"
#include "stats/paired_comparison.h"
#include "stats/sequential_plan.h"

#include <string>
#include <string_view>
#include <vector>

namespace snowdem::solver {

/// a - b on one metric over the beds both boards ran.
struct MetricComparison {
    std::string a, b;
    std::string_view metric;  ///< a key of study_metrics()
    stats::PairedComparison result;
};

/// The study's pairs, or each board against the one before it in the list.
std::vector<BoardPair> compared_pairs(const Study& study);

/// True when the study adds members until resolved: compare.max_bed_count
/// above bed_count, and a first look of at least two beds (one bed has no
/// spread). Otherwise the study runs bed_count beds and stops.
bool until_resolved(const Study& study);

/// The looks of a study run until resolved: bed_count, + bed_step, ...,
/// max_bed_count; one look at bed_count otherwise.
stats::SequentialPlan sequential_plan(const Study& study);

/// Two-sided level of the study's intervals: 0.95 for a fixed study, the
/// plan's per-look level when members are added until resolved.
double comparison_level(const Study& study);

/// Every pair on every metric, pair-major, from finished runs (any order).
std::vector<MetricComparison> compare_boards(const Study& study, const std::vector<RunRecord>& runs);

/// True when every decide_on metric of every pair is resolved or equivalent.
bool decided(const CompareParams& compare, const std::vector<MetricComparison>& comparisons);

/// The beds the next look of a study run until resolved needs in all (0:
/// none, the study is done): decided, or at the plan's last look.
int next_bed_count(const Study& study, int beds_run, const std::vector<MetricComparison>& comparisons);

}  // namespace snowdem::solver
