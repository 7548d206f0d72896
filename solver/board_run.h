#pragma once
// One board on one bed: the paper's run (docs/model.md).
#include "observer.h"
#include "run_record.h"
#include "scenario.h"
#include "snow_bed.h"

namespace snowdem::solver {

/// Blocks of a run's force pass (DemConfig::force_blocks), whatever the thread
/// count: a run gives the same bits on one thread or two, in a study of one
/// run at a time or of several, and when it gets more threads part way
/// (Observer::threads). Two, as the bed's settling: the runs validated before
/// it was fixed ran on two threads.
inline constexpr int kRunForceBlocks = kBedForceBlocks;

/// Time step actually used: run.dt_s, or t_c / 20 of the stiffest contact.
/// Throws InvalidScenario when run.dt_s exceeds t_c / 10.
double choose_time_step(const SnowParams& snow, const BoardDesign& board, const RunParams& run);

/// Runs `board` on a copy of `bed`. Throws NumericalFailure, Cancelled, InvalidScenario.
RunRecord run_board(const Study& study, const BoardDesign& board, const SnowBed& bed,
                    int bed_index, const Observer& observer = {});

}  // namespace snowdem::solver
