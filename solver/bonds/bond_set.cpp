#include "bond_set.h"

#include "../active_region.h"
#include "../contact_law.h"
#include "../neighbor_list.h"

#include <Eigen/Geometry>

#include <cmath>

namespace snowdem::solver {

using Eigen::Vector3d;
using V3CMap = Eigen::Map<const Vector3d>;

BondParams bond_params(const SnowParams& snow) {
    BondParams p;
    p.normal_stiffness_N_m3 = snow.bond_normal_stiffness_N_m3;
    p.shear_stiffness_N_m3 = snow.bond_shear_stiffness_N_m3;
    p.tensile_strength_Pa = snow.bond_tensile_strength_Pa;
    p.shear_strength_Pa = snow.bond_shear_strength_Pa;
    p.radius_ratio = snow.bond_radius_ratio;
    p.damping_ratio = damping_ratio_from_restitution(snow.restitution);
    return p;
}

std::vector<BondState> form_bonds(const Particles& p, double gap_m) {
    // every pair within r_i + r_j + skin is listed: a skin of the gap finds them all
    NeighborList nl;
    rebuild_neighbor_list(p, gap_m, nl);
    std::vector<BondState> out;
    for (std::uint32_t i = 0; i + 1 < nl.row_start.size(); ++i)
        for (std::uint32_t k = nl.row_start[i]; k < nl.row_start[i + 1]; ++k) {
            const std::uint32_t j = nl.neighbor[k];
            if (!pair_interacts(p.flag[i], p.flag[j])) continue;
            const double d = (V3CMap(&p.position_m[3 * i]) - V3CMap(&p.position_m[3 * j])).norm();
            if (d - p.radius_m[i] - p.radius_m[j] >= gap_m) continue;
            BondState b;
            b.i = i, b.j = j, b.rest_distance_m = d;
            out.push_back(b);
        }
    return out;  // rows ascending, neighbours sorted within a row: by (i, j)
}

long intact_count(const std::vector<BondState>& bonds) {
    long n = 0;
    for (const auto& b : bonds) n += b.broken == 0;
    return n;
}

void bond_loads(const BondParams& params, double dt_s, const Particles& p, const std::vector<double>& w,
                const std::vector<std::uint8_t>& awake, BondSet& set) {
    set.load.assign(6 * p.size(), 0.0);
    const bool some_asleep = !awake.empty();
    for (BondState& b : set.bonds) {
        if (b.broken) continue;
        const std::uint32_t i = b.i, j = b.j;
        if (some_asleep && awake[i] == kAsleep && awake[j] == kAsleep) continue;
        if (p.flag[i] == kLost || p.flag[j] == kLost) {
            b.broken = 1;
            ++set.broke_count;
            continue;
        }
        const Vector3d d = V3CMap(&p.position_m[3 * i]) - V3CMap(&p.position_m[3 * j]);
        BondGeometry g;
        g.distance_m = d.norm();
        g.normal = d / g.distance_m;
        g.radius_i_m = p.radius_m[i], g.radius_j_m = p.radius_m[j];
        const Vector3d wi = V3CMap(&p.angular_velocity_rad_s[3 * i]), wj = V3CMap(&p.angular_velocity_rad_s[3 * j]);
        // contact-point velocities: v_i + w_i x (-r_i n) minus v_j + w_j x (r_j n)
        g.relative_velocity = V3CMap(&p.velocity_m_s[3 * i]) + wi.cross(-g.radius_i_m * g.normal) -
                              V3CMap(&p.velocity_m_s[3 * j]) - wj.cross(g.radius_j_m * g.normal);
        g.relative_angular_velocity = wi - wj;
        g.effective_mass_kg = 1.0 / (w[i] + w[j]);
        const BondForce f = bond_force(g, params, dt_s, b);
        if (f.broke) {
            ++set.broke_count;
            continue;
        }
        double* li = &set.load[6 * i];
        double* lj = &set.load[6 * j];
        for (int c = 0; c < 3; ++c) {
            li[c] += f.force_N[c];
            lj[c] -= f.force_N[c];
            li[3 + c] += f.torque_i_Nm[c];
            lj[3 + c] += f.torque_j_Nm[c];
        }
    }
}

}  // namespace snowdem::solver
