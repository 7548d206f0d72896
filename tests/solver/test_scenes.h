#pragma once
// Small hand-built scenes shared by the solver tests.
#include "solver/dem_world.h"
#include "solver/scenario.h"

namespace snowdem::test {

/// Snow parameters with restitution e and friction mu; 20 mm spheres, no spread.
solver::SnowParams snow(double restitution = 0.3, double friction = 0.3);

/// A DEM world without gravity or board, dt = t_c / dt_fraction.
solver::DemConfig config(const solver::SnowParams& snow, double dt_fraction = 20.0);

/// Adds a sphere of diameter d (kg from the density) with velocity v.
void add_sphere(solver::Particles& p, const solver::SnowParams& snow, Eigen::Vector3d x, Eigen::Vector3d v,
                double radius_m, solver::ParticleFlag flag = solver::kMobile);

/// Listed pairs with a spring (after a force pass: the touching ones).
long pairs_with_spring(const solver::NeighborList& list);

Eigen::Vector3d position(const solver::Particles& p, std::size_t i);
Eigen::Vector3d velocity(const solver::Particles& p, std::size_t i);
Eigen::Vector3d spin(const solver::Particles& p, std::size_t i);

}  // namespace snowdem::test
