#include "beam_system.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace snowdem::solver::flex {

namespace {

// 4-point Gauss-Legendre on [0, 1]: exact for degree 7 (a cubic shape
// function squared, times a linear property)
constexpr double kA = 0.3399810435848563, kB = 0.8611363115940526;
constexpr double kWa = 0.6521451548625461, kWb = 0.3478548451374538;
constexpr std::array<double, 4> kGaussXi = {(1 - kB) / 2, (1 - kA) / 2, (1 + kA) / 2, (1 + kB) / 2};
constexpr std::array<double, 4> kGaussWeight = {kWb / 2, kWa / 2, kWa / 2, kWb / 2};

// Hermite cubics on xi in [0, 1], element length l: (w_a, slope_a, w_b, slope_b)
std::array<double, 4> hermite(double xi, double l) {
    const double x2 = xi * xi, x3 = x2 * xi;
    return {1 - 3 * x2 + 2 * x3, l * (xi - 2 * x2 + x3), 3 * x2 - 2 * x3, l * (x3 - x2)};
}
std::array<double, 4> hermite_dx(double xi, double l) {
    const double x2 = xi * xi;
    return {(-6 * xi + 6 * x2) / l, 1 - 4 * xi + 3 * x2, (6 * xi - 6 * x2) / l, 3 * x2 - 2 * xi};
}
std::array<double, 4> hermite_dxx(double xi, double l) {
    return {(-6 + 12 * xi) / (l * l), (-4 + 6 * xi) / l, (6 - 12 * xi) / (l * l), (-2 + 6 * xi) / l};
}

// The element holding x and the local coordinate there.
std::pair<int, double> locate(const BeamSystem& s, double x) {
    const double l = s.element_length_m();
    const int last = s.nodes() - 2;
    const int e = std::clamp(static_cast<int>(std::floor((x - s.node_x_m[0]) / l)), 0, last);
    return {e, std::clamp((x - s.node_x_m[e]) / l, 0.0, 1.0)};
}

}  // namespace

BeamSystem assemble_beam(const BeamProperties& p, int elements) {
    if (const std::string why = check(p); !why.empty()) throw std::invalid_argument("beam: " + why);
    if (elements < 2) throw std::invalid_argument("beam: needs at least 2 elements");
    BeamSystem s;
    s.properties = p;
    const int n = elements + 1;
    const double l = p.length_m / elements;
    for (int i = 0; i < n; ++i) s.node_x_m.push_back(-p.length_m / 2 + i * l);
    s.stiffness = Eigen::MatrixXd::Zero(3 * n, 3 * n);
    s.mass = Eigen::MatrixXd::Zero(3 * n, 3 * n);
    for (int e = 0; e < elements; ++e) {
        const std::array<int, 4> bend = {2 * e, 2 * e + 1, 2 * e + 2, 2 * e + 3};
        const std::array<int, 2> twist = {2 * n + e, 2 * n + e + 1};
        for (int g = 0; g < 4; ++g) {
            const double xi = kGaussXi[g], dx = kGaussWeight[g] * l;
            const double x = s.node_x_m[e] + xi * l;
            const double ei = p.bending_stiffness_Nm2.at(x), gj = p.torsional_stiffness_Nm2.at(x);
            const double m = p.mass_per_length_kg_m.at(x), j = p.torsional_inertia_kg_m.at(x);
            // bending: K = int EI N'' N''^T dx, M = int rho A N N^T dx
            const auto nw = hermite(xi, l), bw = hermite_dxx(xi, l);
            for (int a = 0; a < 4; ++a)
                for (int b = 0; b < 4; ++b) {
                    s.stiffness(bend[a], bend[b]) += ei * bw[a] * bw[b] * dx;
                    s.mass(bend[a], bend[b]) += m * nw[a] * nw[b] * dx;
                }
            // twist: K = int GJ N' N'^T dx, M = int rho J N N^T dx
            const std::array<double, 2> nt = {1 - xi, xi}, bt = {-1 / l, 1 / l};
            for (int a = 0; a < 2; ++a)
                for (int b = 0; b < 2; ++b) {
                    s.stiffness(twist[a], twist[b]) += gj * bt[a] * bt[b] * dx;
                    s.mass(twist[a], twist[b]) += j * nt[a] * nt[b] * dx;
                }
        }
    }
    return s;
}

void fix_dofs(BeamSystem& s, const std::vector<int>& dofs) {
    for (const int d : dofs) {
        const double k = s.stiffness(d, d), m = s.mass(d, d);
        s.stiffness.row(d).setZero();
        s.stiffness.col(d).setZero();
        s.mass.row(d).setZero();
        s.mass.col(d).setZero();
        s.stiffness(d, d) = k;
        s.mass(d, d) = m;
    }
}

BeamPoint beam_point(const BeamSystem& s, const Eigen::VectorXd& u, double x) {
    const auto [e, xi] = locate(s, x);
    const double l = s.element_length_m();
    const auto nw = hermite(xi, l), dw = hermite_dx(xi, l);
    BeamPoint p{0, 0, 0, 0};
    for (int a = 0; a < 4; ++a) {
        p.deflection_m += nw[a] * u[2 * e + a];
        p.slope += dw[a] * u[2 * e + a];
    }
    p.twist_rad = (1 - xi) * u[s.twist_dof(e)] + xi * u[s.twist_dof(e + 1)];
    p.base_height_m = s.properties.camber_m.at(x) + p.deflection_m;
    return p;
}

void add_point_load(const BeamSystem& s, double x, double force_N, double torque_Nm, Eigen::VectorXd& loads) {
    const auto [e, xi] = locate(s, x);
    const auto nw = hermite(xi, s.element_length_m());
    for (int a = 0; a < 4; ++a) loads[2 * e + a] += nw[a] * force_N;
    loads[s.twist_dof(e)] += (1 - xi) * torque_Nm;
    loads[s.twist_dof(e + 1)] += xi * torque_Nm;
}

double strain_energy_J(const BeamSystem& s, const Eigen::VectorXd& u) { return 0.5 * u.dot(s.stiffness * u); }
double kinetic_energy_J(const BeamSystem& s, const Eigen::VectorXd& v) { return 0.5 * v.dot(s.mass * v); }

}  // namespace snowdem::solver::flex
