#pragma once
// The penetration test's bed and probe for LAMMPS (tests/bench/penetration_lammps.in,
// run by penetration_lammps.py): the same spheres, contact law, step, gravity
// and probe path as penetration_probe.cpp's run.
#include "solver/dem_world.h"
#include "solver/snow_bed.h"

#include <Eigen/Core>

#include <string>

namespace snowdem::bench {

/// The probe's path: a flat box driven down at constant speed.
struct LammpsProbe {
    Eigen::Vector3d centre_m;    ///< at t = 0, x and y of the path (m)
    double start_z_m;            ///< centre height at t = 0 (m)
    double touch_z_m;            ///< centre height at depth 0, the first contact (m)
    double width_m;              ///< along y (m)
    double thickness_m;          ///< (m)
    double footprint_m2;         ///< snowdem's planform area; the box's length along x keeps it (m^2)
    double speed_m_s;            ///< downwards (m/s)
    long steps;                  ///< steps the test runs
};

/// The restitution-like coefficient e that LAMMPS's Tsuji damping maps to
/// alpha = 2 zeta, so its eta_n = alpha sqrt(m* k_n) is snowdem's
/// 2 zeta sqrt(m* k_n) for every pair (the inverse of LAMMPS's polynomial
/// alpha(e) = 1.2728 - 4.2783 e + ... + 4.8218 e^6, by bisection on [0, 1]).
double tsuji_coefficient_for(double damping_ratio);

/// Writes FILE (service::write_lammps_data) and FILE.in.probe: pair granular
/// and fix wall/gran/region coefficients, timestep, skin, gravity, the probe's
/// box and path as LAMMPS variables.
void write_lammps_penetration(const solver::SnowBed& bed, const solver::DemConfig& cfg, const LammpsProbe& probe,
                              const std::string& path);

}  // namespace snowdem::bench
