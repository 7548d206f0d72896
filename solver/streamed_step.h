#pragma once
// Streamed steps (FastPaths::streamed_steps): a step's predict and force pass
// in one sweep over each block's rows, so that a particle's state comes into
// the caches once a step instead of twice, where that gives the bits of the
// two passes apart (dem_world.cpp's step_once()): no board, nobody asleep, and
// no list rebuild possible in the step, as a bound of the step's moves shows.
#include "dem_world.h"
#include "particle_integrator.h"

namespace snowdem::solver {

/// Whether the coming step may be streamed: nothing but particle pairs, and
/// the moves since the list's build (StepWorkspace::moved_bound_m) plus the most
/// the step can move a particle (StepWorkspace::next_move_bound_m) under skin/2.
bool streamable(const DemConfig& cfg, const DemState& s);

/// After a step done apart, with the forces at t complete: the bound of the
/// next step's moves (StepWorkspace::next_move_bound_m; infinite where no step
/// may be streamed), from the predict's maxima and those of the new forces.
void bound_next_move(const DemConfig& cfg, DemState& s, const PredictResult& predicted);

/// One step as one sweep; only where streamable(). `kick_pending`: the last
/// step left its particles' kick to this step's predict; `leave_kick`: this
/// step leaves its own to the next.
void step_once_streamed(const DemConfig& cfg, DemState& s, bool kick_pending, bool leave_kick);

}  // namespace snowdem::solver
