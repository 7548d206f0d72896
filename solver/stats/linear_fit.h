#pragma once
// Least-squares line through a sweep's points, with the slope's interval.
#include <span>

namespace snowdem::stats {

struct LineFit {
    int n = 0;                        ///< finite (x, y) points used
    double slope = 0, intercept = 0;  ///< y = intercept + slope x
    double slope_se = 0;              ///< standard error of the slope
    double slope_ci_low = 0, slope_ci_high = 0;  ///< t interval, n - 2 dof (+-inf when n < 3)
    double r_squared = 0;
};

/// Ordinary least squares over every finite point (every member of every
/// sweep step: the spread within a step enters the slope's error).
LineFit fit_line(std::span<const double> x, std::span<const double> y, double level = 0.95);

}  // namespace snowdem::stats
