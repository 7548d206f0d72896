#pragma once
// A board's beam from its design: stiffness and mass profiles along the
// length of a sandwich board whose core thins from the centre to the contact
// points, scaled so that the free-free modes of the default board (1.5 m,
// 3.3 kg) fall near the measured ones (bending 16 / 37 / 65 Hz, torsion
// 30 / 54 / 86 Hz: two boards under free-free conditions, laser vibrometer;
// Fuss, Cazzolato, Shepherd & Harding 2010, The Engineering of Sport 8,
// pp. 2863-2867). tests/bench/flex_modes prints the default's modes.
#include "beam_properties.h"
#include "beam_stepper.h"
#include "beam_system.h"
#include "solver/scenario.h"

namespace snowdem::solver::flex {

/// The profiles' shape. With s = |x| / (L/2) and s_c = L_e / L (the contact
/// points), a depth tapering from the centre to the contact points with tip
/// ratio delta is
///   d(s; delta) = 1 - (1 - delta) (min(s, s_c) / s_c)^2,
/// the width relative to the contact points' b(s) = 1 to s_c, then the round
/// tip's sqrt(1 - u^2), u = (s - s_c) / (1 - s_c), no less than tip_width_floor.
/// A sandwich's stiffness goes as b d^2 (thin skins a depth d apart):
///   EI = EI_c b d(s; core)^2,  GJ = GJ_c b d(s; torsion)^2,
/// its mass per length as b (skin_mass_share + (1 - skin_mass_share) d(s; core)),
/// and the polar inertia per length is m' (w^2 + t^2) / 12. The two tapers
/// are fitted apart: one depth for both puts the third torsion mode ~10 %
/// low and the third bending ~12 % high (a board's torsional layup is not
/// its core alone).
struct BoardFlexShape {
    double centre_bending_stiffness_Nm2 = 0;    ///< EI_c at the centre (N m^2)
    double centre_torsional_stiffness_Nm2 = 0;  ///< GJ_c at the centre (N m^2)
    double core_tip_depth_ratio = 0;     ///< the core's depth at the contact points over the centre's: EI and mass (1)
    double torsion_tip_depth_ratio = 0;  ///< the same for the torsional stiffness's taper (1)
    double skin_mass_share = 0;   ///< the skins', base's and edges' share of the centre's mass per length (1)
    double tip_width_floor = 0;   ///< the least relative width the tips' stiffness and mass keep (1)
};

/// The shape whose default board's modes come near the measured ones.
BoardFlexShape default_flex_shape();

/// Stations along the length the profiles are tabulated at: every L/40 (41).
inline constexpr int kBoardProfileStations = 41;

/// The beam of `design`: the profiles design.flex gives, the others derived
/// with `shape` from its length, width, thickness and contact points; EI and
/// GJ times flex.stiffness_scale; the mass per length scaled to integrate to
/// board_mass_kg, the polar inertia per length m' (w^2 + t^2) / 12 with the
/// derived width; flat unless flex.camber_m is given. The sidecut does not
/// enter: boards that differ only in it flex alike (as they share mass and inertia).
BeamProperties board_beam(const BoardDesign& design, const BoardFlexShape& shape = default_flex_shape());

/// The design's damping: flex's ratios at the first and the third free-free
/// bending and torsion modes of `system`, Rayleigh (rigid motion undamped),
/// so the second mode's ratio is a little below and the higher modes' grow
/// with frequency (the defaults, 0.45 % and 0.8 %, are the middles of the
/// measured ranges, 0.3-0.6 % and 0.6-1 %, Fuss et al. 2010).
BeamDamping board_damping(const BoardDesign& design, const BeamSystem& system);

}  // namespace snowdem::solver::flex
