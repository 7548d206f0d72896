#include "mode_comparison.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace snowdem::bench {

double mean_of(const std::vector<double>& v) {
    double sum = 0;
    for (double x : v) sum += x;
    return v.empty() ? NAN : sum / v.size();
}

double sd_of(const std::vector<double>& v) {
    if (v.size() < 2) return NAN;
    const double m = mean_of(v);
    double sum = 0;
    for (double x : v) sum += (x - m) * (x - m);
    return std::sqrt(sum / (v.size() - 1));
}

Resolved resolve(double diff, double se, double tolerance) {
    if (std::abs(diff) + 2 * se <= tolerance) return Resolved::kWithin;
    if (std::abs(diff) - 2 * se > tolerance) return Resolved::kOutside;
    return Resolved::kUnresolved;
}

const char* resolved_name(Resolved r) {
    return r == Resolved::kWithin ? "within" : r == Resolved::kOutside ? "OUTSIDE" : "unresolved";
}

void print_row(const MetricInfo& info, const std::vector<double>& full, const std::vector<double>& active,
               Verdicts& v) {
    if (full.empty()) {  // --active-only: no first-mode members here to judge against
        std::printf("  %-26s %12s %12.5f  (not judged)\n", info.name, "-", mean_of(active));
        return;
    }
    const double f = mean_of(full), a = mean_of(active);
    const double diff = a - f;
    const double rel = f != 0 ? diff / std::abs(f) : 0;
    // 2 % of the full value, or the absolute tolerance near zero
    const double tolerance = std::max(0.02 * std::abs(f), info.tolerance_abs);
    const bool ok = std::abs(diff) <= tolerance;
    v.all_ok = v.all_ok && ok;
    std::printf("  %-26s %12.5f %12.5f %+11.5f %+8.2f%%  %-7s", info.name, f, a, diff, 100 * rel,
                ok ? "ok" : "OUTSIDE");
    if (full.size() > 1) {
        const double sf = sd_of(full), sa = sd_of(active);
        const double se = std::sqrt((sf * sf + sa * sa) / full.size());
        const Resolved r = resolve(diff, se, tolerance);
        v.none_outside = v.none_outside && r != Resolved::kOutside;
        v.unresolved += r == Resolved::kUnresolved;
        std::printf(" %10.5f %10.5f %10.5f (%5.2f%%)  %s", sf, sa, se, f != 0 ? 100 * se / std::abs(f) : 0.0,
                    resolved_name(r));
    }
    std::printf("\n");
}

}  // namespace snowdem::bench
