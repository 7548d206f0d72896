#include "solver/board_box.h"
#include "solver/rng.h"

#include <gtest/gtest.h>

#include <cmath>

namespace snowdem {
namespace {

using Eigen::Vector3d;

// The body-frame test as the board's candidates and the active region had it
// before BoardBox (the reference: no bounds first).
bool in_body_box(const solver::BoardDesign& d, const solver::RigidBodyState& s, const Vector3d& x, double reach_m) {
    const Eigen::Matrix3d rt = s.attitude.conjugate().toRotationMatrix();
    const Vector3d rel = rt * (x - s.position_m);
    if (std::abs(rel.x()) > d.length_m / 2 + reach_m || std::abs(rel.y()) > d.width_m / 2 + reach_m) return false;
    return !(rel.z() < -d.thickness_m / 2 - reach_m || rel.z() > d.thickness_m / 2 + d.kick_height_m + reach_m);
}

solver::RigidBodyState random_state(solver::Rng& rng) {
    solver::RigidBodyState s;
    s.position_m = Vector3d(rng.uniform(-2, 2), rng.uniform(-1, 1), rng.uniform(-0.2, 0.2));
    const Vector3d axis = Vector3d(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)).normalized();
    s.attitude = Eigen::Quaterniond(Eigen::AngleAxisd(rng.uniform(-3.14, 3.14), axis));
    return s;
}

TEST(BoardBox, FindsWhatTheBodyFrameTestFinds) {
    solver::BoardDesign d;
    d.sidecut_radius_m = 10;
    const solver::BoardShape shape(d);
    solver::Rng rng(11);
    long inside = 0, outside = 0;
    for (int a = 0; a < 40; ++a) {
        const solver::RigidBodyState s = random_state(rng);
        const double max_reach_m = rng.uniform(0.0, 0.3);
        const solver::BoardBox box(shape, s, max_reach_m);
        // points about the grown box (in the body frame, 1.3 times its size)
        const Vector3d half(d.length_m / 2 + max_reach_m, d.width_m / 2 + max_reach_m,
                            d.thickness_m / 2 + d.kick_height_m / 2 + max_reach_m);
        for (int k = 0; k < 5000; ++k) {
            const Vector3d body(rng.uniform(-1.3, 1.3) * half.x(), rng.uniform(-1.3, 1.3) * half.y(),
                                d.kick_height_m / 2 + rng.uniform(-1.3, 1.3) * half.z());
            const Vector3d x = s.position_m + s.attitude * body;
            const double reach_m = rng.uniform(0.0, max_reach_m);
            const bool expected = in_body_box(d, s, x, reach_m);
            ASSERT_EQ(box.contains(x.data(), reach_m), expected) << "attitude " << a << ", point " << k;
            (expected ? inside : outside) += 1;
        }
    }
    EXPECT_GT(inside, 10000);  // both outcomes well represented
    EXPECT_GT(outside, 10000);
}

// Points just inside the grown box's corners and faces, the ones a bound
// that is too tight (a missed kick, a rotated extent) would lose.
TEST(BoardBox, KeepsTheGrownBoxCornersAtAnyAttitude) {
    const solver::BoardDesign d;
    const solver::BoardShape shape(d);
    solver::Rng rng(12);
    const double reach_m = 0.15;
    const double lo[3] = {-d.length_m / 2 - reach_m, -d.width_m / 2 - reach_m, -d.thickness_m / 2 - reach_m};
    const double hi[3] = {d.length_m / 2 + reach_m, d.width_m / 2 + reach_m,
                          d.thickness_m / 2 + d.kick_height_m + reach_m};
    for (int a = 0; a < 200; ++a) {
        const solver::RigidBodyState s = random_state(rng);
        const solver::BoardBox box(shape, s, reach_m);
        for (int corner = 0; corner < 8; ++corner) {
            Vector3d body;
            for (int c = 0; c < 3; ++c) {
                const double mid = 0.5 * (lo[c] + hi[c]), half = 0.5 * (hi[c] - lo[c]);
                body[c] = mid + ((corner >> c) & 1 ? 1 : -1) * half * (1 - 1e-9);
            }
            const Vector3d x = s.position_m + s.attitude * body;
            ASSERT_TRUE(in_body_box(d, s, x, reach_m));
            EXPECT_TRUE(box.contains(x.data(), reach_m)) << "attitude " << a << ", corner " << corner;
        }
    }
}

}  // namespace
}  // namespace snowdem
