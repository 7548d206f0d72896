#include "dem_world.h"

#include "active_region.h"
#include "block_claims.h"
#include "board_contacts.h"
#include "edge_control.h"
#include "errors.h"
#include "pair_forces.h"
#include "particle_integrator.h"
#include "step_phases.h"
#include "stepped_rows.h"
#include "streamed_step.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <sstream>

namespace snowdem::solver {

using Eigen::Vector3d;
using V3Map = Eigen::Map<Vector3d>;
using V3CMap = Eigen::Map<const Vector3d>;

Vector3d load_torque(const std::vector<TorqueSegment>& loads, double t_s) {
    Vector3d tau = Vector3d::Zero();
    for (const auto& seg : loads)
        if (t_s >= seg.start_s && t_s < seg.end_s) tau += seg.torque_Nm;
    return tau;
}

ContactParams particle_contact_params(const SnowParams& snow) {
    return make_contact_params(snow.normal_stiffness_N_m, snow.normal_stiffness_N_m * snow.tangential_stiffness_ratio,
                               damping_ratio_from_restitution(snow.restitution), snow.friction_particle,
                               snow.rolling_friction);
}

ContactParams board_contact_params(const SnowParams& snow) {
    ContactParams p = particle_contact_params(snow);
    p.friction = snow.friction_board;
    p.rolling_friction = 0;
    return p;
}

namespace {

// ---- phase: integrate (particle_integrator.cpp) ------------------------------

// Mobile and awake (a particle waking this step is not integrated until the next).
bool integrated(const DemState& s, std::size_t i) {
    return s.particles.flag[i] == kMobile && (s.awake.empty() || s.awake[i] == kAwake);
}

Vector3d board_total_force(const DemConfig& cfg, const BoardBody& b) {
    return b.snow_force_N + cfg.gravity_m_s2 * b.props.mass_kg;
}

// the rider at height makes the controller's torque by its lean (rider_leg.h)
Vector3d board_total_torque(const BoardBody& b, double t_s) {
    if (b.rider) return b.snow_torque_Nm + b.state.attitude * load_torque(b.loads, t_s) + b.rider->torque_Nm;
    return b.snow_torque_Nm + b.state.attitude * load_torque(b.loads, t_s) +
           edge_control_torque_Nm(b.edge_control, b.edge_memory, b.props, b.state, t_s);
}

// ---- phase: neighbours ------------------------------------------------------

// Particles that fell below the slope or flew far away take no further part.
void mark_lost(const DemConfig& cfg, Particles& p) {
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.flag[i] != kMobile) continue;
        if (p.position_m[3 * i + 2] < cfg.lost_below_z_m) {
            p.flag[i] = kLost;
            for (int d = 0; d < 3; ++d) p.velocity_m_s[3 * i + d] = p.angular_velocity_rad_s[3 * i + d] = 0;
        }
    }
}

bool any_lost(const Particles& p) { return std::find(p.flag.begin(), p.flag.end(), kLost) != p.flag.end(); }

void set_inverse_masses(DemState& s) {
    const Particles& p = s.particles;
    s.work.inverse_mass_per_kg.resize(p.size());
    s.work.largest_inverse_mass_per_kg = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        s.work.inverse_mass_per_kg[i] = p.flag[i] == kFixed ? 0.0 : 1.0 / p.mass_kg[i];
        s.work.largest_inverse_mass_per_kg =
            std::max(s.work.largest_inverse_mass_per_kg, s.work.inverse_mass_per_kg[i]);
    }
}

// The particle list is rebuilt when a particle moved more than skin/2 since
// its build. The board's candidates, only when the board's motion plus the
// particles' since the candidates were found could close their 2-skin margin:
// a particle's motion since then is at most moved_now + moved_then, both
// measured from the particle list's reference positions.
void update_neighbors(const DemConfig& cfg, DemState& s, bool force, double moved_m) {
    const bool rebuild = force || moved_m >= 0.5 * cfg.skin_m;
    if (rebuild) {
        mark_lost(cfg, s.particles);
        // with sleeping snow, most rows are where they were: copy those
        const bool keep_still = !force && !s.awake.empty() && cfg.fast.compact_rows;
        rebuild_neighbor_list(s.particles, cfg.skin_m, s.neighbors, keep_still);
        s.work.lost_may_be_listed = any_lost(s.particles);
        set_active_rows(cfg, s, /*same_list=*/false);
        // 1/m changes with the masses and fixed flags only: set at a forced
        // rebuild (the first) or when particles were added
        if (force || s.work.inverse_mass_per_kg.size() != s.particles.size()) set_inverse_masses(s);
    }
    if (!s.board) return;
    const BoardBody& b = *s.board;
    if (rebuild || board_displacement(cfg, b) + moved_m + b.particles_moved_at_build_m >= 2 * cfg.skin_m)
        refresh_board_candidates(cfg, s, rebuild ? 0.0 : moved_m);
}

// ---- phase: forces ----------------------------------------------------------

// Forces at t + dt, then (with `kick`) the second half kick. Each block of
// rows (and its particles) is taken by one thread (block_claims.h), which
// writes the block's pair forces straight into the particle arrays, except
// those on particles of a later block, which it leaves in s.work.boundary; the
// first thread done also does the board. After one barrier the blocks are
// taken again: what was left for each is added, in block order, and it is
// kicked. No full-size per-thread buffers (memory, and a pass over them, saved).
// Returns the largest squared speed of an integrated particle (for the check).
double forces_and_kick(const DemConfig& cfg, DemState& s, bool kick) {
    const int blocks = static_cast<int>(s.work.row_split.size()) - 1;
    s.work.boundary.resize(blocks);
    double worst2 = 0;
    BlockClaims claims(blocks), collect_claims(blocks);
#pragma omp parallel num_threads(std::min(blocks, omp_get_max_threads())) reduction(max : worst2)
    {
        for_claimed_blocks(claims, [&](int t) {
            s.work.boundary[t].clear();
            for_active_rows(s, s.work.row_split[t], s.work.row_split[t + 1], [&](std::uint32_t lo, std::uint32_t hi) {
                pair_forces(cfg, s, lo, hi, s.work.row_split[t + 1], s.particles.force_N.data(),
                            s.particles.torque_Nm.data(), s.work.boundary[t]);
            });
        });
        // the board's contacts (their loads are added after the barrier, so
        // which thread computes them changes no bit): whichever is done first
#pragma omp single nowait
        if (s.board) board_forces(cfg, s);
        // the bonds' loads, likewise added after the barrier
#pragma omp single nowait
        if (!s.bonds.empty())
            bond_loads(cfg.bond, cfg.dt_s, s.particles, s.work.inverse_mass_per_kg, s.awake, s.bonds);
#pragma omp barrier
        for_claimed_blocks(collect_claims, [&](int t) {
            collect_forces(s, t, s.work.row_split[t], s.work.row_split[t + 1]);
            if (kick)
                for_active_rows(s, s.work.row_split[t], s.work.row_split[t + 1],
                    [&](std::uint32_t lo, std::uint32_t hi) {
                    worst2 = std::max(worst2, kick_particles(cfg, s, lo, hi));
                });
        });
    }
    return worst2;
}

// ---- phase: checks ----------------------------------------------------------

[[noreturn]] void fail(const DemState& s, const std::string& what) {
    std::ostringstream m;
    m << "numerical failure at step " << s.step << ", t = " << s.t_s << " s: " << what;
    throw NumericalFailure(m.str());
}

void check_board(const DemConfig& cfg, const DemState& s) {
    if (!s.board) return;
    const auto& b = *s.board;
    const double v = b.state.velocity_m_s.norm();
    if (!(v <= cfg.speed_limit_m_s) || !b.state.attitude.coeffs().allFinite() ||
        !b.state.angular_momentum.allFinite()) {
        std::ostringstream m;
        m << "the board's state is not finite or too fast (speed " << v << " m/s)";
        fail(s, m.str());
    }
}

// One step. `kick_pending`: the last step left its particles' kick to this
// step's predict; `leave_kick`: this step leaves its own to the next.
void step_once(const DemConfig& cfg, DemState& s, bool kick_pending, bool leave_kick) {
    if (streamable(cfg, s)) return step_once_streamed(cfg, s, kick_pending, leave_kick);
    const double h = 0.5 * cfg.dt_s;
    // the forces at t become the old ones; predict and drift with them
    s.particles.force_N.swap(s.work.force_old_N);
    s.particles.torque_Nm.swap(s.work.torque_old_Nm);
    const PredictResult predicted = predict_particles(cfg, s, kick_pending);
    if (kick_pending) check_particles(cfg, s, predicted.kick_speed2);  // (the last step's)
    if (s.board) {
        BoardBody& b = *s.board;
        const Vector3d f = board_total_force(cfg, b), tq = board_total_torque(b, s.t_s);
        kick(b.props, b.state, f, tq, h);
        drift(b.props, b.state, cfg.dt_s);
        if (b.flex) flex::advance_beam(*b.flex);  // to t + dt with the loads at t
        b.predicted_dv_m_s = f * (h / b.props.mass_kg);
        b.predicted_dl = tq * h;
    }
    s.t_s += cfg.dt_s;
    ++s.step;
    const long builds = s.neighbors.builds;
    update_neighbors(cfg, s, false, predicted.moved_m);
    s.work.moved_bound_m = s.neighbors.builds != builds ? 0.0 : predicted.moved_m;
    // forces at t + dt, then kick with them
    const double worst_speed2 = forces_and_kick(cfg, s, !leave_kick);
    bound_next_move(cfg, s, predicted);
    if (s.board) {
        BoardBody& b = *s.board;
        kick(b.props, b.state, board_total_force(cfg, b), board_total_torque(b, s.t_s), h);
        advance_edge_control(b.edge_control, b.edge_memory, b.state.attitude, s.t_s, cfg.dt_s);
        b.predicted_dv_m_s.setZero();
        b.predicted_dl.setZero();
    }
    if (!leave_kick) check_particles(cfg, s, worst_speed2);
    check_board(cfg, s);
    if (cfg.active_region.enabled && s.step % cfg.active_region.update_every == 0) {
        update_active_region(cfg, s);
        set_active_rows(cfg, s, /*same_list=*/true);
    }
}

}  // namespace

// ---- phases shared with the streamed step (step_phases.h) -------------------

// Adds to the particles [lo, hi) (block t) the forces the earlier blocks
// left for them, in block order, then the bonds', then the board's (a fixed
// summation order, so a rerun is bit-identical for a split of the rows).
void collect_forces(DemState& s, int t, std::uint32_t lo, std::uint32_t hi) {
    double* f = s.particles.force_N.data();
    double* tq = s.particles.torque_Nm.data();
    const std::uint64_t reach = s.neighbors.reach;  // a block's partners lie within reach of its last row
    for (int u = 0; u < t; ++u) {
        if (s.work.row_split[u + 1] + reach <= lo) continue;  // block u ends too far before this one
        for (const BoundaryForce& r : s.work.boundary[u]) {
            if (r.j < lo || r.j >= hi) continue;
            for (int d = 0; d < 3; ++d) {
                f[3 * r.j + d] += r.force_N[d];
                tq[3 * r.j + d] += r.torque_Nm[d];
            }
        }
    }
    if (!s.bonds.empty())
        for (std::uint32_t i = lo; i < hi; ++i)
            for (int d = 0; d < 3; ++d) {
                f[3 * i + d] += s.bonds.load[6 * i + d];
                tq[3 * i + d] += s.bonds.load[6 * i + 3 + d];
            }
    if (!s.board) return;
    const BoardBody& b = *s.board;
    const auto first = std::lower_bound(b.candidates.begin(), b.candidates.end(), lo);
    for (std::size_t k = first - b.candidates.begin(); k < b.candidates.size() && b.candidates[k] < hi; ++k) {
        const std::uint32_t i = b.candidates[k];
        for (int d = 0; d < 3; ++d) {
            f[3 * i + d] += b.particle_load[6 * k + d];
            tq[3 * i + d] += b.particle_load[6 * k + 3 + d];
        }
    }
}

// A particle faster than the limit (or NaN) stops the run, named: the fastest
// one (a kick done in the next step's predict leaves the speeds predicted, so
// the one over the limit may no longer be). `worst_speed2` is the kick's.
void check_particles(const DemConfig& cfg, const DemState& s, double worst_speed2) {
    const double limit2 = cfg.speed_limit_m_s * cfg.speed_limit_m_s;
    if (worst_speed2 <= limit2) return;
    const Particles& p = s.particles;
    std::size_t worst = 0;
    double worst_v2 = -1;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (!integrated(s, i)) continue;
        const double v2 = V3CMap(&p.velocity_m_s[3 * i]).squaredNorm();
        if (!(v2 <= worst_v2)) worst = i, worst_v2 = v2 == v2 ? v2 : std::numeric_limits<double>::infinity();
    }
    std::ostringstream m;
    m << "particle " << p.id[worst] << " has speed " << std::sqrt(std::max(worst_v2, worst_speed2)) << " m/s (limit "
      << cfg.speed_limit_m_s << " m/s); the time step " << cfg.dt_s << " s is likely too large";
    fail(s, m.str());
}

void dem_initialize(const DemConfig& cfg, DemState& s) {
    Particles& p = s.particles;
    const std::size_t n = p.size();
    s.awake.clear();
    s.awake_count = static_cast<long>(p.count(kMobile));
    // the state may have been set from outside: no step is streamed before one has bounded the next
    s.work.moved_bound_m = s.work.next_move_bound_m = std::numeric_limits<double>::infinity();
    update_neighbors(cfg, s, true, 0.0);
    for (std::size_t i = 0; i < n; ++i)
        for (int d = 0; d < 3; ++d) {
            p.force_N[3 * i + d] = p.flag[i] == kMobile ? p.mass_kg[i] * cfg.gravity_m_s2[d] : 0.0;
            p.torque_Nm[3 * i + d] = 0;
        }
    forces_and_kick(cfg, s, false);
    s.work.force_old_N.resize(3 * n);
    s.work.torque_old_Nm.resize(3 * n);
    if (cfg.active_region.enabled) {
        update_active_region(cfg, s);
        set_active_rows(cfg, s, /*same_list=*/true);
    }
}

long dem_steps(const DemConfig& cfg, DemState& s, long count, const std::function<bool(const DemState&)>& stop) {
    // the caller may have moved particles or changed dt since the last call:
    // the first step measures the moves again (it is not streamed)
    s.work.moved_bound_m = std::numeric_limits<double>::infinity();
    // and it may have flagged particles lost that the list still holds
    s.work.lost_may_be_listed = any_lost(s.particles);
    bool kick_pending = false;
    for (long k = 0; k < count; ++k) {
        // the update of who sleeps reads the kicked velocities: no kick left over it
        const bool update_after = cfg.active_region.enabled && (s.step + 1) % cfg.active_region.update_every == 0;
        const bool leave_kick = k + 1 < count && !update_after;
        step_once(cfg, s, kick_pending, leave_kick);
        kick_pending = leave_kick;
        if (stop && stop(s)) {
            if (kick_pending) check_particles(cfg, s, kick_all_particles(cfg, s));  // its kick, alone
            return k + 1;
        }
    }
    return count;
}

void dem_step(const DemConfig& cfg, DemState& s) { dem_steps(cfg, s, 1); }

double mean_kinetic_energy(const Particles& p) {
    double e = 0;
    long count = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.flag[i] != kMobile) continue;
        const double inertia = 0.4 * p.mass_kg[i] * p.radius_m[i] * p.radius_m[i];
        e += 0.5 * p.mass_kg[i] * V3CMap(&p.velocity_m_s[3 * i]).squaredNorm() +
             0.5 * inertia * V3CMap(&p.angular_velocity_rad_s[3 * i]).squaredNorm();
        ++count;
    }
    return count ? e / count : 0.0;
}

}  // namespace snowdem::solver
