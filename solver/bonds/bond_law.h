#pragma once
// The parallel bond of Potyondy & Cundall (2004, Int. J. Rock Mech. Min. Sci.
// 41:1329, §2.2): a cylinder of cement of radius R = lambda min(r_i, r_j)
// between two spheres, acting beside their contact. It carries a normal and a
// shear force and a bending and a twisting moment, each elastic with a
// stiffness per area, and breaks for good when the peak tensile or shear
// stress on its rim reaches the strength (their eq. 9). The law is pure:
// (geometry, parameters, state) -> force; the state is the bond's springs.
#include <Eigen/Core>

#include <cstdint>

namespace snowdem::solver {

/// A bond's material, the same for every bond of a bed (bond_params()).
struct BondParams {
    double normal_stiffness_N_m3 = 0;  ///< k_n per area, (N/m) per m^2
    double shear_stiffness_N_m3 = 0;   ///< k_s per area, (N/m) per m^2
    double tensile_strength_Pa = 0;    ///< sigma_c (Pa)
    double shear_strength_Pa = 0;      ///< tau_c (Pa)
    double radius_ratio = 0;           ///< lambda: bond radius / smaller sphere's radius; 0: no bonds
    double damping_ratio = 0;          ///< zeta of the bond's normal and shear dashpots
};

/// The section of a bond of radius R: A = pi R^2, I = pi R^4 / 4, J = 2 I
/// (Potyondy & Cundall 2004, eq. 5).
struct BondSection {
    double radius_m, area_m2, inertia_m4, polar_inertia_m4;
};
BondSection bond_section(const BondParams& p, double radius_i_m, double radius_j_m);

/// The geometry of one bonded pair this step, computed by the caller.
struct BondGeometry {
    Eigen::Vector3d normal;                    ///< unit, from j towards i
    double distance_m;                         ///< |x_i - x_j| (m)
    Eigen::Vector3d relative_velocity;         ///< contact-point velocity of i minus j's (m/s)
    Eigen::Vector3d relative_angular_velocity; ///< omega_i - omega_j (rad/s)
    double radius_i_m, radius_j_m;             ///< (m)
    double effective_mass_kg;                  ///< m* (kg)
};

/// A bond's springs, kept between steps; plain data (saved with the bed).
struct BondState {
    std::uint32_t i = 0, j = 0;          ///< particle indices, i < j
    double rest_distance_m = 0;          ///< |x_i - x_j| when the bond formed (m)
    double shear_m[3] = {0, 0, 0};       ///< shear displacement u_s of i relative to j (m)
    double bend_rad[3] = {0, 0, 0};      ///< bending rotation theta_s of i relative to j (rad)
    double twist_rad = 0;                ///< twist theta_n about the normal (rad)
    std::uint32_t broken = 0;            ///< 1: broken, for good
    std::uint32_t padding = 0;           ///< zero: a bond is the same bytes on disk every time
};

/// A bond's loads on i (j gets the opposite force and the moments below).
struct BondForce {
    Eigen::Vector3d force_N = Eigen::Vector3d::Zero();      ///< on i (N)
    Eigen::Vector3d torque_i_Nm = Eigen::Vector3d::Zero();  ///< on i about its centre (N m)
    Eigen::Vector3d torque_j_Nm = Eigen::Vector3d::Zero();  ///< on j about its centre (N m)
    double tensile_stress_Pa = 0;  ///< sigma_max on the rim, tension > 0 (Pa)
    double shear_stress_Pa = 0;    ///< tau_max on the rim (Pa)
    bool broke = false;            ///< the bond broke this step (its loads are then zero)
};

/// One step of a bond: the springs grow by this step's relative motion, the
/// loads follow, and a bond whose rim stress reaches a strength breaks (it
/// then carries nothing, now and after). A broken bond returns zero loads.
BondForce bond_force(const BondGeometry& g, const BondParams& p, double dt_s, BondState& state);

}  // namespace snowdem::solver
