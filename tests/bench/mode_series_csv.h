#pragma once
// The CSV files of active_region_validation --csv: the first members' series
// side by side, and every member's averaging bins with each mode's mean and
// the standard error of their difference.
#include "solver/board_run.h"

#include <string>
#include <vector>

namespace snowdem::bench {

// The two runs' series side by side.
void write_csv(const std::string& path, const solver::RunRecord& full, const solver::RunRecord& active);

// The averaging bins of every member of both modes: per bin, each mode's
// mean of F_Y, Y, attack and edge angle, and the difference's standard error.
/// Nothing is written when the second mode has no members.
void write_bins_csv(const std::string& path, const std::vector<std::vector<solver::AverageBin>> (&bins)[2]);

}  // namespace snowdem::bench
