#pragma once
// How a caller watches a long computation without the solver doing I/O.
#include "particles.h"

#include <Eigen/Geometry>

#include <functional>
#include <string>

namespace snowdem::solver {

class BoardShape;
namespace flex {
struct FlexBody;
}

/// Progress of one phase ("settle bed 1/3", "run R5 bed 1").
struct Progress {
    std::string phase;
    double fraction = 0;             ///< 0..1 of the phase
    double particle_steps_per_s = 0;
    double eta_s = 0;                ///< estimated seconds left in the phase
};

/// Read-only view of the state at a frame time, slope frame (x down the fall
/// line, y across, z normal to the slope).
struct FrameView {
    double t_s = 0;
    const Particles* particles = nullptr;
    Eigen::Vector3d board_position_m = Eigen::Vector3d::Zero();        ///< slope frame (m)
    Eigen::Quaterniond board_attitude = Eigen::Quaterniond::Identity();  ///< body -> slope frame
    const BoardShape* shape = nullptr;
    const flex::FlexBody* flex = nullptr;  ///< a flexible board's beam at t_s (flex/flex_body.h); null: rigid
    double slope_angle_rad = 0;
    double bed_length_m = 0, bed_width_m = 0;
    long bonds = 0, bonds_broken = 0;  ///< the bed's bonds, and those broken since the run began
};

/// Callbacks; every member is optional.
struct Observer {
    /// Called now and then; return false to cancel (the run throws Cancelled).
    std::function<bool(const Progress&)> on_progress;
    /// Simulated seconds between frames; 0 = no frames.
    double frame_interval_s = 0;
    /// Called at t = 0, frame_interval_s, 2 frame_interval_s, ... (frame n at n * interval).
    std::function<void(const FrameView&)> on_frame;
    /// Asked now and then, in the run's own thread: the OpenMP threads the run
    /// may use from there on (0: as it is). A study gives a run the threads of
    /// runs that have ended when none is left to start. Results do not depend
    /// on it (a run's force pass has a fixed count of blocks, kRunForceBlocks).
    std::function<int()> threads;
};

}  // namespace snowdem::solver
