#pragma once
// The board's contacts with the snow, for the two-pass step (dem_world.cpp):
// which particles are near it, and the forces of those that touch it, against
// the rigid shape or, with a flexible board, the bent one (flex/flex_body.h).
// Internal to the solver.
#include "dem_world.h"

namespace snowdem::solver {

/// Finds the particles within reach of the board (BoardBody::candidates),
/// handing each one's spring over. `particles_moved_m`: the particles' largest
/// displacement from the neighbour list's reference now.
void refresh_board_candidates(const DemConfig& cfg, DemState& s, double particles_moved_m);

/// Largest displacement of any point of the board's surface since the
/// candidates were found (m); with a flexible board, plus how much further the
/// bend may reach than the candidates' box allowed for (negative while it is
/// inside it).
double board_displacement(const DemConfig& cfg, const BoardBody& b);

/// The board's contacts: its total force and torque, each candidate's share
/// in b.particle_load (added with the particle's block after the barrier),
/// the normal force along the length (BoardBody::profile_base_N,
/// profile_edge_N) and, with a flexible board, the beam's loads.
void board_forces(const DemConfig& cfg, DemState& s);

}  // namespace snowdem::solver
