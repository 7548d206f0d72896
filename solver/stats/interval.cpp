#include "interval.h"

#include "student_t.h"

#include <cmath>
#include <limits>

namespace snowdem::stats {

MeanInterval mean_interval(std::span<const double> values, double level) {
    constexpr double kInf = std::numeric_limits<double>::infinity();
    MeanInterval r;
    double sum = 0;
    for (double v : values)
        if (std::isfinite(v)) {
            sum += v;
            ++r.n;
        }
    if (r.n == 0) {
        r.mean = std::numeric_limits<double>::quiet_NaN();
        r.ci_low = -kInf;
        r.ci_high = kInf;
        return r;
    }
    r.mean = sum / r.n;
    if (r.n < 2) {
        r.ci_low = -kInf;
        r.ci_high = kInf;
        return r;
    }
    double ss = 0;
    for (double v : values)
        if (std::isfinite(v)) ss += (v - r.mean) * (v - r.mean);
    r.stddev = std::sqrt(ss / (r.n - 1));
    const double half = student_t_quantile(0.5 + level / 2, r.n - 1) * r.stddev / std::sqrt(double(r.n));
    r.ci_low = r.mean - half;
    r.ci_high = r.mean + half;
    return r;
}

}  // namespace snowdem::stats
