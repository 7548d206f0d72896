#pragma once
// The mean of a metric over a study's members and its confidence interval.
#include <span>

namespace snowdem::stats {

/// Mean, spread and two-sided t interval of the finite values (non-finite
/// values, such as an absent turn radius, are left out and not counted).
struct MeanInterval {
    int n = 0;             ///< finite values used
    double mean = 0;       ///< nan when n = 0
    double stddev = 0;     ///< sample standard deviation (n - 1); 0 when n < 2
    double ci_low = 0;     ///< -inf when n < 2
    double ci_high = 0;    ///< +inf when n < 2
};

/// `level` is the two-sided coverage, 0.95 for a 95 % interval:
/// mean +- t_{(1+level)/2, n-1} * stddev / sqrt(n).
MeanInterval mean_interval(std::span<const double> values, double level = 0.95);

}  // namespace snowdem::stats
