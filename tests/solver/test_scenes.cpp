#include "test_scenes.h"

#include "solver/time_step.h"

namespace snowdem::test {

solver::SnowParams snow(double restitution, double friction) {
    solver::SnowParams s;
    s.diameter_spread = 0;
    s.restitution = restitution;
    s.friction_particle = friction;
    return s;
}

solver::DemConfig config(const solver::SnowParams& s, double dt_fraction) {
    solver::DemConfig cfg;
    cfg.particle = solver::particle_contact_params(s);
    cfg.board = solver::board_contact_params(s);
    cfg.gravity_m_s2.setZero();
    cfg.dt_s = solver::shortest_contact_time(s) / dt_fraction;
    cfg.skin_m = 0.002;
    cfg.lost_below_z_m = -1e9;
    return cfg;
}

long pairs_with_spring(const solver::NeighborList& list) {
    long count = 0;
    for (std::size_t k = 0; k < list.pairs(); ++k) count += list.spring_m[3 * k] != 0;
    return count;
}

void add_sphere(solver::Particles& p, const solver::SnowParams& s, Eigen::Vector3d x, Eigen::Vector3d v,
                double radius_m, solver::ParticleFlag flag) {
    p.add(x.x(), x.y(), x.z(), radius_m, solver::sphere_mass(s, 2 * radius_m), flag);
    const std::size_t k = p.size() - 1;
    for (int d = 0; d < 3; ++d) p.velocity_m_s[3 * k + d] = v[d];
}

Eigen::Vector3d position(const solver::Particles& p, std::size_t i) { return Eigen::Map<const Eigen::Vector3d>(&p.position_m[3 * i]); }
Eigen::Vector3d velocity(const solver::Particles& p, std::size_t i) { return Eigen::Map<const Eigen::Vector3d>(&p.velocity_m_s[3 * i]); }
Eigen::Vector3d spin(const solver::Particles& p, std::size_t i) {
    return Eigen::Map<const Eigen::Vector3d>(&p.angular_velocity_rad_s[3 * i]);
}

}  // namespace snowdem::test
