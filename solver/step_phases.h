#pragma once
// The phases of a step that the two-pass step (dem_world.cpp) and the
// streamed one (streamed_step.cpp) share. Internal to the solver.
#include "dem_world.h"

#include <cstdint>

namespace snowdem::solver {

/// Adds to the particles [lo, hi) (block t) the forces the earlier blocks
/// left for them in s.work.boundary, in block order, then the bonds' loads and
/// the board's shares.
void collect_forces(DemState& s, int t, std::uint32_t lo, std::uint32_t hi);

/// Stops the run (NumericalFailure) if `worst_speed2`, a kick's largest
/// squared speed, is over the limit or NaN, naming the fastest particle.
void check_particles(const DemConfig& cfg, const DemState& s, double worst_speed2);

}  // namespace snowdem::solver
