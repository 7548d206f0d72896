#pragma once
// The particles' time integration: velocity Verlet with a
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
    double speed_m_s;      ///< largest |component| of the velocities after the predict (m/s)
    double old_force_N;    ///< largest |component| of the forces at t it used (N)
};

/// What the predict of a range of rows found (squared, to be combined by max).
struct RowPredict {
    double moved2_m2;          ///< largest squared displacement of an integrated particle since the list's build (if measured)
    double kick_speed2_m2_s2;  ///< largest squared speed after the pending kick (0 if none)
    double speed_m_s;          ///< largest |component| of the velocities after the predict (m/s)
    double old_force_N;        ///< largest |component| of the forces at t it used (N)
};

/// The predict (after the pending kick with `pending_kick`) of the rows
/// [lo, hi) on the calling thread, as predict_particles() does each of its
/// blocks' rows: the same bits whichever thread or range does a particle.
/// Without `measure_moved` it reads no reference positions (moved2_m2 is 0):
/// a streamed step knows from a bound that no rebuild can be due.
RowPredict predict_row_range(const DemConfig& cfg, DemState& s, std::size_t lo, std::size_t hi, bool pending_kick,
                             bool measure_moved);

/// Predicts every stepped particle from the forces at t, which are in
/// s.work.force_old_N / s.work.torque_old_Nm (the caller swapped them in), and starts
/// s.particles.force_N / torque_Nm at gravity (mobile) or zero. With
/// `pending_kick`, first does the previous step's kick, which needs the forces
/// before t: they are still in s.particles.force_N / torque_Nm on entry.
/// Runs on the threads' blocks of the stepped rows (stepped_rows.h).
PredictResult predict_particles(const DemConfig& cfg, DemState& s, bool pending_kick);

/// What bounds how far the next step can move a particle (streamed steps,
/// streamed_step.h): the largest |component| of the velocities, of the forces
/// at t (s.particles.force_N: the next kick's a_new) and of those before
/// (s.work.force_old_N), and the largest 1/m. Combined by max.
struct MoveBoundTerms {
    double speed_m_s = 0;
    double force_N = 0;
    double old_force_N = 0;
    double inverse_mass_per_kg = 0;
};

/// The largest |component| of s.particles.force_N over rows [lo, hi) (N):
/// the one term of the bound that the predict cannot give (RowPredict and
/// PredictResult have the others).
double largest_force_component_N(const DemState& s, std::size_t lo, std::size_t hi);

/// The most the next step can move any particle, by its pending kick
/// v += (a_new - a_old) dt/2 (damping only shrinks it) and predict
/// x += (v + a_new dt/2) dt: |dx| <= dt (|v| + dt |a_new| + dt/2 |a_old|),
/// each norm at most sqrt(3) times the largest component (m). NaN if a term is.
double next_move_bound_m(const DemConfig& cfg, const MoveBoundTerms& terms);

/// The kick v += (a_new - a_old) dt/2 (and the settling's background damping)
/// of the integrated particles among rows [lo, hi), with a_new in
/// s.particles.force_N and a_old in s.work.force_old_N. A particle that woke at the
/// last update becomes integrated here (from the next step on). Returns the
/// largest squared speed among them (NaN counts as infinite).
double kick_particles(const DemConfig& cfg, DemState& s, std::uint32_t lo, std::uint32_t hi);

/// The same kick on every stepped particle, on the threads' blocks (a kick
/// left pending, done on its own). Returns the largest squared speed.
double kick_all_particles(const DemConfig& cfg, DemState& s);

}  // namespace snowdem::solver
