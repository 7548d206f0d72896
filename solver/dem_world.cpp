#include "dem_world.h"

#include "active_region.h"
#include "errors.h"
#include "pair_forces.h"
#include "stepped_rows.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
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

// ---- phase: integrate -------------------------------------------------------

// Velocity Verlet with a predicted velocity for the dashpots. Before the
// force pass: x += (v + a dt/2) dt and v += a dt, so the damping sees
// v(t + dt) to O(dt^2) rather than the half-step velocity (whose O(dt) lag
// costs several per cent of restitution at dt = t_c/20). After it:
// v += (a_new - a_old) dt/2, which gives velocity Verlet's v(t + dt) exactly.

// Mobile and awake (a particle waking this step is not integrated until the next).
bool integrated(const DemState& s, std::size_t i) {
    return s.particles.flag[i] == kMobile && (s.awake.empty() || s.awake[i] == kAwake);
}

// Predicts every integrated particle from the forces at t (force_old) and
// starts the new force arrays at gravity (mobile) or zero, over [lo, hi).
// Returns the largest squared displacement of an integrated particle since
// the neighbour list's build (m^2). Branch-free: fixed and mobile particles
// interleave in cell order, so a branch on the flag would mispredict often.
template <bool kSleepers, bool kRef>
double predict_rows(const DemConfig& cfg, DemState& s, std::size_t lo, std::size_t hi) {
    Particles& p = s.particles;
    const double dt = cfg.dt_s;
    const double g0 = cfg.gravity_m_s2.x(), g1 = cfg.gravity_m_s2.y(), g2 = cfg.gravity_m_s2.z();
    const double* __restrict f_old = s.force_old_N.data();
    const double* __restrict t_old = s.torque_old_Nm.data();
    const double* __restrict ref = s.neighbors.reference_position_m.data();
    const double* __restrict inv_mass = s.inverse_mass_per_kg.data();
    const double* __restrict mass = p.mass_kg.data();
    const double* __restrict rad = p.radius_m.data();
    const std::uint8_t* __restrict flag = p.flag.data();
    const std::uint8_t* __restrict awake = s.awake.data();
    double* __restrict x = p.position_m.data();
    double* __restrict v = p.velocity_m_s.data();
    double* __restrict w = p.angular_velocity_rad_s.data();
    double* __restrict f = p.force_N.data();
    double* __restrict tq = p.torque_Nm.data();
    double moved2 = 0;
    for (std::size_t i = lo; i < hi; ++i) {
        const bool mobile = flag[i] == kMobile;
        const bool integrate = mobile && (!kSleepers || awake[i] == kAwake);
        const double inv_m = inv_mass[i];
        const double inv_i = inv_m / (0.4 * rad[i] * rad[i]);
        double d2 = 0;
#pragma GCC unroll 3
        for (std::size_t k = 3 * i; k < 3 * i + 3; ++k) {
            const double a = f_old[k] * inv_m;
            const double xk = x[k] + (v[k] + 0.5 * a * dt) * dt;
            const double vk = v[k] + a * dt, wk = w[k] + t_old[k] * inv_i * dt;
            x[k] = integrate ? xk : x[k];
            v[k] = integrate ? vk : v[k];
            w[k] = integrate ? wk : w[k];
            if constexpr (kRef) d2 += (x[k] - ref[k]) * (x[k] - ref[k]);
        }
        moved2 = std::max(moved2, integrate ? d2 : 0.0);
        f[3 * i] = mobile ? mass[i] * g0 : 0.0;
        f[3 * i + 1] = mobile ? mass[i] * g1 : 0.0;
        f[3 * i + 2] = mobile ? mass[i] * g2 : 0.0;
        tq[3 * i] = tq[3 * i + 1] = tq[3 * i + 2] = 0.0;
    }
    return moved2;
}

// Returns the largest displacement of a mobile particle since the neighbour
// list's build (m); infinite before the first build. Each thread predicts the
// stepped rows of its block of the force pass (the same particles, in cache).
double predict_particles(const DemConfig& cfg, DemState& s) {
    const std::size_t n = s.particles.size();
    const bool have_ref = s.neighbors.reference_position_m.size() == 3 * n;
    const bool sleepers = !s.awake.empty();
    const int threads = static_cast<int>(s.row_split.size()) - 1;
    double moved2 = 0;
#pragma omp parallel num_threads(threads) reduction(max : moved2)
    {
        const int first = omp_get_thread_num(), stride = omp_get_num_threads();
        for (int t = first; t < threads; t += stride)
            for_active_rows(s, s.row_split[t], s.row_split[t + 1], [&](std::size_t lo, std::size_t hi) {
                double m2;
                if (sleepers)
                    m2 = have_ref ? predict_rows<true, true>(cfg, s, lo, hi) : predict_rows<true, false>(cfg, s, lo, hi);
                else
                    m2 = have_ref ? predict_rows<false, true>(cfg, s, lo, hi)
                                  : predict_rows<false, false>(cfg, s, lo, hi);
                moved2 = std::max(moved2, m2);
            });
    }
    return have_ref ? std::sqrt(moved2) : std::numeric_limits<double>::infinity();
}

Vector3d board_total_force(const DemConfig& cfg, const BoardBody& b) {
    return b.snow_force_N + cfg.gravity_m_s2 * b.props.mass_kg;
}

Vector3d board_total_torque(const BoardBody& b, double t_s) {
    return b.snow_torque_Nm + b.state.attitude * load_torque(b.loads, t_s);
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

// Particles within reach of the board: its body-frame box grown by the
// particle's radius and twice the skin. The list stays valid while the board's
// displacement plus the particles' (bounded via the neighbour list's
// reference, see update_neighbors) stays below 2 skins.
void refresh_board_candidates(const DemConfig& cfg, DemState& s, double particles_moved_m) {
    BoardBody& b = *s.board;
    const Particles& p = s.particles;
    const auto& d = b.shape.design();
    std::vector<std::uint32_t> next;
    const Eigen::Matrix3d rt = b.state.attitude.conjugate().toRotationMatrix();
    for (std::uint32_t i = 0; i < p.size(); ++i) {
        if (p.flag[i] == kLost) continue;
        const Vector3d rel = rt * (V3CMap(&p.position_m[3 * i]) - b.state.position_m);
        const double reach = p.radius_m[i] + 2 * cfg.skin_m;
        if (std::abs(rel.x()) > d.length_m / 2 + reach || std::abs(rel.y()) > d.width_m / 2 + reach) continue;
        if (rel.z() < -d.thickness_m / 2 - reach || rel.z() > d.thickness_m / 2 + d.kick_height_m + reach) continue;
        next.push_back(i);
    }
    // hand springs over (both lists ascending)
    std::vector<double> spring(3 * next.size(), 0.0);
    for (std::size_t a = 0, k = 0; k < next.size(); ++k) {
        while (a < b.candidates.size() && b.candidates[a] < next[k]) ++a;
        if (a < b.candidates.size() && b.candidates[a] == next[k])
            for (int c = 0; c < 3; ++c) spring[3 * k + c] = b.spring_m[3 * a + c];
    }
    b.candidates.swap(next);
    b.spring_m.swap(spring);
    b.at_list_build = b.state;
    b.particles_moved_at_build_m = particles_moved_m;
}

// Largest displacement of any point of the board since the last list build (m).
double board_displacement(const BoardBody& b) {
    const double angle = b.state.attitude.angularDistance(b.at_list_build.attitude);
    return (b.state.position_m - b.at_list_build.position_m).norm() + angle * b.shape.bounding_radius();
}

void set_inverse_masses(DemState& s) {
    const Particles& p = s.particles;
    s.inverse_mass_per_kg.resize(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) s.inverse_mass_per_kg[i] = p.flag[i] == kFixed ? 0.0 : 1.0 / p.mass_kg[i];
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
        const bool keep_still = !force && !s.awake.empty() && cfg.active_region.compact;
        rebuild_neighbor_list(s.particles, cfg.skin_m, s.neighbors, keep_still);
        set_active_rows(cfg, s);
        set_inverse_masses(s);
    }
    if (!s.board) return;
    const BoardBody& b = *s.board;
    if (rebuild || board_displacement(b) + moved_m + b.particles_moved_at_build_m >= 2 * cfg.skin_m)
        refresh_board_candidates(cfg, s, rebuild ? 0.0 : moved_m);
}

// ---- phase: forces ----------------------------------------------------------

// The board's contacts: its total force and torque, and each candidate's
// share in b.particle_load (added by the particle's owner thread).
void board_forces(const DemConfig& cfg, DemState& s) {
    BoardBody& b = *s.board;
    Particles& p = s.particles;
    const Eigen::Matrix3d r = b.state.attitude.toRotationMatrix();
    // the board's velocities predicted to the end of the step, like the particles'
    const Vector3d velocity = b.state.velocity_m_s + b.predicted_dv_m_s;
    RigidBodyState predicted = b.state;
    predicted.angular_momentum += b.predicted_dl;
    const Vector3d omega = angular_velocity(b.props, predicted);
    b.snow_force_N.setZero();
    b.snow_torque_Nm.setZero();
    b.contacts = 0;
    b.particle_load.assign(6 * b.candidates.size(), 0.0);
    for (std::size_t k = 0; k < b.candidates.size(); ++k) {
        const std::uint32_t i = b.candidates[k];
        V3Map spring(&b.spring_m[3 * k]);
        if (p.flag[i] == kLost) {
            spring.setZero();
            continue;
        }
        const Vector3d xi = V3CMap(&p.position_m[3 * i]);
        const SurfaceQuery q = b.shape.query(r.transpose() * (xi - b.state.position_m));
        const double ri = p.radius_m[i];
        if (q.distance_m >= ri) {
            spring.setZero();
            continue;
        }
        ++b.contacts;
        ContactGeometry g;
        g.normal = r * q.normal;  // from the board towards the particle
        g.overlap_m = ri - q.distance_m;
        const Vector3d arm = r * q.closest;  // board centre -> contact point
        const Vector3d v_particle = V3CMap(&p.velocity_m_s[3 * i]) +
                                    V3CMap(&p.angular_velocity_rad_s[3 * i]).cross(-ri * g.normal);
        const Vector3d v_board = velocity + omega.cross(arm);
        g.relative_velocity = v_particle - v_board;
        // the board is a rigid wall for the particle: m* = the particle's mass (DESIGN.md §5)
        g.effective_mass_kg = p.mass_kg[i];
        Vector3d xi_spring = spring;
        const ContactForce cf = contact_force(g, cfg.board, cfg.dt_s, xi_spring);
        spring = xi_spring;
        const Vector3d force = cf.normal_N + cf.tangential_N;
        if (p.flag[i] == kMobile) {
            V3Map(&b.particle_load[6 * k]) = force;
            V3Map(&b.particle_load[6 * k + 3]) = (-ri * g.normal).cross(cf.tangential_N);
        }
        b.snow_force_N -= force;
        b.snow_torque_Nm += arm.cross(-force);
    }
}

// Adds to the particles [lo, hi) (one thread's block) the forces other
// threads left for them, in thread order, then the board's (DESIGN.md §4:
// a fixed summation order, so a rerun is bit-identical for a thread count).
void collect_forces(DemState& s, int t, std::uint32_t lo, std::uint32_t hi) {
    double* f = s.particles.force_N.data();
    double* tq = s.particles.torque_Nm.data();
    for (int u = 0; u < t; ++u)
        for (const BoundaryForce& r : s.boundary[u]) {
            if (r.j < lo || r.j >= hi) continue;
            for (int d = 0; d < 3; ++d) {
                f[3 * r.j + d] += r.force_N[d];
                tq[3 * r.j + d] += r.torque_Nm[d];
            }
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

// The second half kick of the integrated particles [lo, hi). Returns the
// largest squared speed among them (for the check; NaN counts as infinite).
// A particle that woke at the last update only becomes integrated here.
template <bool kSleepers>
double correct_rows(const DemConfig& cfg, DemState& s, std::uint32_t lo, std::uint32_t hi) {
    Particles& p = s.particles;
    const double h = 0.5 * cfg.dt_s;
    const bool damp = cfg.background_damping_per_s > 0;
    const double decay = damp ? std::exp(-cfg.background_damping_per_s * cfg.dt_s) : 1.0;
    const double* __restrict fp = p.force_N.data();
    const double* __restrict tp = p.torque_Nm.data();
    const double* __restrict f_old = s.force_old_N.data();
    const double* __restrict t_old = s.torque_old_Nm.data();
    const double* __restrict inv_mass = s.inverse_mass_per_kg.data();
    const double* __restrict rad = p.radius_m.data();
    const std::uint8_t* __restrict flag = p.flag.data();
    std::uint8_t* __restrict awake = s.awake.data();
    double* __restrict v = p.velocity_m_s.data();
    double* __restrict w = p.angular_velocity_rad_s.data();
    double worst2 = 0;
    for (std::size_t i = lo; i < hi; ++i) {
        bool integrate = flag[i] == kMobile;
        if constexpr (kSleepers) {
            integrate = integrate && awake[i] == kAwake;
            if (awake[i] == kWaking) awake[i] = kAwake;  // at rest, its forces complete from here on
        }
        const double inv_m = inv_mass[i];
        const double inv_i = inv_m / (0.4 * rad[i] * rad[i]);
        double v2 = 0;
#pragma GCC unroll 3
        for (std::size_t k = 3 * i; k < 3 * i + 3; ++k) {
            double vk = v[k] + h * (fp[k] - f_old[k]) * inv_m;
            double wk = w[k] + h * (tp[k] - t_old[k]) * inv_i;
            if (damp) {
                vk *= decay;
                wk *= decay;
            }
            v[k] = integrate ? vk : v[k];
            w[k] = integrate ? wk : w[k];
            v2 += v[k] * v[k];
        }
        worst2 = std::max(worst2, !integrate ? 0.0 : v2 == v2 ? v2 : std::numeric_limits<double>::infinity());
    }
    return worst2;
}

double correct_particles(const DemConfig& cfg, DemState& s, std::uint32_t lo, std::uint32_t hi) {
    return s.awake.empty() ? correct_rows<false>(cfg, s, lo, hi) : correct_rows<true>(cfg, s, lo, hi);
}

// Forces at t + dt, then the second half kick. Each thread owns a block of
// rows (and their particles): it writes its pairs' forces straight into the
// particle arrays, except those on particles of a later block, which it
// leaves in s.boundary; thread 0 also does the board. After one barrier each
// thread adds what was left for its block and kicks it. No full-size
// per-thread buffers (memory, and a pass over them, saved).
// Returns the largest squared speed of an integrated particle (for the check).
double forces_and_correct(const DemConfig& cfg, DemState& s, bool correct) {
    const int threads = static_cast<int>(s.row_split.size()) - 1;
    s.boundary.resize(threads);
    double worst2 = 0;
#pragma omp parallel num_threads(threads) reduction(max : worst2)
    {
        // one block a thread; a team smaller than asked for takes several
        const int first = omp_get_thread_num(), stride = omp_get_num_threads();
        for (int t = first; t < threads; t += stride) {
            s.boundary[t].clear();
            for_active_rows(s, s.row_split[t], s.row_split[t + 1], [&](std::uint32_t lo, std::uint32_t hi) {
                pair_forces(cfg, s, lo, hi, s.row_split[t + 1], s.particles.force_N.data(),
                            s.particles.torque_Nm.data(), s.boundary[t]);
            });
        }
        if (first == 0 && s.board) board_forces(cfg, s);
#pragma omp barrier
        for (int t = first; t < threads; t += stride) {
            collect_forces(s, t, s.row_split[t], s.row_split[t + 1]);
            if (correct)
                for_active_rows(s, s.row_split[t], s.row_split[t + 1], [&](std::uint32_t lo, std::uint32_t hi) {
                    worst2 = std::max(worst2, correct_particles(cfg, s, lo, hi));
                });
        }
    }
    return worst2;
}

// ---- phase: checks ----------------------------------------------------------

[[noreturn]] void fail(const DemState& s, const std::string& what) {
    std::ostringstream m;
    m << "numerical failure at step " << s.step << ", t = " << s.t_s << " s: " << what;
    throw NumericalFailure(m.str());
}

// A particle faster than the limit (or NaN) stops the run, named; the board likewise.
void check_state(const DemConfig& cfg, const DemState& s, double worst_speed2) {
    const Particles& p = s.particles;
    const double limit2 = cfg.speed_limit_m_s * cfg.speed_limit_m_s;
    if (!(worst_speed2 <= limit2)) {
        for (std::size_t i = 0; i < p.size(); ++i) {
            if (!integrated(s, i)) continue;
            const double v2 = V3CMap(&p.velocity_m_s[3 * i]).squaredNorm();
            if (!(v2 <= limit2)) {
                std::ostringstream m;
                m << "particle " << p.id[i] << " has speed " << std::sqrt(v2) << " m/s (limit "
                  << cfg.speed_limit_m_s << " m/s); the time step " << cfg.dt_s << " s is likely too large";
                fail(s, m.str());
            }
        }
    }
    if (s.board) {
        const auto& b = *s.board;
        const double v = b.state.velocity_m_s.norm();
        if (!(v <= cfg.speed_limit_m_s) || !b.state.attitude.coeffs().allFinite() ||
            !b.state.angular_momentum.allFinite()) {
            std::ostringstream m;
            m << "the board's state is not finite or too fast (speed " << v << " m/s)";
            fail(s, m.str());
        }
    }
}

}  // namespace

void dem_initialize(const DemConfig& cfg, DemState& s) {
    Particles& p = s.particles;
    const std::size_t n = p.size();
    s.awake.clear();
    s.awake_count = static_cast<long>(p.count(kMobile));
    update_neighbors(cfg, s, true, 0.0);
    for (std::size_t i = 0; i < n; ++i)
        for (int d = 0; d < 3; ++d) {
            p.force_N[3 * i + d] = p.flag[i] == kMobile ? p.mass_kg[i] * cfg.gravity_m_s2[d] : 0.0;
            p.torque_Nm[3 * i + d] = 0;
        }
    forces_and_correct(cfg, s, false);
    s.force_old_N.resize(3 * n);
    s.torque_old_Nm.resize(3 * n);
    if (cfg.active_region.enabled) {
        update_active_region(cfg, s);
        set_active_rows(cfg, s);
    }
}

void dem_step(const DemConfig& cfg, DemState& s) {
    const double h = 0.5 * cfg.dt_s;
    // the forces at t become the old ones; predict and drift with them
    s.particles.force_N.swap(s.force_old_N);
    s.particles.torque_Nm.swap(s.torque_old_Nm);
    const double moved_m = predict_particles(cfg, s);
    if (s.board) {
        BoardBody& b = *s.board;
        const Vector3d f = board_total_force(cfg, b), tq = board_total_torque(b, s.t_s);
        kick(b.props, b.state, f, tq, h);
        drift(b.props, b.state, cfg.dt_s);
        b.predicted_dv_m_s = f * (h / b.props.mass_kg);
        b.predicted_dl = tq * h;
    }
    s.t_s += cfg.dt_s;
    ++s.step;
    update_neighbors(cfg, s, false, moved_m);
    // forces at t + dt, then correct with them
    const double worst_speed2 = forces_and_correct(cfg, s, true);
    if (s.board) {
        BoardBody& b = *s.board;
        kick(b.props, b.state, board_total_force(cfg, b), board_total_torque(b, s.t_s), h);
        b.predicted_dv_m_s.setZero();
        b.predicted_dl.setZero();
    }
    check_state(cfg, s, worst_speed2);
    if (cfg.active_region.enabled && s.step % cfg.active_region.update_every == 0) {
        update_active_region(cfg, s);
        set_active_rows(cfg, s);
    }
}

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
