#include "bond_law.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace snowdem::solver {

using Eigen::Vector3d;

BondSection bond_section(const BondParams& p, double radius_i_m, double radius_j_m) {
    BondSection s;
    s.radius_m = p.radius_ratio * std::min(radius_i_m, radius_j_m);
    const double r2 = s.radius_m * s.radius_m;
    s.area_m2 = std::numbers::pi * r2;           // A = pi R^2
    s.inertia_m4 = 0.25 * std::numbers::pi * r2 * r2;  // I = pi R^4 / 4
    s.polar_inertia_m4 = 2 * s.inertia_m4;       // J = pi R^4 / 2
    return s;
}

namespace {

// A spring kept from the last step, turned into the plane normal to n with
// its length kept (as the contact's tangential spring, contact_kernel.h).
Vector3d into_plane(const double* v, const Vector3d& n) {
    const Vector3d old(v[0], v[1], v[2]);
    const Vector3d in = old - old.dot(n) * n;
    const double len2 = in.squaredNorm();
    return len2 > 0 ? Vector3d(in * std::sqrt(old.squaredNorm() / len2)) : in;
}

void store(const Vector3d& a, double* v) {
    for (int d = 0; d < 3; ++d) v[d] = a[d];
}

}  // namespace

BondForce bond_force(const BondGeometry& g, const BondParams& p, double dt_s, BondState& st) {
    BondForce out;
    if (st.broken) return out;
    const Vector3d& n = g.normal;
    const BondSection sec = bond_section(p, g.radius_i_m, g.radius_j_m);
    const double kn = p.normal_stiffness_N_m3 * sec.area_m2, ks = p.shear_stiffness_N_m3 * sec.area_m2;
    // relative motion split along and across the bond
    const double vn = g.relative_velocity.dot(n);
    const Vector3d vt = g.relative_velocity - vn * n;
    const double wn = g.relative_angular_velocity.dot(n);
    const Vector3d wt = g.relative_angular_velocity - wn * n;
    // normal: F_n = k_n A (L0 - L) (compression > 0); its total form equals
    // P&C's increments summed (eq. 6) for a bond that formed unstressed
    const double fn_elastic = kn * (st.rest_distance_m - g.distance_m);
    // shear, bending, twist: increments on springs kept in the current plane (P&C eq. 6-7)
    const Vector3d us = into_plane(st.shear_m, n) + vt * dt_s;
    const Vector3d theta_s = into_plane(st.bend_rad, n) + wt * dt_s;
    const double theta_n = st.twist_rad + wn * dt_s;
    const Vector3d fs_elastic = -ks * us;
    const Vector3d m_bend = -p.normal_stiffness_N_m3 * sec.inertia_m4 * theta_s;  // M_s = -k_n I theta_s
    const double m_twist = -p.shear_stiffness_N_m3 * sec.polar_inertia_m4 * theta_n;  // M_n = -k_s J theta_n
    // peak stresses on the rim (P&C eq. 9): sigma = -F_n/A + |M_s| R / I, tau = |F_s|/A + |M_n| R / J
    out.tensile_stress_Pa = -fn_elastic / sec.area_m2 + m_bend.norm() * sec.radius_m / sec.inertia_m4;
    out.shear_stress_Pa = fs_elastic.norm() / sec.area_m2 + std::abs(m_twist) * sec.radius_m / sec.polar_inertia_m4;
    if (out.tensile_stress_Pa >= p.tensile_strength_Pa || out.shear_stress_Pa >= p.shear_strength_Pa) {
        st = BondState{st.i, st.j, st.rest_distance_m, {0, 0, 0}, {0, 0, 0}, 0, 1, 0};
        out.broke = true;
        out.tensile_stress_Pa = out.shear_stress_Pa = 0;
        return out;
    }
    store(us, st.shear_m);
    store(theta_s, st.bend_rad);
    st.twist_rad = theta_n;
    // dashpots beside the springs: eta = 2 zeta sqrt(m* k), k = k_per_area A
    const double sqrt_m = std::sqrt(g.effective_mass_kg);
    const double eta_n = 2 * p.damping_ratio * std::sqrt(kn) * sqrt_m;
    const double eta_s = 2 * p.damping_ratio * std::sqrt(ks) * sqrt_m;
    const Vector3d fs = fs_elastic - eta_s * vt;
    out.force_N = (fn_elastic - eta_n * vn) * n + fs;
    const Vector3d moment = m_bend + m_twist * n;
    // the shear force acts at each sphere's surface point on the bond's axis: -r (n x F_s) on each
    const Vector3d n_cross_fs = n.cross(fs);
    out.torque_i_Nm = -g.radius_i_m * n_cross_fs + moment;
    out.torque_j_Nm = -g.radius_j_m * n_cross_fs - moment;
    return out;
}

}  // namespace snowdem::solver
