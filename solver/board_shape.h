#pragma once
// The board's shape as a signed distance function of a body-frame point
// (docs/model.md, the board): planform = waist region bounded by two sidecut arcs through
// the contact points, plus round nose and tail discs; the base rises (kick)
// beyond the contact points; thickness t.
#include "scenario.h"

#include <Eigen/Core>

namespace snowdem::solver {

/// Closest-surface query result, body frame.
struct SurfaceQuery {
    double distance_m;        ///< signed: > 0 outside the board (m)
    Eigen::Vector3d normal;   ///< unit outward normal at the closest point
    Eigen::Vector3d closest;  ///< closest surface point (m)
};

/// Precomputed planform of one design. Body frame: x to the nose, y left, z up
/// (normal to the base); origin at the board centre, mid-thickness.
class BoardShape {
public:
    explicit BoardShape(const BoardDesign& design);

    /// Half width of the planform at body x (m); 0 beyond the tips.
    double half_width(double x_m) const;
    /// Height of the base (lower surface) above -t/2 at body x: the kick (m).
    double kick(double x_m) const;
    /// Sidecut depth d = R - sqrt(R^2 - (L_e/2)^2) (m); 0 when straight.
    double sidecut_depth() const { return sidecut_depth_m_; }
    /// Waist width w - 2d (m).
    double waist_width() const { return design_.width_m - 2.0 * sidecut_depth_m_; }
    /// Radius of a sphere about the origin that holds the whole board (m).
    double bounding_radius() const { return bounding_radius_m_; }
    /// Signed distance and normal from the board's surface to body point p.
    SurfaceQuery query(const Eigen::Vector3d& p_body) const;
    /// Signed distance in the planform plane (2D), > 0 outside (m), with outward normal.
    double planform_distance(double x, double y, Eigen::Vector2d& normal) const;
    const BoardDesign& design() const { return design_; }

private:
    BoardDesign design_;
    double half_edge_m_;        ///< L_e / 2 (m)
    double nose_radius_m_;      ///< radius of the rounded nose and tail discs (m)
    double sidecut_depth_m_;    ///< d (m)
    double arc_centre_y_m_;     ///< |y| of the sidecut circle centres (m)
    double bounding_radius_m_;  ///< (m)
};

}  // namespace snowdem::solver
