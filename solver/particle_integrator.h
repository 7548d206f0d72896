#pragma once
// The particles' time integration (DESIGN.md §3): velocity Verlet with a
// predicted velocity for the dashpots, in two halves around the force pass.
//
// Before the force pass (predict): x += (v + a dt/2) dt and v += a dt, so the
// damping sees v(t + dt) to O(dt^2) rather than the half-step velocity (whose
// O(dt) lag costs several per cent of restitution at dt = t_c/20). After it
// (kick): v += (a_new - a_old) dt/2, which gives velocity Verlet's v(t + dt).
//
// The kick of one step can be left pending and done in the same pass over the
// arrays as the next step's predict (DemState steps with dem_steps()): the
// same operations in the same order on each particle, so the same bits, with
// the state streamed through memory once a step instead of twice.
#include "dem_world.h"

#include <cstdint>

namespace snowdem::solver {

/// What one predict pass found.
struct PredictResult {
    double moved_m;        ///< largest displacement of an integrated particle since the list's build (m; inf before one)
    double kick_speed2;    ///< largest squared speed after the pending kick, if one was done (m^2/s^2; 0 if none)
};

/// Predicts every stepped particle from the forces at t, which are in
/// s.force_old_N / s.torque_old_Nm (the caller swapped them in), and starts
/// s.particles.force_N / torque_Nm at gravity (mobile) or zero. With
/// `pending_kick`, first does the previous step's kick, which needs the forces
/// before t: they are still in s.particles.force_N / torque_Nm on entry.
/// Runs on the threads' blocks of the stepped rows (stepped_rows.h).
PredictResult predict_particles(const DemConfig& cfg, DemState& s, bool pending_kick);

/// The kick v += (a_new - a_old) dt/2 (and the settling's background damping)
/// of the integrated particles among rows [lo, hi), with a_new in
/// s.particles.force_N and a_old in s.force_old_N. A particle that woke at the
/// last update becomes integrated here (from the next step on). Returns the
/// largest squared speed among them (NaN counts as infinite).
double kick_particles(const DemConfig& cfg, DemState& s, std::uint32_t lo, std::uint32_t hi);

/// The same kick on every stepped particle, on the threads' blocks (a kick
/// left pending, done on its own). Returns the largest squared speed.
double kick_all_particles(const DemConfig& cfg, DemState& s);

}  // namespace snowdem::solver
