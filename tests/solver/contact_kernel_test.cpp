// The pair loop's plain-double contact law against the reference contact_force().
#include "solver/contact_law.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace snowdem {
namespace {

using Eigen::Vector3d;

TEST(ContactKernel, FastLawEqualsReferenceOnRandomContacts) {
    const solver::ContactParams law = solver::make_contact_params(1e5, 1e5 * 2 / 7, 0.36, 0.3);
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-1, 1);
    int sliding = 0, sticking = 0;
    for (int trial = 0; trial < 20000; ++trial) {
        solver::ContactGeometry g;
        g.normal = Vector3d(u(rng), u(rng), u(rng)).normalized();
        g.overlap_m = 1e-4 * (1 + u(rng));
        g.relative_velocity = Vector3d(u(rng), u(rng), u(rng)) * (trial % 3 == 0 ? 1e-3 : 0.3);
        g.effective_mass_kg = 2e-3 * (1.5 + u(rng));
        // a spring with some normal part, as after the contact has rolled on
        Vector3d spring_ref = Vector3d(u(rng), u(rng), u(rng)) * 2e-5;
        if (trial % 5 == 0) spring_ref.setZero();
        double spring_fast[3] = {spring_ref.x(), spring_ref.y(), spring_ref.z()};
        const double dt = 2e-5;
        const solver::ContactForce ref = solver::contact_force(g, law, dt, spring_ref);
        double ft[3];
        const double fn = solver::contact_force_fast(g.normal.data(), g.overlap_m, g.relative_velocity.data(),
                                                     std::sqrt(g.effective_mass_kg), law, dt, spring_fast, ft);
        (ref.sliding ? sliding : sticking)++;
        const double scale = 1e-12 * (1 + ref.normal_N.norm());
        EXPECT_NEAR(fn, ref.normal_N.dot(g.normal), scale);
        for (int d = 0; d < 3; ++d) {
            EXPECT_NEAR(fn * g.normal[d], ref.normal_N[d], scale);
            EXPECT_NEAR(ft[d], ref.tangential_N[d], scale);
            EXPECT_NEAR(spring_fast[d], spring_ref[d], 1e-12 * (1e-5 + spring_ref.norm()));
        }
    }
    EXPECT_GT(sliding, 1000);
    EXPECT_GT(sticking, 1000);
}

}  // namespace
}  // namespace snowdem
