#pragma once
// Turns the simulation-frame state into the recorded outputs (docs/model.md):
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

/// One point of the board's path in the slope plane (x down the fall line).
struct PathPoint {
    Eigen::Vector2d position_m;
    Eigen::Vector2d velocity_m_s;
};

/// Mean curvature of a path (1/m): the least-squares slope of the velocity's
/// heading against arc length, + when the heading turns toward +y. Robust to
/// wiggles and to S-shaped paths, where a circle fit through the positions
/// is ill-conditioned; 0 for fewer than three points.
double mean_path_curvature(const std::vector<PathPoint>& path);

/// Signed turn radius 1/curvature (m, + toward +y); infinity when the path
/// is straight (|curvature| < 1e-3 1/m, a radius above 1 km).
double turn_radius_from_curvature(double curvature_1_m);

/// Summary metrics from the samples (wall time and counts filled by the caller).
RunSummary summarize(const std::vector<Sample>& samples, const std::vector<AverageBin>& averages,
                     const RunParams& run, double slope_angle_rad, double surface_height_m, double thickness_m);

}  // namespace snowdem::solver
