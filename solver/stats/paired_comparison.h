#pragma once
// Board a against board b on one metric, member by member (the same bed), and
// what the difference's interval lets a designer conclude.
#include <optional>
#include <span>
#include <string_view>

namespace snowdem::stats {

/// greater / less: the interval lies above / below zero; equivalent: the
/// whole interval lies inside +-margin (a difference too small to matter,
/// even where it excludes zero); unresolved: neither.
enum class Verdict { greater, less, equivalent, unresolved };

std::string_view verdict_name(Verdict v);

/// a - b over the members both boards ran with a finite value.
struct PairedComparison {
    int n = 0;                  ///< paired members used
    double difference = 0;      ///< mean of a_i - b_i (nan when n = 0)
    double stddev = 0;          ///< sd of the paired differences
    double ci_low = 0, ci_high = 0;  ///< the difference's interval at the comparison's level
    double effect_size = 0;     ///< difference / stddev (nan when n < 2; +-inf when stddev is 0)
    Verdict verdict = Verdict::unresolved;
    /// Members at which an interval like this one would resolve the
    /// comparison with 80 % power, if the true difference and spread were
    /// those seen: n itself when resolved, nullopt when no count would (no
    /// difference and no margin) or fewer than two members give no spread.
    std::optional<int> members;
};

/// `level`: two-sided coverage of the interval (0.95, or a sequential
/// study's per-look level); margin >= 0 in the metric's unit.
PairedComparison compare_paired(std::span<const double> a, std::span<const double> b, double margin,
                                double level = 0.95);

/// Smallest n >= n_min (at most n_max) with t_{(1+level)/2, n-1} + t_{power, n-1}
/// <= distance / stddev * sqrt(n): the members at which an interval of that
/// level clears `distance` with probability `power`. nullopt past n_max.
std::optional<int> members_for_power(double distance, double stddev, double level, double power, int n_min,
                                     int n_max = 100000);

}  // namespace snowdem::stats
