#pragma once
// The run parameters a study may sweep (SweepParams::field "run.<key>"):
// every board is the one base board, and board k's run takes the sweep's
// value k. A board key is swept on the boards themselves instead.
#include "scenario.h"

#include <cstddef>
#include <span>
#include <string>
#include <string_view>

namespace snowdem::solver {

/// One run parameter a sweep may set.
struct RunSweepField {
    std::string_view field;           ///< the sweep's spelling, "run.initial_speed_m_s"
    std::string_view unit;            ///< its unit for an axis, "m/s"
    double& (*member)(RunParams& run);  ///< the parameter in a run
};

/// The sweepable run parameters, in the order error messages list them.
std::span<const RunSweepField> run_sweep_fields();

/// The entry spelled `field`; nullptr for anything else (a board key, say).
const RunSweepField* find_run_sweep_field(std::string_view field);

/// The run of board `board_index` of `study`: study.run with a run sweep's
/// value of that board set; study.run as it is without a run sweep (or
/// when the sweep holds no value of that board).
RunParams run_of_board(const Study& study, std::size_t board_index);

/// The swept field for an axis: a run parameter with its unit,
/// "run.initial_speed_m_s (m/s)"; a board key as it is (it ends in its unit).
std::string sweep_axis_label(const SweepParams& sweep);

}  // namespace snowdem::solver
