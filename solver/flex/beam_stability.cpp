#include "beam_stability.h"

#include <Eigen/Cholesky>

#include <cmath>
#include <cstdint>

namespace snowdem::solver::flex {

double highest_frequency_rad_s(const BeamSystem& s, int iterations) {
    const Eigen::LLT<Eigen::MatrixXd> mass(s.mass);
    // a start with every mode in it: alternating signs (the highest modes
    // zigzag) times a fixed pseudo-random spread
    Eigen::VectorXd x(s.dofs());
    std::uint64_t r = 0x9E3779B97F4A7C15ull;
    for (int d = 0; d < s.dofs(); ++d) {
        r = r * 6364136223846793005ull + 1442695040888963407ull;
        x[d] = (d % 4 < 2 ? 1.0 : -1.0) * (0.5 + static_cast<double>(r >> 11) * 0x1.0p-53);
    }
    double lambda = 0;
    for (int k = 0; k < iterations; ++k) {
        const Eigen::VectorXd kx = s.stiffness * x;
        lambda = x.dot(kx) / x.dot(s.mass * x);  // Rayleigh quotient
        x = mass.solve(kx);
        x /= x.norm();
    }
    return std::sqrt(lambda);
}

int beam_sub_steps(double dt_s, double critical_s, double safety) {
    return std::max(1, static_cast<int>(std::ceil(dt_s / (safety * critical_s) - 1e-12)));
}

}  // namespace snowdem::solver::flex
