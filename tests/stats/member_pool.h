#pragma once
// Real members of the study bed (tests/stats/data), to resample: their
// distributions are skewed and lumpy, unlike a normal draw.
#include <string>
#include <vector>

namespace snowdem::stats::testing {

/// The members of `board` for `metric` in study_bed_members.csv; fails the
/// calling test (empty vector) when the row is missing.
std::vector<double> member_pool(const std::string& board, const std::string& metric);

}  // namespace snowdem::stats::testing
