#pragma once
// One board on one bed: the paper's run (DESIGN.md §4-6).
#include "observer.h"
#include "run_record.h"
#include "scenario.h"
#include "snow_bed.h"

namespace snowdem::solver {

/// Time step actually used: run.dt_s, or t_c / 20 of the stiffest contact.
/// Throws InvalidScenario when run.dt_s exceeds t_c / 10.
double choose_time_step(const SnowParams& snow, const BoardDesign& board, const RunParams& run);

/// Runs `board` on a copy of `bed`. Throws NumericalFailure, Cancelled, InvalidScenario.
RunRecord run_board(const Study& study, const BoardDesign& board, const SnowBed& bed,
                    int bed_index, const Observer& observer = {});

}  // namespace snowdem::solver
