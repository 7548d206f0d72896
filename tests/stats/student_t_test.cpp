#include "solver/stats/student_t.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace snowdem::stats;

// Published two-sided 95 % points t_{0.975, dof} (any statistics table).
TEST(StudentT, QuantileMatchesTheTable) {
    const struct { double dof, t; } table[] = {
        {1, 12.706204736}, {2, 4.302652730}, {3, 3.182446305}, {4, 2.776445105},
        {9, 2.262157163}, {19, 2.093024054}, {30, 2.042272456}, {1000, 1.962339081},
    };
    for (const auto& row : table) EXPECT_NEAR(student_t_quantile(0.975, row.dof), row.t, 1e-8) << "dof " << row.dof;
    EXPECT_NEAR(student_t_quantile(0.80, 9), 0.883403860, 1e-8);  // checked by integrating the density
    EXPECT_NEAR(student_t_quantile(0.025, 4), -2.776445105, 1e-8);
}

TEST(StudentT, CdfInvertsTheQuantile) {
    for (double dof : {1.0, 2.5, 7.0, 40.0})
        for (double p : {0.6, 0.9, 0.99, 0.9999}) EXPECT_NEAR(student_t_cdf(student_t_quantile(p, dof), dof), p, 1e-12);
}

TEST(StudentT, OneDegreeIsTheCauchyDistribution) {
    for (double t : {-3.0, -0.5, 0.0, 1.0, 10.0})
        EXPECT_NEAR(student_t_cdf(t, 1), 0.5 + std::atan(t) / 3.14159265358979323846, 1e-13);
}

TEST(StudentT, NormalQuantileMatchesTheTable) {
    EXPECT_NEAR(normal_quantile(0.975), 1.959963985, 1e-9);
    EXPECT_NEAR(normal_quantile(0.8), 0.841621234, 1e-9);
    EXPECT_NEAR(normal_quantile(0.5), 0.0, 1e-12);
    EXPECT_NEAR(normal_quantile(1e-10), -6.361340902, 1e-8);  // the far tail
}

TEST(StudentT, QuantileIsExactInTheTailsAndForFractionalDegrees) {
    for (double dof : {1.5, 3.0, 5.5, 200.0})
        for (double p : {0.975, 0.99999, 1 - 1e-12})
            EXPECT_NEAR(student_t_cdf(student_t_quantile(p, dof), dof), p, 1e-13) << dof << " " << p;
}

TEST(StudentT, RejectsProbabilitiesOutsideTheOpenInterval) {
    EXPECT_THROW(student_t_quantile(0.0, 3), std::invalid_argument);
    EXPECT_THROW(student_t_quantile(1.0, 3), std::invalid_argument);
    EXPECT_THROW(student_t_cdf(1.0, 0), std::invalid_argument);
}
