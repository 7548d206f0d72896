#pragma once
// Cameras of a frame, in the slope frame (x down the fall line, y across,
// z normal to the slope): a chase camera behind and above the board, and a
// fixed orthographic view from above the whole bed.
#include "solver/observer.h"

#include <Eigen/Core>

#include <optional>

namespace snowdem::render {

/// The chase camera sits behind the board (against its heading, projected on
/// the slope) and above it, and looks at a point ahead of the board.
struct ChaseCameraSettings {
    double distance_m = 2.4;    ///< behind the board centre, along the heading (m)
    double height_m = 1.5;      ///< above the slope (m)
    double side_m = -0.35;      ///< toward +y (left of the heading) (m); < 0 sits outside the paper's +Y turn
    double look_ahead_m = 0.25; ///< the camera aims this far ahead of the board (m)
    double fov_y_deg = 50.0;    ///< vertical field of view (deg); the groove shows ~1.3 m behind the centre
};

/// The top view shows the whole bed, x to the right, y up in the image,
/// fitted into a region of the image (fractions of its width and height, top
/// = 0) that leaves the panels (top left) and the legend (right) free.
struct TopCameraSettings {
    double margin_m = 0.10;  ///< around the bed (m)
    double region_left = 0.01, region_right = 0.75;
    double region_top = 0.32, region_bottom = 0.99;
};

struct Camera {
    Eigen::Matrix4f view = Eigen::Matrix4f::Identity();        ///< slope frame -> eye
    Eigen::Matrix4f projection = Eigen::Matrix4f::Identity();  ///< eye -> clip
    Eigen::Vector3d eye_m = Eigen::Vector3d::Zero();           ///< slope frame (m)
    bool orthographic = false;
    int width = 0, height = 0;  ///< viewport (px)

    /// Pixel (column, row from the top) where slope-frame point p lands, or
    /// nothing when it is behind the camera or outside the near/far range.
    std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& p_m) const;
};

/// The board's heading: its x axis projected on the slope plane, unit, slope frame.
Eigen::Vector3d board_heading(const solver::FrameView& view);

Camera chase_camera(const solver::FrameView& view, const ChaseCameraSettings& settings, int width, int height);
Camera top_camera(const solver::FrameView& view, const TopCameraSettings& settings, int width, int height);

/// Right-handed look-at (OpenGL convention: the eye looks down its -z).
Eigen::Matrix4d look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, const Eigen::Vector3d& up);
Eigen::Matrix4d perspective(double fov_y_rad, double aspect, double near_m, double far_m);
Eigen::Matrix4d orthographic(double left, double right, double bottom, double top, double near_m, double far_m);

}  // namespace snowdem::render
