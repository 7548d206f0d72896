#pragma once
// The beam's finite elements, assembled: Euler-Bernoulli Hermite elements for
// the bending w(x) (nodal deflection and slope dw/dx) and linear elements for
// the twist phi(x), on equal elements over [-L/2, L/2]. Consistent mass.
// Bending and twist do not couple (shear centre at the centroid), so the
// matrices are block diagonal: the bending block first, then the twist.
//
// Generalized coordinates u (3n), n nodes:
//   u[2i]     deflection w_i normal to the base, +z (m)
//   u[2i + 1] slope dw/dx at node i (1); its load is the moment that
//             turns the x axis towards +z, minus the body-frame y torque (N m)
//   u[2n + i] twist phi_i about +x (rad); its load, the x torque (N m)
#include "beam_properties.h"

#include <Eigen/Core>

#include <vector>

namespace snowdem::solver::flex {

struct BeamSystem {
    BeamProperties properties;
    std::vector<double> node_x_m;  ///< (n) node stations, ascending (m)
    Eigen::MatrixXd stiffness;     ///< K (3n x 3n), units of the coordinates' loads over the coordinates
    Eigen::MatrixXd mass;          ///< M (3n x 3n), consistent

    int nodes() const { return static_cast<int>(node_x_m.size()); }
    int dofs() const { return 3 * nodes(); }
    int bending_dofs() const { return 2 * nodes(); }
    int deflection_dof(int node) const { return 2 * node; }
    int slope_dof(int node) const { return 2 * node + 1; }
    int twist_dof(int node) const { return 2 * nodes() + node; }
    double element_length_m() const { return node_x_m[1] - node_x_m[0]; }
};

/// Assembles K and M; each element's integrals by 4-point Gauss-Legendre
/// quadrature of the interpolated tables (exact for properties linear over the
/// element). Throws std::invalid_argument on invalid properties or elements < 2.
BeamSystem assemble_beam(const BeamProperties& properties, int elements = kDefaultBeamElements);

/// Fixes coordinates at zero (supports): their rows and columns of K and M are
/// cleared but the diagonal kept, so each is decoupled and, unloaded, stays 0.
void fix_dofs(BeamSystem& system, const std::vector<int>& dofs);

/// Deflection w (m), slope dw/dx (1) and twist phi (rad) at x from the
/// element's shape functions (Hermite cubic for w, linear for phi), and the
/// base's height there, the unloaded camber plus the deflection.
struct BeamPoint {
    double deflection_m;   ///< w (m)
    double slope;          ///< dw/dx (1)
    double twist_rad;      ///< phi (rad)
    double base_height_m;  ///< z0 + w (m)
};
BeamPoint beam_point(const BeamSystem& system, const Eigen::VectorXd& u, double x_m);

/// Adds to the load vector the consistent nodal loads of a force normal to the
/// base (N, +z) and a torque about x (N m) applied at x (the shape functions'
/// values there: the loads that do the same virtual work).
void add_point_load(const BeamSystem& system, double x_m, double force_N, double torque_Nm, Eigen::VectorXd& loads);

/// Strain energy 1/2 u^T K u and kinetic energy 1/2 v^T M v (J).
double strain_energy_J(const BeamSystem& system, const Eigen::VectorXd& u);
double kinetic_energy_J(const BeamSystem& system, const Eigen::VectorXd& v);

}  // namespace snowdem::solver::flex
