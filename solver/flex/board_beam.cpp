#include "board_beam.h"

#include "beam_modes.h"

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

namespace {

// The trapezoid integral of a table over its stations (exact for its linear
// interpolation) plus its end values held out to the beam's ends.
double integral(const ProfileTable& t, double half_m) {
    double total = t.value.front() * std::max(t.x_m.front() + half_m, 0.0) +
                   t.value.back() * std::max(half_m - t.x_m.back(), 0.0);
    for (std::size_t k = 1; k < t.x_m.size(); ++k)
        total += 0.5 * (t.value[k] + t.value[k - 1]) * (t.x_m[k] - t.x_m[k - 1]);
    return total;
}

}  // namespace

BeamProperties board_beam(const BoardDesign& design, const BoardFlexShape& shape) {
    const BoardFlex& given = design.flex;
    const double half_m = design.length_m / 2, contact = design.effective_edge_m / design.length_m;
    ProfileTable ei, gj, mass, width_m;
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
        for (ProfileTable* t : {&ei, &gj, &mass, &width_m}) t->x_m.push_back(x);
        ei.value.push_back(shape.centre_bending_stiffness_Nm2 * width * depth * depth);
        gj.value.push_back(shape.centre_torsional_stiffness_Nm2 * width * torsion_depth * torsion_depth);
        mass.value.push_back(width * (shape.skin_mass_share + (1 - shape.skin_mass_share) * depth));
        width_m.value.push_back(width * design.width_m);
    }
    const auto given_or = [](const ProfileTable& t, ProfileTable derived) { return t.x_m.empty() ? derived : t; };
    BeamProperties b;
    b.length_m = design.length_m;
    b.bending_stiffness_Nm2 = given_or(given.bending_stiffness_Nm2, std::move(ei));
    b.torsional_stiffness_Nm2 = given_or(given.torsional_stiffness_Nm2, std::move(gj));
    for (ProfileTable* t : {&b.bending_stiffness_Nm2, &b.torsional_stiffness_Nm2})
        for (double& v : t->value) v *= given.stiffness_scale;
    b.mass_per_length_kg_m = given_or(given.mass_distribution, std::move(mass));
    const double scale = design.board_mass_kg / integral(b.mass_per_length_kg_m, half_m);
    for (double& v : b.mass_per_length_kg_m.value) v *= scale;
    // the polar inertia where the mass and the width are tabulated
    std::vector<double> stations = b.mass_per_length_kg_m.x_m;
    stations.insert(stations.end(), width_m.x_m.begin(), width_m.x_m.end());
    std::sort(stations.begin(), stations.end());
    stations.erase(std::unique(stations.begin(), stations.end()), stations.end());
    for (const double x : stations) {
        const double w = width_m.at(x);
        b.torsional_inertia_kg_m.x_m.push_back(x);
        b.torsional_inertia_kg_m.value.push_back(b.mass_per_length_kg_m.at(x) *
                                                 (w * w + design.thickness_m * design.thickness_m) / 12);
    }
    b.camber_m = given.camber_m.x_m.empty() ? uniform_profile(0.0) : given.camber_m;
    return b;
}

BeamDamping board_damping(const BoardDesign& design, const BeamSystem& system) {
    const BeamFrequencies f = free_free_frequencies(system, 3);
    return {design.flex.bending_damping_ratio, f.bending_Hz.at(0), design.flex.torsion_damping_ratio, f.torsion_Hz.at(0),
            f.bending_Hz.at(2), f.torsion_Hz.at(2)};
}

}  // namespace snowdem::solver::flex
