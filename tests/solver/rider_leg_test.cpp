// The rider at height: the lean that makes a roll torque, the rider's load
// at its centre of mass, and on a flexible board the bindings' share of it.
#include "solver/flex/flex_body.h"
#include "solver/rider_leg.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace snowdem;
using Eigen::AngleAxisd;
using Eigen::Quaterniond;
using Eigen::Vector3d;

namespace {

constexpr double kDeg = std::numbers::pi / 180;

// yaw about the slope's normal, then the +y edge down by edge_rad, then a pitch
Quaterniond attitude(double yaw_rad, double edge_rad, double pitch_rad) {
    return Quaterniond(AngleAxisd(yaw_rad, Vector3d::UnitZ()) * AngleAxisd(-edge_rad, Vector3d::UnitX()) *
                       AngleAxisd(pitch_rad, Vector3d::UnitY()));
}

}  // namespace

// The lean's load has the asked roll torque about the board's axis through
// the bindings, at any heading, roll and load direction (gravity with a
// braking or turning acceleration); past the load's largest moment the lean
// is 90 deg; a negative roll torque (raising the +y edge) leans toward +y.
TEST(RiderLeg, LeanMakesTheAskedRollTorqueWithItsLoad) {
    const double h = 0.95;
    for (const Quaterniond& q : {attitude(0, 0, 0), attitude(0.6, 35 * kDeg, 0.05), attitude(-1.2, -20 * kDeg, -0.1)})
        for (const Vector3d& load : {Vector3d(100, 0, -580), Vector3d(40, 150, -600), Vector3d(-20, -90, -500)}) {
            const Vector3d ex = q * Vector3d::UnitX();
            const double load_normal = (load - load.dot(ex) * ex).norm();
            for (const double tau : {-250.0, -70.0, 0.0, 40.0}) {
                const double lean = solver::lean_for_roll_torque(tau, load_normal, h);
                const Vector3d leg = solver::leg_direction(q, load, lean);
                EXPECT_NEAR(leg.norm(), 1, 1e-12);
                EXPECT_NEAR(leg.dot(-load.normalized()), std::cos(lean), 1e-12);  // leaning from up by psi
                const Vector3d moment_board = q.conjugate() * (h * leg).cross(load);
                EXPECT_NEAR(moment_board.x(), tau, 1e-9) << tau;
            }
            EXPECT_NEAR(solver::lean_for_roll_torque(-1e4, load_normal, h), std::numbers::pi / 2, 1e-12);
        }
    EXPECT_GT(solver::leg_direction(attitude(0, 0, 0), Vector3d(0, 0, -600), 10 * kDeg).y(), 0);
}

// The rider's load is its share of the snow's force reversed, m_r (g - a) =
// -(m_r / m) F_snow, at the leg's end h from the bindings' midpoint, with its
// moment about the board's centre.
TEST(RiderLeg, LoadIsTheRidersShareAtItsCentreOfMass) {
    solver::BoardDesign design;
    design.stance_setback_m = 0.03;
    solver::RiderParams params;
    params.at_height = true;
    solver::RiderLeg rider = solver::make_rider_leg(params, design);
    solver::RigidBodyState board;
    board.position_m = Vector3d(1.0, 0.2, 0.05);
    board.attitude = attitude(0.3, 25 * kDeg, 0.02);
    const double m = design.board_mass_kg + design.rider_mass_kg;
    const Vector3d snow(-40, 120, 640);
    solver::set_rider_load(rider, board, snow, m, -80.0);
    EXPECT_NEAR((rider.force_N + design.rider_mass_kg / m * snow).norm(), 0, 1e-9);
    const Vector3d hinge = board.position_m + board.attitude * Vector3d(-0.03, 0, design.thickness_m / 2);
    EXPECT_NEAR((rider.position_m - hinge).norm(), params.com_height_m, 1e-12);
    EXPECT_NEAR((rider.torque_Nm - (rider.position_m - board.position_m).cross(rider.force_N)).norm(), 0, 1e-9);
    EXPECT_GT(rider.lean_rad, 0);
    solver::set_rider_load(rider, board, Vector3d::Zero(), m, -80.0);  // in the air: nothing to lean against
    EXPECT_EQ(rider.lean_rad, 0.0);
    EXPECT_EQ(rider.torque_Nm, Vector3d::Zero());
}

// On a flexible board the rider's load reaches the beam at the bindings: the
// bindings' forces sum to F and their moments about the bindings' midpoint
// to arm x F (roll and pitch), the torque program's roll added.
TEST(RiderLeg, BindingLoadsCarryTheLoadAndItsMoment) {
    solver::BoardDesign design;
    design.flex.flexible = true;
    design.stance_setback_m = 0.02;
    const auto model = solver::flex::make_flex_model(design, 2e-5);
    const Vector3d force(30, -80, -550), arm(0.02, 0.3, 0.9);
    const double program_roll_Nm = -12;
    const solver::flex::BindingLoads b = solver::flex::leg_binding_loads(*model, force, arm, program_roll_Nm);
    EXPECT_NEAR((b.force_N[0] + b.force_N[1] - force).norm(), 0, 1e-9);
    const double mid_x = -design.stance_setback_m;
    Vector3d moment = Vector3d::Zero();
    for (int k = 0; k < 2; ++k)
        moment += Vector3d(model->binding_x_m[k] - mid_x, 0, 0).cross(b.force_N[k]) +
                  Vector3d(b.roll_torque_Nm[k], 0, 0);
    const Vector3d expected = arm.cross(force) + Vector3d(program_roll_Nm, 0, 0);
    EXPECT_NEAR(moment.x(), expected.x(), 1e-9);
    EXPECT_NEAR(moment.y(), expected.y(), 1e-9);
}
