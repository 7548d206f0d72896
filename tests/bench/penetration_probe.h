#pragma once
// The penetration test of Mossner et al. (J. Glaciology, measurement of
// mechanical properties of snow for simulation of skiing) on a small flat
// bed: a flat square probe driven at constant speed into the snow, then
// optionally dragged along it (the shear test) or lifted clear (the dent).
// penetration_validation prints and judges its figures; the same run, bed
// and probe go to LAMMPS with Setup::lammps_data (penetration_lammps.h).
#include "solver/scenario.h"
#include "solver/stats/linear_fit.h"

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace snowdem::bench {

struct PenetrationSetup {
    double bed_side_m = 0.4;    ///< square bed (m)
    int layers = 8;
    double probe_width_m = 0.1; ///< 5 diameters (m)
    double depth_m = 0.04;      ///< 2 diameters (m)
    double speed_m_s = 0.1;     ///< (m/s)
    std::uint64_t seed = 1;
    bool withdraw = false;      ///< then lift the probe clear and measure the dent
    double drag_m = 0;          ///< > 0: then drag the probe this far along x at the same speed (the shear test) (m)
    double withdraw_rest_s = 0.05;  ///< (s) after the probe is clear
    /// The bed's settled tangential springs set to zero before the probe
    /// starts: the state a code that cannot read them (LAMMPS) starts from.
    bool fresh_springs = false;
    /// Non-empty: the bed and the probe also written for LAMMPS there
    /// (FILE, FILE.in.probe; tests/bench/penetration_lammps.in runs them).
    std::string lammps_data;
};

struct DepthSample {
    double depth_m, force_N;
};

struct Penetration {
    std::vector<DepthSample> bins;  ///< force averaged over 1 mm of depth
    stats::LineFit fit;             ///< F (N) against V (mm^3)
    double mean_pair_overlap = 0, max_pair_overlap = 0;    ///< / diameter, touching pairs, at full depth
    double mean_probe_overlap = 0, max_probe_overlap = 0;  ///< / diameter, probe contacts, at full depth
    long particles = 0, bonds = 0, broken = 0, probe_contacts = 0;
    double dt_s = 0;
    /// The dent left under the footprint once the probe is withdrawn and the
    /// snow has had withdraw_rest_s: the surface's drop over the depth pushed
    /// (1: kept whole, 0: sprung back or filled). NaN when not withdrawn.
    double dent_kept = std::nan("");
    /// The shear test: the largest resisting force while dragged at depth
    /// (N), and Sf = that / (depth x probe length) (N/mm^2). NaN when not dragged.
    double shear_peak_N = std::nan(""), shear_Sf_N_mm2 = std::nan("");
};

/// Builds the bed of `snow` (flat, u.bed_side_m square, u.layers) and runs the
/// test. Throws NumericalFailure.
Penetration penetrate(const solver::SnowParams& snow, const PenetrationSetup& u);

}  // namespace snowdem::bench
