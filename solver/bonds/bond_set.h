#pragma once
// The bonds of a bed (bond_law.h): formed once between spheres that touch in
// the settled bed, stepped as one phase of the DEM step, their loads summed
// per particle in bond order (so a rerun gives the same bits).
#include "bond_law.h"

#include "../particles.h"
#include "../scenario.h"

#include <vector>

namespace snowdem::solver {

/// The bonds of a world and their loads from the last step.
struct BondSet {
    std::vector<BondState> bonds;  ///< sorted by (i, j); broken ones stay, flagged
    std::vector<double> load;      ///< (n x 6) force (N) and torque (N m) on each particle from the bonds
    long broke_count = 0;          ///< bonds broken since the set was made

    bool empty() const { return bonds.empty(); }
};

/// The bond material of a snow (SnowParams' bond_* fields); radius_ratio 0: unbonded.
BondParams bond_params(const SnowParams& snow);

/// Whether a snow forms bonds when its bed settles.
inline bool bonded(const SnowParams& snow) { return snow.bond_radius_ratio > 0; }

/// A bond, unstressed, between every pair whose surfaces are closer than
/// gap_m (touching pairs included) that may interact (neither lost, not both
/// fixed), sorted by (i, j).
std::vector<BondState> form_bonds(const Particles& particles, double gap_m);

/// Intact bonds of a list.
long intact_count(const std::vector<BondState>& bonds);

/// The bond phase: each intact bond stepped (bond_force()) on the particles'
/// current positions and velocities, its loads summed into set.load; bonds
/// with a lost particle break. `inverse_mass_per_kg` (n): 1/m, 0 for fixed.
/// `awake` (n, DemState::awake; empty: all awake): a bond between two
/// sleepers is skipped, its springs kept, as a contact between two is (at
/// rest it would not change, and a sleeper's load is not used: it wakes
/// with fresh ones).
void bond_loads(const BondParams& p, double dt_s, const Particles& particles,
                const std::vector<double>& inverse_mass_per_kg, const std::vector<std::uint8_t>& awake,
                BondSet& set);

}  // namespace snowdem::solver
