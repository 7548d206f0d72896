#include "rider_leg.h"

#include <algorithm>
#include <cmath>

namespace snowdem::solver {

using Eigen::Vector3d;

RiderLeg make_rider_leg(const RiderParams& params, const BoardDesign& design) {
    RiderLeg r;
    r.mass_kg = design.rider_mass_kg;
    r.height_m = params.com_height_m;
    r.hinge_body_m = Vector3d(-design.stance_setback_m, 0, design.thickness_m / 2);
    return r;
}

Vector3d leg_direction(const Eigen::Quaterniond& attitude, const Vector3d& load_N, double lean_rad) {
    const Vector3d ex = attitude * Vector3d::UnitX();
    const Vector3d up = -load_N.normalized();
    const Vector3d q = up.cross(ex).normalized();
    return std::cos(lean_rad) * up + std::sin(lean_rad) * q;
}

double lean_for_roll_torque(double roll_torque_Nm, double load_normal_N, double height_m) {
    // (h leg) x load . e_x = -|load_perp| h sin(psi) = tau_x
    return std::asin(std::clamp(-roll_torque_Nm / (load_normal_N * height_m), -1.0, 1.0));
}

void set_rider_load(RiderLeg& r, const RigidBodyState& board, const Vector3d& snow_force_N, double total_mass_kg,
                    double roll_torque_Nm) {
    // the rider moves with the board: m_r a = F + m_r g, a = (F_snow + m g) / m
    r.force_N = -(r.mass_kg / total_mass_kg) * snow_force_N;
    const Vector3d ex = board.attitude * Vector3d::UnitX();
    const double load_normal_N = (r.force_N - r.force_N.dot(ex) * ex).norm();
    const Vector3d hinge = board.position_m + board.attitude * r.hinge_body_m;
    if (load_normal_N < 1e-9 * r.mass_kg) {  // nothing to lean against: the leg along the board's normal
        r.lean_rad = 0;
        r.position_m = hinge + r.height_m * (board.attitude * Vector3d::UnitZ());
    } else {
        r.lean_rad = lean_for_roll_torque(roll_torque_Nm, load_normal_N, r.height_m);
        r.position_m = hinge + r.height_m * leg_direction(board.attitude, r.force_N, r.lean_rad);
    }
    r.torque_Nm = (r.position_m - board.position_m).cross(r.force_N);
}

}  // namespace snowdem::solver
