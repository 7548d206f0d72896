// The beam inside a run: its composed step is the stepper's steps, its
// loads leave the rigid body the resultants.
#include "solver/flex/board_beam.h"
#include "solver/flex/flex_body.h"

#include <gtest/gtest.h>

#include <random>

namespace snowdem::solver::flex {
namespace {

// one product for the DEM step gives what the sub-steps give, to rounding
// (relative 1e-12: a few hundred roundings of 1e-16 through a map of norm ~1)
TEST(FlexBody, ComposedStepIsTheSubSteps) {
    BoardDesign d;
    d.flex.flexible = true;
    const auto model = make_flex_model(d, 6.3e-5);  // a coarse bed's step: several sub-steps
    ASSERT_GT(model->sub_steps, 4);
    FlexBody composed = flex_at_rest(model);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> r(-1, 1);
    const int n = model->system.dofs();
    for (int k = 0; k < n; ++k) {
        composed.beam.u[k] = 1e-3 * r(rng);
        composed.beam.v[k] = 0.1 * r(rng);
        composed.loads[k] = 10 * r(rng);
    }
    BeamState stepped = composed.beam;
    for (int step = 0; step < 3; ++step) {
        advance_beam(composed);
        model->stepper.step(stepped, composed.loads, model->sub_steps);
    }
    EXPECT_LT((composed.beam.u - stepped.u).norm(), 1e-12 * stepped.u.norm());
    EXPECT_LT((composed.beam.v - stepped.v).norm(), 1e-12 * stepped.v.norm());
}

// the rider's weight on the bindings: no rigid resultant is left in the
// beam's loads, and the loads bend it (they are not all taken out)
TEST(FlexBody, BeamLoadsHaveNoRigidResultant) {
    BoardDesign d;
    d.flex.flexible = true;
    FlexBody b = flex_at_rest(make_flex_model(d, 2e-5));
    const double m = d.board_mass_kg + d.rider_mass_kg;
    set_beam_loads(b, Eigen::Vector3d(0, 0, m * 9.81), Eigen::Vector3d(-30, 0, 0));
    const Eigen::Vector3d resultant = b.model->rigid.transpose() * b.loads;
    EXPECT_LT(resultant.norm(), 1e-9 * b.loads.norm());
    EXPECT_GT(b.loads.norm(), 100.0);
}

}  // namespace
}  // namespace snowdem::solver::flex
