#pragma once
// The board's body-frame box (its length and width, its thickness and kick)
// grown by a reach: which particles are near the board. Used for the board's
// contact candidates and for the active region's snow kept awake around it.
#include "board_shape.h"
#include "rigid_body.h"

#include <Eigen/Geometry>

#include <cmath>

namespace snowdem::solver {

/// Tests points against the box in two stages: first the box's axis-aligned
/// bounds in the simulation frame for the largest reach (three compares, which
/// reject most of a bed), then the exact test in the body frame. The bounds
/// hold the box with room to spare, so the points found are those of the
/// exact test alone, bit for bit.
class BoardBox {
public:
    /// max_reach_m: the largest reach contains() will be asked for (m).
    BoardBox(const BoardShape& shape, const RigidBodyState& state, double max_reach_m)
        : to_body_(state.attitude.conjugate().toRotationMatrix()), centre_m_(state.position_m),
          length_m_(shape.design().length_m), width_m_(shape.design().width_m),
          thickness_m_(shape.design().thickness_m), kick_height_m_(shape.design().kick_height_m) {
        // the grown box: centre (0, 0, kick/2) in the body frame, half sizes h
        const Eigen::Vector3d h(length_m_ / 2 + max_reach_m, width_m_ / 2 + max_reach_m,
                                thickness_m_ / 2 + kick_height_m_ / 2 + max_reach_m);
        const Eigen::Matrix3d to_sim = to_body_.transpose();
        bound_centre_m_ = centre_m_ + to_sim.col(2) * (kick_height_m_ / 2);
        // 1 um of room: far beyond the rounding of either test (~1e-16 m)
        bound_half_m_ = to_sim.cwiseAbs() * h + Eigen::Vector3d::Constant(1e-6);
    }

    /// Whether point x (3 doubles, simulation frame, m) is in the box grown by
    /// reach_m <= max_reach_m.
    bool contains(const double* x, double reach_m) const {
        for (int d = 0; d < 3; ++d)
            if (std::abs(x[d] - bound_centre_m_[d]) > bound_half_m_[d]) return false;
        const Eigen::Vector3d rel = to_body_ * (Eigen::Map<const Eigen::Vector3d>(x) - centre_m_);
        if (std::abs(rel.x()) > length_m_ / 2 + reach_m || std::abs(rel.y()) > width_m_ / 2 + reach_m) return false;
        return !(rel.z() < -thickness_m_ / 2 - reach_m || rel.z() > thickness_m_ / 2 + kick_height_m_ + reach_m);
    }

private:
    Eigen::Matrix3d to_body_;
    Eigen::Vector3d centre_m_;
    double length_m_, width_m_, thickness_m_, kick_height_m_;
    Eigen::Vector3d bound_centre_m_, bound_half_m_;
};

}  // namespace snowdem::solver
