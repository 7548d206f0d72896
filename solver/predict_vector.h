#pragma once
// The predict (and a pending kick) of eight particles at a time with AVX-512
// (particle_integrator.h for the integration itself). The same IEEE
// operations in the same order on each particle as the scalar
// predict_rows() in particle_integrator.cpp, lane by lane, so the same bits:
// the scalar loop stays as the reference and runs the rows left over.
//
// Why: the scalar predict ran about 150 instructions a particle-step, a fifth
// of the 100 k bench's time (perf); eight particles' x, y, z fill three
// vectors of the (n x 3) arrays, so each array is three loads and stores a
// block, and only the per-particle values (1/m, the flags) need shuffles.
#include "dem_world.h"

#include <cstddef>

namespace snowdem::solver {

/// What a vector predict did: rows [lo, end) are done, end - lo a multiple of 8.
struct VectorPredictResult {
    std::size_t end;      ///< first row not done (the caller's scalar loop takes the rest)
    double moved2_m2;     ///< largest squared displacement from the list's reference (with `ref`; else 0)
    double speed2_m2_s2;  ///< largest squared speed after the kick (with `kick`; else 0)
    double speed_m_s;     ///< largest |component| of the velocities after the predict
    double old_force_N;   ///< largest |component| of the forces at t it used
};

/// True where this CPU runs the vector predict (AVX-512 F and DQ, BMI2).
bool vector_predict_available();

/// The predict of rows [lo, hi) in blocks of eight, as predict_rows<sleepers,
/// ref, kick>() does them. Only call where vector_predict_available().
VectorPredictResult predict_rows_vector(const DemConfig& cfg, DemState& s, std::size_t lo, std::size_t hi,
                                        bool sleepers, bool ref, bool kick);

/// The largest |a[k]| over k in [lo, hi), with AVX-512 (a NaN may be
/// skipped: exact otherwise, as max is). Only call where vector_predict_available().
double largest_magnitude_vector(const double* a, std::size_t lo, std::size_t hi);

}  // namespace snowdem::solver
