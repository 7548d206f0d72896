#pragma once
// The active region: far from the board a settled bed is at rest.
// Mobile particles that are neither near the board nor next to a moving
// particle sleep: they are not integrated, and contacts between two sleepers
// are skipped (their springs are kept as they are). A particle wakes when the
// board's box grown by a margin reaches it, or when a neighbour moves faster
// than the wake speed; it wakes at rest with its full contact forces (it is
// not integrated on the step it wakes, its old force is replaced by the new).
#include "dem_world.h"

namespace snowdem::solver {

/// Awake-state codes in DemState::awake.
enum AwakeState : std::uint8_t {
    kAsleep = 0,
    kAwake = 1,
    kWaking = 2,  ///< woke at the last update: gets forces this step, integrated from the next
};

/// Recomputes who sleeps from the board's position and the particles'
/// speeds; particles that fall asleep stop (v = omega = 0). The seeds wake
/// their neighbours two hops out along the neighbour list, which holds every
/// pair within a skin: so with sleepers the skin also sets how far the waking
/// reaches, and a wider skin gives (slightly) different results.
void update_active_region(const DemConfig& cfg, DemState& s);

/// The rows the step must visit while some snow sleeps: those of awake (or
/// waking) particles and those holding a pair with one, as ascending
/// intervals [lo, hi) flattened; intervals less than a few rows apart are
/// merged (a sleeping row costs its filter only). `same_list`: the list is the
/// one StepWorkspace::active_rows were found with (an update of who sleeps, no
/// rebuild since), so only the rows that can list a particle woken since
/// (kWaking) are searched besides them; the result is the same.
std::vector<std::uint32_t> awake_rows(const DemState& s, bool same_list);

}  // namespace snowdem::solver
