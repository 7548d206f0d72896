#include "linear_fit.h"

#include "student_t.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace snowdem::stats {

LineFit fit_line(std::span<const double> x, std::span<const double> y, double level) {
    if (x.size() != y.size()) throw std::invalid_argument("fit_line: x and y differ in length");
    LineFit f;
    double sx = 0, sy = 0;
    for (std::size_t i = 0; i < x.size(); ++i)
        if (std::isfinite(x[i]) && std::isfinite(y[i])) {
            sx += x[i];
            sy += y[i];
            ++f.n;
        }
    constexpr double kInf = std::numeric_limits<double>::infinity();
    f.slope_ci_low = -kInf;
    f.slope_ci_high = kInf;
    f.slope_se = kInf;
    if (f.n < 2) {
        f.slope = f.intercept = f.r_squared = std::numeric_limits<double>::quiet_NaN();
        return f;
    }
    const double mx = sx / f.n, my = sy / f.n;
    double sxx = 0, sxy = 0, syy = 0;
    for (std::size_t i = 0; i < x.size(); ++i)
        if (std::isfinite(x[i]) && std::isfinite(y[i])) {
            sxx += (x[i] - mx) * (x[i] - mx);
            sxy += (x[i] - mx) * (y[i] - my);
            syy += (y[i] - my) * (y[i] - my);
        }
    if (sxx == 0) {
        f.slope = f.intercept = f.r_squared = std::numeric_limits<double>::quiet_NaN();
        return f;
    }
    f.slope = sxy / sxx;
    f.intercept = my - f.slope * mx;
    double ss_res = 0;  // from the residuals themselves: syy - slope sxy cancels for a near-exact line
    for (std::size_t i = 0; i < x.size(); ++i)
        if (std::isfinite(x[i]) && std::isfinite(y[i])) {
            const double r = y[i] - f.intercept - f.slope * x[i];
            ss_res += r * r;
        }
    f.r_squared = syy > 0 ? 1 - ss_res / syy : 1.0;
    if (f.n < 3) return f;
    f.slope_se = std::sqrt(ss_res / (f.n - 2) / sxx);
    const double half = student_t_quantile(0.5 + level / 2, f.n - 2) * f.slope_se;
    f.slope_ci_low = f.slope - half;
    f.slope_ci_high = f.slope + half;
    return f;
}

}  // namespace snowdem::stats
