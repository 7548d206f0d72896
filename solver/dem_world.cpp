#include "dem_world.h"

#include "errors.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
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
void predict_particles(Particles& p, double dt_s) {
    const std::size_t n = p.size();
#pragma omp parallel for schedule(static) if (n >= kParallelMin)
    for (std::size_t i = 0; i < n; ++i) {
        if (p.flag[i] != kMobile) continue;
        const double inv_m = 1.0 / p.mass_kg[i];
        const double inv_i = inv_m / (0.4 * p.radius_m[i] * p.radius_m[i]);
        for (int d = 0; d < 3; ++d) {
            const double a = p.force_N[3 * i + d] * inv_m;
            p.position_m[3 * i + d] += (p.velocity_m_s[3 * i + d] + 0.5 * a * dt_s) * dt_s;
            p.velocity_m_s[3 * i + d] += a * dt_s;
            p.angular_velocity_rad_s[3 * i + d] += p.torque_Nm[3 * i + d] * inv_i * dt_s;
        }
    }
}

void correct_particles(Particles& p, const std::vector<double>& force_old, const std::vector<double>& torque_old,
                       double dt_s, double damping_per_s) {
    const std::size_t n = p.size();
    const double decay = std::exp(-damping_per_s * dt_s);
#pragma omp parallel for schedule(static) if (n >= kParallelMin)
    for (std::size_t i = 0; i < n; ++i) {
        if (p.flag[i] != kMobile) continue;
        const double inv_m = 1.0 / p.mass_kg[i];
        const double inv_i = inv_m / (0.4 * p.radius_m[i] * p.radius_m[i]);
        for (int d = 0; d < 3; ++d) {
            p.velocity_m_s[3 * i + d] += 0.5 * dt_s * (p.force_N[3 * i + d] - force_old[3 * i + d]) * inv_m;
            p.angular_velocity_rad_s[3 * i + d] += 0.5 * dt_s * (p.torque_Nm[3 * i + d] - torque_old[3 * i + d]) * inv_i;
            if (damping_per_s > 0) {
                p.velocity_m_s[3 * i + d] *= decay;
                p.angular_velocity_rad_s[3 * i + d] *= decay;
            }
        }
    }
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

// Particles within reach of the board (body-frame box grown by the skin).
void refresh_board_candidates(const DemConfig& cfg, DemState& s) {
    BoardBody& b = *s.board;
    const Particles& p = s.particles;
    const auto& d = b.shape.design();
    std::vector<std::uint32_t> next;
    const Eigen::Matrix3d rt = b.state.attitude.conjugate().toRotationMatrix();
    for (std::uint32_t i = 0; i < p.size(); ++i) {
        if (p.flag[i] == kLost) continue;
        const Vector3d rel = rt * (V3CMap(&p.position_m[3 * i]) - b.state.position_m);
        const double reach = p.radius_m[i] + cfg.skin_m;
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
}

// Largest displacement of any point of the board since the last list build (m).
double board_displacement(const BoardBody& b) {
    const double angle = b.state.attitude.angularDistance(b.at_list_build.attitude);
    return (b.state.position_m - b.at_list_build.position_m).norm() + angle * b.shape.bounding_radius();
}

void update_neighbors(const DemConfig& cfg, DemState& s, bool force) {
    double moved = max_displacement_since_build(s.particles, s.neighbors);
    if (s.board) moved = std::max(moved, board_displacement(*s.board));
    if (!force && moved < 0.5 * cfg.skin_m) return;
    mark_lost(cfg, s.particles);
    rebuild_neighbor_list(s.particles, cfg.skin_m, s.neighbors);
    split_rows(s, s.particles.size() >= kParallelMin ? omp_get_max_threads() : 1);
    if (s.board) refresh_board_candidates(cfg, s);
}

// ---- phase: forces ----------------------------------------------------------

// Pair forces of rows [begin, end) added into f (n x 3) and tq (n x 3).
void pair_forces(const DemConfig& cfg, DemState& s, std::uint32_t begin, std::uint32_t end, double* f, double* tq) {
    Particles& p = s.particles;
    NeighborList& nl = s.neighbors;
    const ContactParams& law = cfg.particle;
    for (std::uint32_t i = begin; i < end; ++i) {
        const Vector3d xi = V3CMap(&p.position_m[3 * i]);
        const Vector3d vi = V3CMap(&p.velocity_m_s[3 * i]);
        const Vector3d wi = V3CMap(&p.angular_velocity_rad_s[3 * i]);
        const double ri = p.radius_m[i];
        Vector3d fi = Vector3d::Zero(), ti = Vector3d::Zero();
        for (std::uint32_t k = nl.row_start[i]; k < nl.row_start[i + 1]; ++k) {
            const std::uint32_t j = nl.neighbor[k];
            V3Map spring(&nl.spring_m[3 * k]);
            const Vector3d dx = xi - V3CMap(&p.position_m[3 * j]);
            const double rj = p.radius_m[j];
            const double dist2 = dx.squaredNorm();
            const double rsum = ri + rj;
            if (dist2 >= rsum * rsum || p.flag[j] == kLost) {
                spring.setZero();
                continue;
            }
            const double dist = std::sqrt(dist2);
            ContactGeometry g;
            g.normal = dx / dist;
            g.overlap_m = rsum - dist;
            // contact-point velocities: v_i + w_i x (-r_i n) minus v_j + w_j x (r_j n)
            g.relative_velocity = vi - V3CMap(&p.velocity_m_s[3 * j]) -
                                  (ri * wi + rj * V3CMap(&p.angular_velocity_rad_s[3 * j])).cross(g.normal);
            const bool i_fixed = p.flag[i] == kFixed, j_fixed = p.flag[j] == kFixed;
            g.effective_mass_kg = i_fixed   ? p.mass_kg[j]
                                  : j_fixed ? p.mass_kg[i]
                                            : p.mass_kg[i] * p.mass_kg[j] / (p.mass_kg[i] + p.mass_kg[j]);
            Vector3d xi_spring = spring;
            const ContactForce cf = contact_force(g, law, cfg.dt_s, xi_spring);
            spring = xi_spring;
            const Vector3d force = cf.normal_N + cf.tangential_N;
            // torque on each sphere from the tangential force at its contact point
            const Vector3d n_x_ft = g.normal.cross(cf.tangential_N);
            Vector3d tq_i = -ri * n_x_ft, tq_j = -rj * n_x_ft;
            if (law.rolling_friction > 0) {
                const Vector3d w_rel = wi - V3CMap(&p.angular_velocity_rad_s[3 * j]);
                const double w_len = w_rel.norm();
                if (w_len > 0) {
                    const Vector3d roll = law.rolling_friction * (ri * rj / rsum) * cf.normal_N.norm() / w_len * w_rel;
                    tq_i -= roll;
                    tq_j += roll;
                }
            }
            fi += force;
            ti += tq_i;
            V3Map(&f[3 * j]) -= force;
            V3Map(&tq[3 * j]) += tq_j;
        }
        V3Map(&f[3 * i]) += fi;
        V3Map(&tq[3 * i]) += ti;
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

void compute_forces(const DemConfig& cfg, DemState& s) {
    Particles& p = s.particles;
    const std::size_t n = p.size();
    const int threads = static_cast<int>(s.row_split.size()) - 1;
    if (static_cast<int>(s.scratch.size()) != threads - 1) s.scratch.assign(threads - 1, {});
    // gravity on mobile particles; the rest start at zero
#pragma omp parallel num_threads(threads)
    {
        const int t = omp_get_thread_num();
#pragma omp for schedule(static)
        for (std::size_t i = 0; i < n; ++i)
            for (int d = 0; d < 3; ++d) {
                p.force_N[3 * i + d] = p.flag[i] == kMobile ? p.mass_kg[i] * cfg.gravity_m_s2[d] : 0.0;
                p.torque_Nm[3 * i + d] = 0;
            }
        // each thread its block of rows; thread 0 into the particle arrays, the
        // others into their own scratch, summed below in thread order (deterministic)
        double* f = p.force_N.data();
        double* tq = p.torque_Nm.data();
        if (t > 0) {
            auto& buf = s.scratch[t - 1];
            buf.assign(6 * n, 0.0);
            f = buf.data();
            tq = buf.data() + 3 * n;
        }
#pragma omp barrier
        pair_forces(cfg, s, s.row_split[t], s.row_split[t + 1], f, tq);
#pragma omp barrier
        if (threads > 1) {
#pragma omp for schedule(static)
            for (std::size_t k = 0; k < 3 * n; ++k)
                for (int u = 0; u + 1 < threads; ++u) {
                    p.force_N[k] += s.scratch[u][k];
                    p.torque_Nm[k] += s.scratch[u][3 * n + k];
                }
        }
    }
    if (s.board) board_forces(cfg, s);
}

// ---- phase: checks ----------------------------------------------------------

[[noreturn]] void fail(const DemState& s, const std::string& what) {
    std::ostringstream m;
    m << "numerical failure at step " << s.step << ", t = " << s.t_s << " s: " << what;
    throw NumericalFailure(m.str());
}

void check_state(const DemConfig& cfg, const DemState& s, bool scan_particles) {
    const Particles& p = s.particles;
    const double limit2 = cfg.speed_limit_m_s * cfg.speed_limit_m_s;
    const std::size_t n = scan_particles ? p.size() : 0;
    double worst = 0;
#pragma omp parallel for reduction(max : worst) schedule(static) if (n >= kParallelMin)
    for (std::size_t i = 0; i < n; ++i) {
        if (p.flag[i] != kMobile) continue;
        const double v2 = V3CMap(&p.velocity_m_s[3 * i]).squaredNorm();
        if (!(v2 <= limit2)) worst = std::max(worst, std::isnan(v2) ? 1e300 : v2);
    }
    if (worst > 0) {
        for (std::size_t i = 0; i < n; ++i) {
            if (p.flag[i] != kMobile) continue;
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
    update_neighbors(cfg, s, true);
    compute_forces(cfg, s);
}

void dem_step(const DemConfig& cfg, DemState& s) {
    const double h = 0.5 * cfg.dt_s;
    // predict and drift with the forces at t
    predict_particles(s.particles, cfg.dt_s);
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
    update_neighbors(cfg, s, false);
    s.particles.force_N.swap(s.force_old_N);
    s.particles.torque_Nm.swap(s.torque_old_Nm);
    s.particles.force_N.resize(s.force_old_N.size());
    s.particles.torque_Nm.resize(s.torque_old_Nm.size());
    compute_forces(cfg, s);
    // correct with the forces at t + dt
    correct_particles(s.particles, s.force_old_N, s.torque_old_Nm, cfg.dt_s, cfg.background_damping_per_s);
    if (s.board) {
        BoardBody& b = *s.board;
        kick(b.props, b.state, board_total_force(cfg, b), board_total_torque(b, s.t_s), h);
        b.predicted_dv_m_s.setZero();
        b.predicted_dl.setZero();
    }
    // particles every 32 steps (a full pass), the board every step
    check_state(cfg, s, s.step % 32 == 0);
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
