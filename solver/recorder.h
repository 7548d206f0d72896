#pragma once
// Turns the simulation-frame state into the recorded outputs (DESIGN.md §6):
// samples in the global frame, 0.1 s averages, and the run's summary.
#include "dem_world.h"
#include "run_record.h"
#include "scenario.h"

#include <Eigen/Geometry>

#include <vector>

namespace snowdem::solver {

/// Rotation from the slope frame to the global frame: +theta about y.
Eigen::Quaterniond slope_to_global(double slope_angle_rad);

/// One sample of the board's state, in the global frame.
Sample make_sample(const BoardBody& board, double t_s, double slope_angle_rad);

/// Averages over bins [k w, (k + 1) w).
std::vector<AverageBin> bin_averages(const std::vector<Sample>& samples, double window_s);

/// Least-squares circle (Kasa) through points (x, y); returns its radius (m),
/// infinity for a straight or degenerate path.
double fit_circle_radius(const std::vector<Eigen::Vector2d>& points);

/// Summary metrics from the samples (wall time and counts filled by the caller).
RunSummary summarize(const std::vector<Sample>& samples, const std::vector<AverageBin>& averages,
                     const RunParams& run, double slope_angle_rad, double surface_height_m, double thickness_m);

}  // namespace snowdem::solver
