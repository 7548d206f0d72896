#pragma once
// Particle-particle forces of one block of half-list rows
// (docs/model.md, the contact law): the step's hot loop.
#include "dem_world.h"

#include <cstdint>
#include <vector>

namespace snowdem::solver {

/// Pair forces of the rows [begin, end), a block whose particles the caller writes, added
/// into f (n x 3, N) and tq (n x 3, N m); each touching pair's spring is
/// advanced, a pair out of contact has its spring cleared. A partner j >= end
/// belongs to a later block: its share is appended to `out` instead. Pairs of
/// two sleeping particles are skipped and keep their springs.
/// Batched: the rows' pairs are filtered without branches, the contact law runs
/// on the touching pairs as one vectorisable loop, and the sums are made in list
/// order, so the result equals pair_forces_reference() bit for bit.
/// A listed particle flagged kLost is left out; the vector filter looks for
/// one only where s.work.lost_may_be_listed says there may be one (dem_steps()
/// keeps it; a caller that flags particles lost and calls this directly sets it).
void pair_forces(const DemConfig& cfg, DemState& s, std::uint32_t begin, std::uint32_t end, double* f,
                 double* tq, std::vector<BoundaryForce>& out);

/// The same for rows [begin, end) of a block whose particles run up to
/// own_end >= end (a stepped interval inside its block): partners at or beyond
/// own_end go to `out`.
void pair_forces(const DemConfig& cfg, DemState& s, std::uint32_t begin, std::uint32_t end, std::uint32_t own_end,
                 double* f, double* tq, std::vector<BoundaryForce>& out);

/// Reference implementation: one pair at a time with contact_kernel().
void pair_forces_reference(const DemConfig& cfg, DemState& s, std::uint32_t begin, std::uint32_t end, double* f,
                           double* tq, std::vector<BoundaryForce>& out);

}  // namespace snowdem::solver
