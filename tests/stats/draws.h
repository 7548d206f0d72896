#pragma once
// Seeded draws for the statistics tests: every test sees the same numbers.
#include <cmath>
#include <random>
#include <vector>

namespace snowdem::stats::testing {

/// n normal values of mean `mean` and sd `sd`.
inline std::vector<double> normal_draw(std::mt19937_64& rng, int n, double mean, double sd) {
    std::normal_distribution<double> dist(mean, sd);
    std::vector<double> v(n);
    for (double& x : v) x = dist(rng);
    return v;
}

/// n values drawn with replacement from `pool`.
inline std::vector<double> resample(std::mt19937_64& rng, const std::vector<double>& pool, int n) {
    std::uniform_int_distribution<std::size_t> pick(0, pool.size() - 1);
    std::vector<double> v(n);
    for (double& x : v) x = pool[pick(rng)];
    return v;
}

inline double mean_of(const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return s / v.size();
}

/// Three binomial standard errors of a rate p over `trials`: the slack a
/// count of independent draws is allowed.
inline double three_se(double p, int trials) { return 3 * std::sqrt(p * (1 - p) / trials); }

}  // namespace snowdem::stats::testing
