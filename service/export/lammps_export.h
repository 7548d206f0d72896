#pragma once
// The bench bed as a LAMMPS data file plus the matching pair coefficients,
// for tests/bench/lammps_compare.sh (and the penetration test's bed,
// tests/bench/penetration_lammps.h).
#include "solver/dem_world.h"
#include "solver/snow_bed.h"

#include <string>

namespace snowdem::service {

/// Writes FILE, the bed as a LAMMPS data file (atom_style sphere: id type
/// diameter density x y z; type 1 loose, type 2 fixed base).
void write_lammps_data(const solver::SnowBed& bed, const std::string& path);

/// Writes FILE (atom_style sphere: id type diameter density x y z; type 1
/// loose, type 2 fixed base) and FILE.in.settings with the gran/hooke/history
/// coefficients, timestep, skin and gravity that match `cfg`.
void write_lammps_bed(const solver::SnowBed& bed, const solver::DemConfig& cfg, const std::string& path);

}  // namespace snowdem::service
