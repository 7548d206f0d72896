#pragma once
// A sweep's response curves: each metric's mean and interval at every value
// of the swept field, and the line fitted through every member.
#include "run_record.h"
#include "scenario.h"
#include "stats/linear_fit.h"
#include "study.h"

#include <string_view>
#include <vector>

namespace snowdem::solver {

struct SweepPoint {
    double value = 0;  ///< the swept field's value on this board
    double x = 0;      ///< the fit's abscissa: value, or 1 / value
    Stat stat;         ///< the metric over the beds
};

struct SweepResponse {
    std::string_view metric;  ///< a key of study_metrics()
    std::vector<SweepPoint> points;
    stats::LineFit fit;       ///< metric = intercept + slope x, over every member
};

/// One response per metric, in study_metrics() order; empty without a sweep.
std::vector<SweepResponse> sweep_responses(const Study& study, const std::vector<RunRecord>& runs);

}  // namespace snowdem::solver
