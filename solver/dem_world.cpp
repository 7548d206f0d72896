#include "dem_world.h"

#include "active_region.h"
#include "errors.h"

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

// Below this many particles a step runs on one thread: the barriers of a
// parallel region cost more than they save.
constexpr std::size_t kParallelMin = 4096;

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
// starts the new force arrays at gravity (mobile) or zero. Returns the
// largest displacement of a mobile particle since the neighbour list's build (m).
double predict_particles(const DemConfig& cfg, DemState& s) {
    Particles& p = s.particles;
    const std::size_t n = p.size();
    const double dt = cfg.dt_s;
    const double g[3] = {cfg.gravity_m_s2.x(), cfg.gravity_m_s2.y(), cfg.gravity_m_s2.z()};
    const double* f_old = s.force_old_N.data();
    const double* t_old = s.torque_old_Nm.data();
    const double* ref = s.neighbors.reference_position_m.data();
    const bool have_ref = s.neighbors.reference_position_m.size() == 3 * n;
    double* x = p.position_m.data();
    double* v = p.velocity_m_s.data();
    double* w = p.angular_velocity_rad_s.data();
    double* f = p.force_N.data();
    double* tq = p.torque_Nm.data();
    double moved2 = have_ref ? 0.0 : std::numeric_limits<double>::infinity();
#pragma omp parallel for reduction(max : moved2) schedule(static) if (n >= kParallelMin)
    for (std::size_t i = 0; i < n; ++i) {
        const bool mobile = p.flag[i] == kMobile;
        if (integrated(s, i)) {
            const double inv_m = s.inverse_mass_per_kg[i];
            const double inv_i = inv_m / (0.4 * p.radius_m[i] * p.radius_m[i]);
            double d2 = 0;
            for (int d = 0; d < 3; ++d) {
                const std::size_t k = 3 * i + d;
                const double a = f_old[k] * inv_m;
                x[k] += (v[k] + 0.5 * a * dt) * dt;
                v[k] += a * dt;
                w[k] += t_old[k] * inv_i * dt;
                if (have_ref) d2 += (x[k] - ref[k]) * (x[k] - ref[k]);
            }
            moved2 = std::max(moved2, d2);
        }
        for (int d = 0; d < 3; ++d) {
            f[3 * i + d] = mobile ? p.mass_kg[i] * g[d] : 0.0;
            tq[3 * i + d] = 0;
        }
    }
    return std::sqrt(moved2);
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

// Splits rows into contiguous per-thread blocks with about equal pair counts.
void split_rows(DemState& s, int threads) {
    const auto& rs = s.neighbors.row_start;
    const std::size_t n = s.particles.size();
    s.row_split.assign(threads + 1, static_cast<std::uint32_t>(n));
    s.row_split[0] = 0;
    const double total = rs[n];
    std::size_t i = 0;
    for (int t = 1; t < threads; ++t) {
        const double target = total * t / threads;
        while (i < n && rs[i] < target) ++i;
        s.row_split[t] = static_cast<std::uint32_t>(i);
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
        rebuild_neighbor_list(s.particles, cfg.skin_m, s.neighbors);
        split_rows(s, s.particles.size() >= kParallelMin ? omp_get_max_threads() : 1);
        set_inverse_masses(s);
    }
    if (!s.board) return;
    const BoardBody& b = *s.board;
    if (rebuild || board_displacement(b) + moved_m + b.particles_moved_at_build_m >= 2 * cfg.skin_m)
        refresh_board_candidates(cfg, s, rebuild ? 0.0 : moved_m);
}

// ---- phase: forces ----------------------------------------------------------

// Pair forces of rows [begin, end) added into f (n x 3) and tq (n x 3):
// the contact law of contact_force_fast() on plain doubles. Pairs of two
// sleeping particles are skipped and keep their springs (nothing moved).
void pair_forces(const DemConfig& cfg, DemState& s, std::uint32_t begin, std::uint32_t end, double* f, double* tq) {
    const Particles& p = s.particles;
    NeighborList& nl = s.neighbors;
    const ContactParams& law = cfg.particle;
    const double dt = cfg.dt_s;
    const double* x = p.position_m.data();
    const double* v = p.velocity_m_s.data();
    const double* w = p.angular_velocity_rad_s.data();
    const double* rad = p.radius_m.data();
    const double* inv_m = s.inverse_mass_per_kg.data();
    const std::uint8_t* flag = p.flag.data();
    const std::uint8_t* awake = s.awake.empty() ? nullptr : s.awake.data();
    const std::uint32_t* row = nl.row_start.data();
    const std::uint32_t* nb = nl.neighbor.data();
    double* spring_all = nl.spring_m.data();
    const bool rolling = law.rolling_friction > 0;
    for (std::uint32_t i = begin; i < end; ++i) {
        if (flag[i] == kLost) continue;
        const bool check_awake = awake && !awake[i];
        const double xi0 = x[3 * i], xi1 = x[3 * i + 1], xi2 = x[3 * i + 2];
        const double vi0 = v[3 * i], vi1 = v[3 * i + 1], vi2 = v[3 * i + 2];
        const double wi0 = w[3 * i], wi1 = w[3 * i + 1], wi2 = w[3 * i + 2];
        const double ri = rad[i], inv_mi = inv_m[i];
        double fi0 = 0, fi1 = 0, fi2 = 0, ti0 = 0, ti1 = 0, ti2 = 0;
        for (std::uint32_t k = row[i]; k < row[i + 1]; ++k) {
            const std::uint32_t j = nb[k];
            if (check_awake && !awake[j]) continue;
            double* spring = spring_all + 3 * k;
            const double dx0 = xi0 - x[3 * j], dx1 = xi1 - x[3 * j + 1], dx2 = xi2 - x[3 * j + 2];
            const double rj = rad[j];
            const double dist2 = dx0 * dx0 + dx1 * dx1 + dx2 * dx2;
            const double rsum = ri + rj;
            if (dist2 >= rsum * rsum || flag[j] == kLost) {
                spring[0] = spring[1] = spring[2] = 0;
                continue;
            }
            const double dist = std::sqrt(dist2);
            const double inv_dist = 1.0 / dist;
            const double n[3] = {dx0 * inv_dist, dx1 * inv_dist, dx2 * inv_dist};
            // contact-point velocities: v_i + w_i x (-r_i n) minus v_j + w_j x (r_j n)
            const double s0 = ri * wi0 + rj * w[3 * j], s1 = ri * wi1 + rj * w[3 * j + 1],
                         s2 = ri * wi2 + rj * w[3 * j + 2];
            const double vr[3] = {vi0 - v[3 * j] - (s1 * n[2] - s2 * n[1]),
                                  vi1 - v[3 * j + 1] - (s2 * n[0] - s0 * n[2]),
                                  vi2 - v[3 * j + 2] - (s0 * n[1] - s1 * n[0])};
            // m* = m_i m_j / (m_i + m_j) = 1 / (w_i + w_j), with w = 0 for a fixed sphere
            const double sqrt_m = 1.0 / std::sqrt(inv_mi + inv_m[j]);
            double ft[3];
            const double fn = contact_force_fast(n, rsum - dist, vr, sqrt_m, law, dt, spring, ft);
            const double f0 = fn * n[0] + ft[0], f1 = fn * n[1] + ft[1], f2 = fn * n[2] + ft[2];
            // torque on each sphere from the tangential force at its contact point: -r (n x F_t)
            const double c0 = n[1] * ft[2] - n[2] * ft[1], c1 = n[2] * ft[0] - n[0] * ft[2],
                         c2 = n[0] * ft[1] - n[1] * ft[0];
            double tqi0 = -ri * c0, tqi1 = -ri * c1, tqi2 = -ri * c2;
            double tqj0 = -rj * c0, tqj1 = -rj * c1, tqj2 = -rj * c2;
            if (rolling) {
                const double r0 = wi0 - w[3 * j], r1 = wi1 - w[3 * j + 1], r2 = wi2 - w[3 * j + 2];
                const double w_len = std::sqrt(r0 * r0 + r1 * r1 + r2 * r2);
                if (w_len > 0) {
                    const double c = law.rolling_friction * (ri * rj / rsum) * fn / w_len;
                    tqi0 -= c * r0, tqi1 -= c * r1, tqi2 -= c * r2;
                    tqj0 += c * r0, tqj1 += c * r1, tqj2 += c * r2;
                }
            }
            fi0 += f0, fi1 += f1, fi2 += f2;
            ti0 += tqi0, ti1 += tqi1, ti2 += tqi2;
            f[3 * j] -= f0, f[3 * j + 1] -= f1, f[3 * j + 2] -= f2;
            tq[3 * j] += tqj0, tq[3 * j + 1] += tqj1, tq[3 * j + 2] += tqj2;
        }
        f[3 * i] += fi0, f[3 * i + 1] += fi1, f[3 * i + 2] += fi2;
        tq[3 * i] += ti0, tq[3 * i + 1] += ti1, tq[3 * i + 2] += ti2;
    }
}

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
            V3Map(&p.force_N[3 * i]) += force;
            V3Map(&p.torque_Nm[3 * i]) += (-ri * g.normal).cross(cf.tangential_N);
        }
        b.snow_force_N -= force;
        b.snow_torque_Nm += arm.cross(-force);
    }
}

// Thread t's force target: thread 0 writes the particle arrays, the others
// their own scratch (n x 6), kept at zero between steps.
void thread_targets(DemState& s, int t, double*& f, double*& tq) {
    f = s.particles.force_N.data();
    tq = s.particles.torque_Nm.data();
    if (t > 0) {
        f = s.scratch[t - 1].data();
        tq = f + 3 * s.particles.size();
    }
}

void ensure_scratch(DemState& s, int threads) {
    const std::size_t n = s.particles.size();
    if (static_cast<int>(s.scratch.size()) != threads - 1) s.scratch.assign(threads - 1, {});
    for (auto& buf : s.scratch)
        if (buf.size() != 6 * n) buf.assign(6 * n, 0.0);
}

// Forces at t + dt (pairs, then the board on thread 0), summed in thread
// order (deterministic for a thread count), then the second half kick.
// Returns the largest squared speed of an integrated particle (for the check).
double forces_and_correct(const DemConfig& cfg, DemState& s, bool correct) {
    Particles& p = s.particles;
    const std::size_t n = p.size();
    const int threads = static_cast<int>(s.row_split.size()) - 1;
    ensure_scratch(s, threads);
    const double h = 0.5 * cfg.dt_s;
    const double decay = std::exp(-cfg.background_damping_per_s * cfg.dt_s);
    const bool damp = cfg.background_damping_per_s > 0;
    double worst2 = 0;
#pragma omp parallel num_threads(threads) reduction(max : worst2)
    {
        const int t = omp_get_thread_num();
        double *f, *tq;
        thread_targets(s, t, f, tq);
        pair_forces(cfg, s, s.row_split[t], s.row_split[t + 1], f, tq);
        if (t == 0 && s.board) board_forces(cfg, s);
#pragma omp barrier
        double* fp = p.force_N.data();
        double* tp = p.torque_Nm.data();
        double* v = p.velocity_m_s.data();
        double* w = p.angular_velocity_rad_s.data();
        const double* f_old = s.force_old_N.data();
        const double* t_old = s.torque_old_Nm.data();
#pragma omp for schedule(static)
        for (std::size_t i = 0; i < n; ++i) {
            for (int u = 0; u + 1 < threads; ++u) {
                double* buf = s.scratch[u].data();
                for (int d = 0; d < 3; ++d) {
                    fp[3 * i + d] += buf[3 * i + d];
                    tp[3 * i + d] += buf[3 * n + 3 * i + d];
                    buf[3 * i + d] = buf[3 * n + 3 * i + d] = 0;
                }
            }
            if (!correct) continue;
            if (!s.awake.empty() && s.awake[i] == kWaking) {
                s.awake[i] = kAwake;  // at rest, its forces complete from here on
                continue;
            }
            if (!integrated(s, i)) continue;
            const double inv_m = s.inverse_mass_per_kg[i];
            const double inv_i = inv_m / (0.4 * p.radius_m[i] * p.radius_m[i]);
            double v2 = 0;
            for (int d = 0; d < 3; ++d) {
                const std::size_t k = 3 * i + d;
                v[k] += h * (fp[k] - f_old[k]) * inv_m;
                w[k] += h * (tp[k] - t_old[k]) * inv_i;
                if (damp) {
                    v[k] *= decay;
                    w[k] *= decay;
                }
                v2 += v[k] * v[k];
            }
            // NaN counts as the worst
            worst2 = std::max(worst2, v2 == v2 ? v2 : std::numeric_limits<double>::infinity());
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
    if (cfg.active_region.enabled) update_active_region(cfg, s);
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
    if (cfg.active_region.enabled && s.step % cfg.active_region.update_every == 0) update_active_region(cfg, s);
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
