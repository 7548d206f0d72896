#pragma once
// The metrics a study compares, in one table: each reads one number of a
// run's summary, in the unit its key names.
#include "run_record.h"
#include "scenario.h"

#include <array>
#include <string_view>

namespace snowdem::solver {

struct StudyMetric {
    std::string_view key;    ///< JSON key, with its unit
    std::string_view label;  ///< table heading
    double (*value)(const RunSummary&);  ///< non-finite: absent for this run
    double ComparisonMargins::*margin;
};

/// final Y, max |Y|, peak |F_Y|, attack angle, edge angle, sink, turn radius.
const std::array<StudyMetric, 7>& study_metrics();

}  // namespace snowdem::solver
