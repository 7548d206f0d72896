#include "paired_comparison.h"

#include "interval.h"
#include "student_t.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace snowdem::stats {

std::string_view verdict_name(Verdict v) {
    switch (v) {
        case Verdict::greater: return "greater";
        case Verdict::less: return "less";
        case Verdict::equivalent: return "equivalent";
        case Verdict::unresolved: return "unresolved";
    }
    return "unresolved";
}

std::optional<int> members_for_power(double distance, double stddev, double level, double power, int n_min,
                                     int n_max) {
    if (!(distance > 0)) return std::nullopt;
    n_min = std::max(n_min, 2);
    if (stddev == 0) return n_min;
    const auto clears = [&](int n) {
        const double need = student_t_quantile(0.5 + level / 2, n - 1) + student_t_quantile(power, n - 1);
        return need * stddev / std::sqrt(double(n)) <= distance;
    };
    if (clears(n_min)) return n_min;
    // the condition is monotone in n: double, then bisect
    int lo = n_min, hi = n_min;
    while (!clears(hi)) {
        lo = hi;
        if (hi >= n_max) return std::nullopt;
        hi = std::min(n_max, hi * 2);
    }
    while (hi - lo > 1) {
        const int mid = lo + (hi - lo) / 2;
        (clears(mid) ? hi : lo) = mid;
    }
    return hi;
}

PairedComparison compare_paired(std::span<const double> a, std::span<const double> b, double margin, double level) {
    if (a.size() != b.size()) throw std::invalid_argument("compare_paired: the boards ran different members");
    if (!(margin >= 0)) throw std::invalid_argument("compare_paired: margin must be >= 0");
    std::vector<double> d;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (std::isfinite(a[i]) && std::isfinite(b[i])) d.push_back(a[i] - b[i]);
    const MeanInterval m = mean_interval(d, level);
    PairedComparison c;
    c.n = m.n;
    c.difference = m.mean;
    c.stddev = m.stddev;
    c.ci_low = m.ci_low;
    c.ci_high = m.ci_high;
    if (c.n < 2) {
        c.effect_size = std::numeric_limits<double>::quiet_NaN();
        return c;
    }
    c.effect_size = c.stddev > 0 ? c.difference / c.stddev
                                 : (c.difference == 0 ? 0.0 : std::copysign(std::numeric_limits<double>::infinity(), c.difference));
    if (margin > 0 && c.ci_low >= -margin && c.ci_high <= margin)
        c.verdict = Verdict::equivalent;
    else if (c.ci_low > 0)
        c.verdict = Verdict::greater;
    else if (c.ci_high < 0)
        c.verdict = Verdict::less;
    if (c.verdict != Verdict::unresolved) {
        c.members = c.n;
        return c;
    }
    // the sooner of: the interval clearing zero, or fitting inside the margin
    constexpr double kPower = 0.8;
    const double to_zero = std::fabs(c.difference);
    const double to_margin = margin - std::fabs(c.difference);
    const auto by_difference = members_for_power(to_zero, c.stddev, level, kPower, c.n + 1);
    const auto by_margin = members_for_power(to_margin, c.stddev, level, kPower, c.n + 1);
    if (by_difference && by_margin)
        c.members = std::min(*by_difference, *by_margin);
    else
        c.members = by_difference ? by_difference : by_margin;
    return c;
}

}  // namespace snowdem::stats
