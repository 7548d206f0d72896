#include "solver/stats/linear_fit.h"

#include "draws.h"

#include <gtest/gtest.h>

using namespace snowdem::stats;
using namespace snowdem::stats::testing;

TEST(LineFit, RecoversAnExactLine) {
    const std::vector<double> x = {0, 1.0 / 15, 0.1, 0.2}, y = {0.30, 0.32, 0.33, 0.36};
    std::vector<double> exact(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) exact[i] = 0.30 + 0.35 * x[i];
    const LineFit f = fit_line(x, exact);
    EXPECT_NEAR(f.slope, 0.35, 1e-12);
    EXPECT_NEAR(f.intercept, 0.30, 1e-12);
    EXPECT_NEAR(f.slope_se, 0.0, 1e-9);
    EXPECT_NEAR(f.r_squared, 1.0, 1e-12);
}

// The slope's 95 % interval covers the true slope 95 % +- 2 % of the time,
// for a sweep of 7 steps with 4 members a step.
TEST(LineFit, SlopeIntervalCoversTheTrueSlope) {
    std::mt19937_64 rng(31);
    constexpr int kDraws = 4000;
    int covered = 0;
    for (int i = 0; i < kDraws; ++i) {
        std::vector<double> x, y;
        for (int step = 0; step < 7; ++step)
            for (double noise : normal_draw(rng, 4, 0, 0.013)) {
                x.push_back(1.0 / (5 + 2.5 * step));
                y.push_back(0.28 + 0.35 * x.back() + noise);
            }
        const LineFit f = fit_line(x, y);
        covered += f.slope_ci_low <= 0.35 && 0.35 <= f.slope_ci_high;
    }
    EXPECT_NEAR(double(covered) / kDraws, 0.95, 0.02);
}

TEST(LineFit, TwoPointsGiveASlopeButNoInterval) {
    const std::vector<double> x = {0, 1}, y = {1, 3};
    const LineFit f = fit_line(x, y);
    EXPECT_DOUBLE_EQ(f.slope, 2);
    EXPECT_TRUE(std::isinf(f.slope_ci_high));
}
