#pragma once
// Student's t distribution: the CDF and its quantile, for confidence intervals
// and power estimates over a few members.

namespace snowdem::stats {

/// Regularised incomplete beta function I_x(a, b), a, b > 0, 0 <= x <= 1.
double incomplete_beta(double a, double b, double x);

/// P(T <= t) for Student's t with `dof` degrees of freedom (dof > 0).
double student_t_cdf(double t, double dof);

/// The t with P(T <= t) = p, 0 < p < 1; dof > 0.
double student_t_quantile(double p, double dof);

/// The standard normal quantile, 0 < p < 1.
double normal_quantile(double p);

}  // namespace snowdem::stats
