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

/// Adds the board's last force pass to a pressure profile's sums (bins set
/// up at the first); finish_profile() divides by the samples added.
void add_to_profile(const BoardBody& board, PressureProfile& profile);
void finish_profile(PressureProfile& profile);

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

/// Turn radius of a steady turn (m, + toward +y): 1 / mean curvature where
/// the curvature is steady over the path (a quadratic fit of heading against
/// arc length changes its slope by at most kSteadyCurvatureChange of the
/// mean from end to end); infinity for a straight path; nan (absent) for an
/// unsteady one or fewer than kSteadyMinPoints points: a radius is then no
/// property of the path.
double steady_turn_radius(const std::vector<PathPoint>& path);
inline constexpr double kSteadyCurvatureChange = 0.5;
inline constexpr std::size_t kSteadyMinPoints = 20;

/// Summary metrics from the samples (wall time and counts filled by the caller).
RunSummary summarize(const std::vector<Sample>& samples, const std::vector<AverageBin>& averages,
                     const RunParams& run, double slope_angle_rad, double surface_height_m, double thickness_m);

}  // namespace snowdem::solver
