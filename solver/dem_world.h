#pragma once
// The DEM engine: spheres, an optional rigid board, one time step as named
// phases: kick-drift -> neighbours -> forces -> kick.
// Configuration (DemConfig) is apart from state (DemState).
#include "board_shape.h"
#include "bonds/bond_set.h"
#include "contact_law.h"
#include "edge_control.h"
#include "flex/flex_body.h"
#include "neighbor_list.h"
#include "particles.h"
#include "rider_leg.h"
#include "rigid_body.h"
#include "scenario.h"

#include <Eigen/Core>

#include <functional>
#include <limits>
#include <optional>
#include <vector>

namespace snowdem::solver {

/// The active region: snow far from the board and with no moving neighbour
/// sleeps (is not integrated; contacts among sleepers are skipped) and wakes
/// when the board or a moving neighbour comes near. Its physical settings
/// come from a run's RunParams (solver/scenario.h), the one place their
/// defaults, the validated ones, are set.
struct ActiveRegionParams {
    /// Off, with the run's default settings: a world built without a run
    /// (a bed settling, a probe, a bench) steps every particle.
    ActiveRegionParams() : ActiveRegionParams(RunParams{}) { enabled = false; }
    explicit ActiveRegionParams(const RunParams& run)
        : enabled(run.active_region),
          board_margin_m(run.active_region_margin_m),
          start_margin_m(run.active_region_start_margin_m),
          start_s(run.active_region_start_s),
          wake_speed_m_s(run.active_region_wake_speed_m_s) {}
    bool enabled;
    double board_margin_m;   ///< particles within this of the board's box stay awake (m)
    /// While the run's time is below start_s, start_margin_m replaces
    /// board_margin_m: the snow that takes the board's load as the turn starts
    /// lies further out than the snow that matters later (docs/validation.md).
    double start_margin_m;   ///< (m)
    double start_s;          ///< (s) 0: board_margin_m throughout
    double wake_speed_m_s;   ///< an awake particle moving faster keeps itself and its neighbours awake (m/s)
    int update_every = 10;   ///< steps between updates of who sleeps
};

/// The fast paths' switches, in one place with their defaults: each gives the
/// bits of the readable path it replaces, which runs with the switch off (the
/// reference the tests compare with), so none changes a result.
struct FastPaths {
    /// The predict in blocks of eight particles with AVX-512 where the CPU has
    /// it (predict_vector.h): the same bits as the scalar loop, which runs every
    /// row with false (the reference the tests compare with).
    bool vector_predict = true;
    /// The pair pass's filter in blocks of eight pairs with AVX-512 where the
    /// CPU has it (pair_filter_vector.h): the same batch as the scalar filter,
    /// which runs with false.
    bool vector_pair_filter = true;
    /// A step's predict and force pass in one sweep over the rows where they
    /// give the same bits as apart (solver/streamed_step.h):
    /// no board, nobody asleep, and no list rebuild possible this step.
    bool streamed_steps = true;
    /// Step only the rows that hold an awake particle or pair (StepWorkspace::active_rows)
    /// and, at a rebuild, re-find only the rows near snow that moved. Off: every
    /// row is swept and skips its sleeping pairs (the reference the tests compare with).
    bool compact_rows = true;
};

/// The working precision of the particle pairs' contact law (pair_forces.h).
enum class PairPrecision {
    kDouble,  ///< every operation in double: pair_forces_reference() bit for bit
    /// Positions, velocities, the contact test, the sums and the integration
    /// in double; each touching pair's law in float, on differences taken in
    /// double and rounded once (the springs are kept in float either way).
    /// Twice the lanes a vector: the 100 k bench 1.18x on one thread and on
    /// two. The default: per pass within float rounding of kDouble
    /// (PairForces.MixedLaw*), and on the paper's study no result moves
    /// further than a 1 nm shift of the board's start moves it
    /// (docs/validation.md, mixed precision).
    kMixed,
};

/// The pairs' law a run asks for (RunParams::mixed_precision).
inline PairPrecision pair_precision_of(const RunParams& run) {
    return run.mixed_precision ? PairPrecision::kMixed : PairPrecision::kDouble;
}

struct DemConfig {
    ContactParams particle;           ///< particle-particle law
    ContactParams board;              ///< particle-board law
    Eigen::Vector3d gravity_m_s2 = Eigen::Vector3d(0, 0, -9.81);  ///< in the simulation frame (m/s^2)
    double dt_s = 1e-5;               ///< (s)
    double skin_m = 1e-3;             ///< Verlet skin (m)
    double speed_limit_m_s = 30;      ///< faster is a numerical failure (m/s)
    double lost_below_z_m = -0.3;     ///< particles below this have left the slope (m)
    double background_damping_per_s = 0;  ///< v, omega decay as exp(-c t); settling only (1/s)
    /// Blocks of rows the force pass is split into (StepWorkspace::row_split); 0:
    /// blocks for the threads (one a thread, or with two threads the twelve
    /// of two_ended_block_ends(), block_claims.h). The split fixes the order
    /// in which a particle's forces are summed, so a fixed count gives the
    /// same bits on any thread count (the bed build: kBedForceBlocks; board
    /// runs: kRunForceBlocks); threads beyond it idle in that pass.
    int force_blocks = 0;
    FastPaths fast;                   ///< the switches of the fast paths, all giving the reference's bits
    PairPrecision pair_precision = pair_precision_of(RunParams{});  ///< the particle pairs' law
    ActiveRegionParams active_region;     ///< sleeping of resting snow far from the board
    BondParams bond;                      ///< the bonds' material (DemState::bonds)
};

/// Bins of equal length from tail to nose that the board's contact force
/// along its length is summed in (BoardBody::profile_base_N): 5 cm on 1.5 m.
inline constexpr int kProfileBins = 30;

/// The board inside the DEM world: a rigid body, or with `flex` the rigid
/// body of its mean motion and the beam of its bending and twist about it.
struct BoardBody {
    BoardShape shape;
    RigidBodyProps props;
    RigidBodyState state;                  ///< simulation frame
    std::vector<TorqueSegment> loads;      ///< board-frame torque program
    // outputs of the last force computation, simulation frame
    Eigen::Vector3d snow_force_N = Eigen::Vector3d::Zero();
    Eigen::Vector3d snow_torque_Nm = Eigen::Vector3d::Zero();  ///< about the centre (N m)
    int contacts = 0;
    // particles near the board (refreshed with the neighbour list), each with its spring
    std::vector<std::uint32_t> candidates;
    std::vector<double> spring_m;          ///< (candidates x 3)
    RigidBodyState at_list_build;
    double particles_moved_at_build_m = 0; ///< particles' largest displacement from the list reference then (m)
    // during the force pass: the second half kick's expected v and L change,
    // so contacts see the board's velocity at the end of the step
    Eigen::Vector3d predicted_dv_m_s = Eigen::Vector3d::Zero();
    Eigen::Vector3d predicted_dl = Eigen::Vector3d::Zero();
    // the board's force (N) and torque (N m) on each candidate from the last
    // force pass, added by the thread that owns the particle: (candidates x 6)
    std::vector<double> particle_load = {};
    EdgeControl edge_control = {};         ///< the rider's edge-angle controller, added to `loads`
    EdgeControlState edge_memory = {};     ///< its integrated error
    std::optional<flex::FlexBody> flex = {};  ///< the beam (flex/flex_body.h); empty: rigid
    // the normal force of the last force pass's contacts by length bin, on the
    // base and on the edges (N): (kProfileBins), tail first
    std::vector<double> profile_base_N = {};
    std::vector<double> profile_edge_N = {};
    /// the rider's centre of mass at its height, its load set with the
    /// snow's (rider_leg.h); empty: the rider's load at the centre
    std::optional<RiderLeg> rider = {};
};

/// A pair's force on a particle that another thread owns: the thread that
/// computed it leaves it here, the owner adds it after the pair pass.
struct BoundaryForce {
    std::uint32_t j;        ///< particle index
    double force_N[3];      ///< (N)
    double torque_Nm[3];    ///< (N m)
};

/// What a step computes from the state and keeps for the next one: the
/// blocks the passes are split into, the stepped rows, the forces left
/// between blocks, the previous forces, derived per-particle constants and
/// the bounds that decide whether a step may be streamed. Rebuilt from the
/// state (dem_initialize(), the list's rebuilds, dem_steps()).
struct StepWorkspace {
    /// (blocks + 1) the force pass's blocks of rows, by stepped pairs
    /// (DemConfig::force_blocks); the thread that takes a block
    /// (block_claims.h) writes its rows' particles
    std::vector<std::uint32_t> row_split;
    /// (blocks + 1) the per-particle passes' blocks (predict, kick): one a
    /// thread, or two_ended_block_ends() with two, as shares of the stepped
    /// rows, or of the awake particles in them while some snow
    /// sleeps (sleepers are skipped). Their work is per particle, not per pair, and a
    /// bed's pairs are not spread like its particles (a falling bed's top has
    /// none), so one split cannot balance both. A particle's predict and kick
    /// do not depend on the thread that does them: the bits are the same.
    std::vector<std::uint32_t> particle_split;
    /// Rows stepped, as intervals [lo, hi) flattened (lo0, hi0, lo1, hi1, ...),
    /// ascending: every row when nobody sleeps; with sleepers (compact), the rows
    /// of awake particles and of pairs with an awake partner. A particle outside
    /// them is asleep with no awake neighbour. The force arrays of every
    /// asleep particle are stale (the predict skips it; pairs with an awake
    /// partner still add to them): they are set again in the predict after it
    /// wakes, before its forces are first used.
    std::vector<std::uint32_t> active_rows;
    std::vector<std::vector<BoundaryForce>> boundary;  ///< (blocks) per block: its forces on later blocks' particles
    std::vector<double> force_old_N, torque_old_Nm;  ///< (n x 3) forces of the previous step
    std::vector<double> inverse_mass_per_kg;     ///< (n) 1/m, 0 for fixed: m* = 1 / (w_i + w_j) without branches
    double largest_inverse_mass_per_kg = 0;      ///< the largest of them (1/kg)
    /// At least the largest displacement of an integrated particle since the
    /// list's build, as of the last step (m; infinite: not known): measured by
    /// a step apart, the sum of the steps' bounds since by streamed steps
    double moved_bound_m = std::numeric_limits<double>::infinity();
    /// The most the next step can move a particle (m; infinite: not known):
    /// with moved_bound_m, whether it may need a rebuild of the list
    double next_move_bound_m = std::numeric_limits<double>::infinity();
    /// Whether some particle flagged kLost may still be in the neighbour
    /// list, so the pair pass must look at each listed pair's flags. A
    /// rebuild lists no lost particle, but code between dem_steps() calls may
    /// flag some (a bed's settling drops the fallen ones): dem_steps() and
    /// each rebuild set it from the flags (true: some particle is lost).
    bool lost_may_be_listed = true;
};

/// The physical state of the DEM world, with its step's workspace apart.
struct DemState {
    Particles particles;
    NeighborList neighbors;
    std::optional<BoardBody> board;
    BondSet bonds;                               ///< bonded snow's bonds; empty: unbonded
    double t_s = 0;
    long step = 0;
    std::vector<std::uint8_t> awake;             ///< (n) 1 = integrated; empty when the active region is off
    long awake_count = 0;                        ///< awake mobile particles (all mobile when off)
    StepWorkspace work;                          ///< not state: recomputed from it
    long streamed_steps = 0;                     ///< steps done as one sweep (FastPaths::streamed_steps)
};

/// Board-frame load torque at time t: the sum of the active segments (N m).
Eigen::Vector3d load_torque(const std::vector<TorqueSegment>& loads, double t_s);

/// Contact coefficients from the snow parameters.
ContactParams particle_contact_params(const SnowParams& snow);
ContactParams board_contact_params(const SnowParams& snow);

/// Builds the neighbour list and the forces at t; call once before stepping.
void dem_initialize(const DemConfig& cfg, DemState& s);
/// Advances one time step. Throws NumericalFailure on divergence.
void dem_step(const DemConfig& cfg, DemState& s);

/// Advances `count` steps, the same as `count` calls of dem_step() bit for
/// bit, but leaving each step's particle kick to the next step's predict (one
/// pass over the particle arrays a step instead of two; particle_integrator.h).
/// After each step `stop` (if given) may end the run early: it sees the time,
/// the step and the board, not the particles' velocities (their kick may be
/// pending then). Returns the steps done. On return the state is complete;
/// after a NumericalFailure the particles' velocities may be a kick short
/// (or, after a streamed step, the step's forces done). Its steps are
/// streamed where that gives the same bits (FastPaths::streamed_steps).
long dem_steps(const DemConfig& cfg, DemState& s, long count,
               const std::function<bool(const DemState&)>& stop = {});

/// Mean kinetic energy of mobile particles, translation + rotation (J).
double mean_kinetic_energy(const Particles& p);

}  // namespace snowdem::solver
