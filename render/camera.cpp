#include "camera.h"

#include <cmath>
#include <numbers>

namespace snowdem::render {

Eigen::Matrix4d look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, const Eigen::Vector3d& up) {
    const Eigen::Vector3d f = (target - eye).normalized();
    const Eigen::Vector3d s = f.cross(up).normalized();
    const Eigen::Vector3d u = s.cross(f);
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m.block<1, 3>(0, 0) = s.transpose();
    m.block<1, 3>(1, 0) = u.transpose();
    m.block<1, 3>(2, 0) = -f.transpose();
    m(0, 3) = -s.dot(eye);
    m(1, 3) = -u.dot(eye);
    m(2, 3) = f.dot(eye);
    return m;
}

Eigen::Matrix4d perspective(double fov_y_rad, double aspect, double near_m, double far_m) {
    const double f = 1.0 / std::tan(fov_y_rad / 2);
    Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
    m(0, 0) = f / aspect;
    m(1, 1) = f;
    m(2, 2) = (far_m + near_m) / (near_m - far_m);
    m(2, 3) = 2 * far_m * near_m / (near_m - far_m);
    m(3, 2) = -1;
    return m;
}

Eigen::Matrix4d orthographic(double left, double right, double bottom, double top, double near_m, double far_m) {
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m(0, 0) = 2 / (right - left);
    m(1, 1) = 2 / (top - bottom);
    m(2, 2) = -2 / (far_m - near_m);
    m(0, 3) = -(right + left) / (right - left);
    m(1, 3) = -(top + bottom) / (top - bottom);
    m(2, 3) = -(far_m + near_m) / (far_m - near_m);
    return m;
}

std::optional<Eigen::Vector2d> Camera::project(const Eigen::Vector3d& p_m) const {
    const Eigen::Vector4d clip = projection.cast<double>() * view.cast<double>() * p_m.homogeneous();
    if (clip.w() <= 0) return std::nullopt;
    const Eigen::Vector3d ndc = clip.head<3>() / clip.w();
    if (ndc.z() < -1 || ndc.z() > 1) return std::nullopt;
    // GL pixel centres are at +0.5; rows counted from the top as in Image.
    return Eigen::Vector2d((ndc.x() + 1) / 2 * width, (1 - ndc.y()) / 2 * height);
}

Eigen::Vector3d board_heading(const solver::FrameView& view) {
    Eigen::Vector3d h = view.board_attitude * Eigen::Vector3d::UnitX();
    h.z() = 0;
    return h.norm() > 1e-9 ? h.normalized() : Eigen::Vector3d::UnitX();
}

Camera chase_camera(const solver::FrameView& view, const ChaseCameraSettings& settings, int width, int height) {
    const Eigen::Vector3d p = view.board_position_m;
    const Eigen::Vector3d h = board_heading(view);
    const Eigen::Vector3d left(-h.y(), h.x(), 0);
    // Surface point below the board; the camera height is taken from there.
    const Eigen::Vector3d ground(p.x(), p.y(), 0);
    Camera c;
    c.eye_m = ground - settings.distance_m * h + settings.side_m * left + Eigen::Vector3d(0, 0, settings.height_m);
    const Eigen::Vector3d target = ground + settings.look_ahead_m * h;
    // Global up in the slope frame: slope -> global is +theta about y, so Z_global = (-sin, 0, cos).
    const Eigen::Vector3d up(-std::sin(view.slope_angle_rad), 0, std::cos(view.slope_angle_rad));
    c.view = look_at(c.eye_m, target, up).cast<float>();
    c.projection = perspective(settings.fov_y_deg * std::numbers::pi / 180, double(width) / height, 0.05, 40.0).cast<float>();
    c.width = width;
    c.height = height;
    return c;
}

Camera top_camera(const solver::FrameView& view, const TopCameraSettings& settings, int width, int height) {
    const double bed_x = view.bed_length_m + 2 * settings.margin_m;
    const double bed_y = view.bed_width_m + 2 * settings.margin_m;
    const double region_w = (settings.region_right - settings.region_left) * width;
    const double region_h = (settings.region_bottom - settings.region_top) * height;
    // metres a pixel: the bed fits the region, pixels stay square
    const double m_px = std::max(bed_x / region_w, bed_y / region_h);
    // The image centre sits this many pixels right of / above the region's centre.
    const double right_px = width / 2.0 - (settings.region_left * width + region_w / 2);
    const double up_px = (settings.region_top * height + region_h / 2) - height / 2.0;
    const Eigen::Vector3d centre(view.bed_length_m / 2 + right_px * m_px, up_px * m_px, 0);
    Camera c;
    c.orthographic = true;
    c.eye_m = centre + Eigen::Vector3d(0, 0, 5.0);
    c.view = look_at(c.eye_m, centre, Eigen::Vector3d::UnitY()).cast<float>();
    const double hw = m_px * width / 2, hh = m_px * height / 2;
    c.projection = orthographic(-hw, hw, -hh, hh, 0.1, 10.0).cast<float>();
    c.width = width;
    c.height = height;
    return c;
}

}  // namespace snowdem::render
