#include "profile_table.h"

#include <algorithm>
#include <cmath>

namespace snowdem::solver::flex {

double ProfileTable::at(double x) const {
    if (x <= x_m.front()) return value.front();
    if (x >= x_m.back()) return value.back();
    const auto hi = std::upper_bound(x_m.begin(), x_m.end(), x) - x_m.begin();
    const auto lo = hi - 1;
    const double u = (x - x_m[lo]) / (x_m[hi] - x_m[lo]);
    return value[lo] + u * (value[hi] - value[lo]);
}

ProfileTable uniform_profile(double value) { return {{0.0}, {value}}; }

std::string check(const ProfileTable& t) {
    if (t.x_m.empty()) return "needs at least one station";
    if (t.x_m.size() != t.value.size()) return "x_m and value differ in length";
    for (std::size_t k = 0; k < t.x_m.size(); ++k) {
        if (!std::isfinite(t.x_m[k]) || !std::isfinite(t.value[k])) return "not finite";
        if (k > 0 && !(t.x_m[k] > t.x_m[k - 1])) return "x_m must be strictly ascending";
    }
    return "";
}

}  // namespace snowdem::solver::flex
