#include "board_beam.h"

#include <algorithm>
#include <cmath>

namespace snowdem::solver::flex {

BoardFlexShape default_flex_shape() {
    BoardFlexShape s;
    s.centre_bending_stiffness_Nm2 = 230;
    s.centre_torsional_stiffness_Nm2 = 116;
    s.core_tip_depth_ratio = 0.4;
    s.torsion_tip_depth_ratio = 0.8;
    s.skin_mass_share = 0.5;
    s.tip_width_floor = 0.25;
    return s;
}

BeamProperties board_beam(const BoardDesign& design, const BoardFlexShape& shape) {
    const double half_m = design.length_m / 2, contact = design.effective_edge_m / design.length_m;
    BeamProperties b;
    b.length_m = design.length_m;
    ProfileTable ei, gj, mass, inertia;
    for (int k = 0; k < kBoardProfileStations; ++k) {
        // stations mirrored to the bit: s from the station's index
        const int from_centre = 2 * k - (kBoardProfileStations - 1);
        const double s = static_cast<double>(std::abs(from_centre)) / (kBoardProfileStations - 1);
        const double x = (from_centre < 0 ? -s : s) * half_m;
        const double r = std::min(s, contact) / contact;
        const double depth = 1 - (1 - shape.core_tip_depth_ratio) * r * r;
        const double torsion_depth = 1 - (1 - shape.torsion_tip_depth_ratio) * r * r;
        const double u = s > contact ? (s - contact) / (1 - contact) : 0.0;
        const double width = std::max(std::sqrt(std::max(1 - u * u, 0.0)), shape.tip_width_floor);
        const double m = width * (shape.skin_mass_share + (1 - shape.skin_mass_share) * depth);
        const double w_m = width * design.width_m;
        for (ProfileTable* t : {&ei, &gj, &mass, &inertia}) t->x_m.push_back(x);
        ei.value.push_back(shape.centre_bending_stiffness_Nm2 * width * depth * depth);
        gj.value.push_back(shape.centre_torsional_stiffness_Nm2 * width * torsion_depth * torsion_depth);
        mass.value.push_back(m);
        inertia.value.push_back(m * (w_m * w_m + design.thickness_m * design.thickness_m) / 12);
    }
    // scale the mass (and with it the inertia) to board_mass_kg: the
    // trapezoid integral, which is exact for the linear interpolation
    double total = 0;
    for (int k = 1; k < kBoardProfileStations; ++k)
        total += 0.5 * (mass.value[k] + mass.value[k - 1]) * (mass.x_m[k] - mass.x_m[k - 1]);
    for (double& v : mass.value) v *= design.board_mass_kg / total;
    for (double& v : inertia.value) v *= design.board_mass_kg / total;
    b.bending_stiffness_Nm2 = std::move(ei);
    b.torsional_stiffness_Nm2 = std::move(gj);
    b.mass_per_length_kg_m = std::move(mass);
    b.torsional_inertia_kg_m = std::move(inertia);
    b.camber_m = uniform_profile(0.0);
    return b;
}

}  // namespace snowdem::solver::flex
