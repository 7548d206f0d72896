#include "student_t.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace snowdem::stats {

namespace {

// Continued fraction of I_x(a, b), modified Lentz (converges for x < (a+1)/(a+b+2)).
double beta_continued_fraction(double a, double b, double x) {
    constexpr double kTiny = 1e-300;
    constexpr double kEps = 1e-15;
    double c = 1, d = 1 - (a + b) * x / (a + 1);
    if (std::fabs(d) < kTiny) d = kTiny;
    d = 1 / d;
    double h = d;
    for (int m = 1; m <= 1000; ++m) {
        const double m2 = 2.0 * m;
        // even step: d_{2m} = m (b - m) x / ((a + 2m - 1)(a + 2m))
        double num = m * (b - m) * x / ((a + m2 - 1) * (a + m2));
        d = 1 + num * d;
        c = 1 + num / c;
        if (std::fabs(d) < kTiny) d = kTiny;
        if (std::fabs(c) < kTiny) c = kTiny;
        d = 1 / d;
        h *= d * c;
        // odd step: d_{2m+1} = -(a + m)(a + b + m) x / ((a + 2m)(a + 2m + 1))
        num = -(a + m) * (a + b + m) * x / ((a + m2) * (a + m2 + 1));
        d = 1 + num * d;
        c = 1 + num / c;
        if (std::fabs(d) < kTiny) d = kTiny;
        if (std::fabs(c) < kTiny) c = kTiny;
        d = 1 / d;
        const double delta = d * c;
        h *= delta;
        if (std::fabs(delta - 1) < kEps) break;
    }
    return h;
}

}  // namespace

double incomplete_beta(double a, double b, double x) {
    if (!(a > 0) || !(b > 0) || !(x >= 0) || !(x <= 1)) throw std::invalid_argument("incomplete_beta: bad arguments");
    if (x == 0 || x == 1) return x;
    // front factor x^a (1-x)^b / (a B(a, b))
    const double log_front = std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
    const double front = std::exp(log_front);
    if (x < (a + 1) / (a + b + 2)) return front * beta_continued_fraction(a, b, x) / a;
    return 1 - front * beta_continued_fraction(b, a, 1 - x) / b;  // I_x(a,b) = 1 - I_{1-x}(b,a)
}

double student_t_cdf(double t, double dof) {
    if (!(dof > 0)) throw std::invalid_argument("student_t_cdf: dof must be > 0");
    if (std::isinf(t)) return t > 0 ? 1 : 0;
    // P(|T| > |t|) = I_{dof/(dof+t^2)}(dof/2, 1/2)
    const double tail = 0.5 * incomplete_beta(dof / 2, 0.5, dof / (dof + t * t));
    return t > 0 ? 1 - tail : tail;
}

namespace {

/// The t density, for Newton steps on the CDF.
double student_t_pdf(double t, double dof) {
    const double log_c = std::lgamma((dof + 1) / 2) - std::lgamma(dof / 2) - 0.5 * std::log(dof * std::numbers::pi);
    return std::exp(log_c - (dof + 1) / 2 * std::log1p(t * t / dof));
}

}  // namespace

double student_t_quantile(double p, double dof) {
    if (!(p > 0 && p < 1)) throw std::invalid_argument("student_t_quantile: p must be in (0, 1)");
    if (!(dof > 0)) throw std::invalid_argument("student_t_quantile: dof must be > 0");
    if (p < 0.5) return -student_t_quantile(1 - p, dof);
    if (p == 0.5) return 0;
    if (dof == 1) return std::tan(std::numbers::pi * (p - 0.5));  // Cauchy
    if (dof == 2) return (2 * p - 1) / std::sqrt(2 * p * (1 - p));
    // start from the Cornish-Fisher expansion about the normal quantile z
    // (Abramowitz & Stegun 26.7.5), then Newton on the CDF, kept inside a
    // bracket that bisects whenever a step would leave it
    const double z = normal_quantile(p), z2 = z * z;
    double t = z + z * (z2 + 1) / (4 * dof) + z * ((5 * z2 + 16) * z2 + 3) / (96 * dof * dof) +
               z * (((3 * z2 + 19) * z2 + 17) * z2 - 15) / (384 * dof * dof * dof);
    double lo = 0, hi = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 100; ++i) {
        const double f = student_t_cdf(t, dof) - p;
        (f < 0 ? lo : hi) = t;
        double next = t - f / student_t_pdf(t, dof);
        if (!(next > lo && next < hi)) next = std::isinf(hi) ? 2 * t : 0.5 * (lo + hi);
        if (std::fabs(next - t) <= 1e-14 * std::fabs(t)) return next;
        t = next;
    }
    return t;
}

double normal_quantile(double p) {
    if (!(p > 0 && p < 1)) throw std::invalid_argument("normal_quantile: p must be in (0, 1)");
    // Acklam's rational approximation (relative error 1.15e-9), then Halley
    // steps on 0.5 erfc(-x / sqrt 2) to double precision
    static constexpr double a[] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
                                   1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
    static constexpr double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                                   6.680131188771972e+01,  -1.328068155288572e+01};
    static constexpr double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                                   -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
    static constexpr double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                                   3.754408661907416e+00};
    constexpr double kLow = 0.02425;
    double x;
    if (p < kLow) {
        const double q = std::sqrt(-2 * std::log(p));
        x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
            ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
    } else if (p <= 1 - kLow) {
        const double q = p - 0.5, r = q * q;
        x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
            (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
    } else {
        const double q = std::sqrt(-2 * std::log1p(-p));
        x = -(((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
            ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
    }
    for (int i = 0; i < 2; ++i) {
        const double e = 0.5 * std::erfc(-x / std::sqrt(2.0)) - p;
        const double u = e * std::sqrt(2 * std::numbers::pi) * std::exp(x * x / 2);
        x -= u / (1 + x * u / 2);
    }
    return x;
}

}  // namespace snowdem::stats
