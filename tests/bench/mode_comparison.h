#pragma once
// Two modes' members compared metric by metric: the means side by side, the
// difference against its tolerance, and with an ensemble what the members
// resolve at 2 standard errors.
#include "run_metrics.h"

#include <vector>

namespace snowdem::bench {

/// Mean (NaN for no values).
double mean_of(const std::vector<double>& v);
/// Sample standard deviation (NaN for fewer than two values).
double sd_of(const std::vector<double>& v);

// What an ensemble's means can say about one metric's difference d with
// standard error se against the tolerance t: |d| + 2 se <= t, within;
// |d| - 2 se > t, outside; else the members cannot tell.
enum class Resolved { kWithin, kOutside, kUnresolved };

/// The verdict at 2 se of a difference `diff` with standard error `se` against `tolerance`.
Resolved resolve(double diff, double se, double tolerance);
const char* resolved_name(Resolved r);

struct Verdicts {
    bool all_ok = true;            ///< every mean difference within tolerance (the validation's test)
    bool none_outside = true;      ///< no difference outside it by more than 2 se (--judge-resolved)
    int unresolved = 0;            ///< metrics whose 2-se interval straddles the tolerance
};

// One metric: the means of the full and active members side by side; with
// members, each mode's spread, the standard error of the difference and what
// it resolves at 2 se.
void print_row(const MetricInfo& info, const std::vector<double>& full, const std::vector<double>& active,
               Verdicts& v);

}  // namespace snowdem::bench
