#pragma once
// The coefficients of the velocity-Verlet kick (particle_integrator.h), shared
// by the scalar predict and the vector one (predict_vector.h), which must
// give the same bits.
#include "dem_world.h"

#include <cmath>

namespace snowdem::solver {

struct KickCoefficients {
    double half_dt_s;  ///< dt / 2 (s)
    bool damp;         ///< the settling's background damping is on
    double decay;      ///< exp(-c dt) of that damping, 1 without
};

inline KickCoefficients kick_coefficients(const DemConfig& cfg) {
    const bool damp = cfg.background_damping_per_s > 0;
    return {0.5 * cfg.dt_s, damp, damp ? std::exp(-cfg.background_damping_per_s * cfg.dt_s) : 1.0};
}

}  // namespace snowdem::solver
