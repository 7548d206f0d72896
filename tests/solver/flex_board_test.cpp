// The default board's beam: its first modes against the measured board's,
// its mass against the design's, its profiles' shape.
#include "solver/flex/beam_modes.h"
#include "solver/flex/board_beam.h"

#include <gtest/gtest.h>

#include <cmath>

namespace snowdem::solver::flex {
namespace {

// Fuss et al. 2010 measured 16 Hz (first bending) and 30 Hz (first torsion)
// free-free on two boards, the second's torsion 10 % higher: +-10 % is the
// spread between measured boards
TEST(FlexBoard, DefaultFirstModesAreTheMeasuredBoardsWithinTenPercent) {
    const BeamFrequencies f = free_free_frequencies(assemble_beam(board_beam(BoardDesign{})));
    ASSERT_EQ(f.bending_Hz.size(), 3u);
    ASSERT_EQ(f.torsion_Hz.size(), 3u);
    EXPECT_NEAR(f.bending_Hz[0], 16.0, 1.6);
    EXPECT_NEAR(f.torsion_Hz[0], 30.0, 3.0);
}

// the profiles integrate to board_mass_kg; the elements' quadrature of the
// tabulated profile, whose stations fall inside elements, is exact to ~1e-4
TEST(FlexBoard, AssembledMassIsTheDesignsMass) {
    BoardDesign design;
    design.board_mass_kg = 4.1;
    const BeamSystem s = assemble_beam(board_beam(design));
    Eigen::VectorXd translation = Eigen::VectorXd::Zero(s.dofs());
    for (int i = 0; i < s.nodes(); ++i) translation[s.deflection_dof(i)] = 1;
    EXPECT_NEAR(translation.dot(s.mass * translation), 4.1, 4.1e-3);
}

TEST(FlexBoard, ProfilesAreSymmetricAndTaperToTheTips) {
    const BoardDesign design;
    const BeamProperties b = board_beam(design);
    double last_ei = INFINITY, last_gj = INFINITY, last_inertia = INFINITY;
    for (double x = 0; x <= design.length_m / 2 + 1e-12; x += design.length_m / 40) {
        EXPECT_DOUBLE_EQ(b.bending_stiffness_Nm2.at(x), b.bending_stiffness_Nm2.at(-x)) << x;
        EXPECT_DOUBLE_EQ(b.torsional_stiffness_Nm2.at(x), b.torsional_stiffness_Nm2.at(-x)) << x;
        EXPECT_LE(b.bending_stiffness_Nm2.at(x), last_ei) << x;
        EXPECT_LE(b.torsional_stiffness_Nm2.at(x), last_gj) << x;
        EXPECT_LE(b.torsional_inertia_kg_m.at(x), last_inertia) << x;
        last_ei = b.bending_stiffness_Nm2.at(x);
        last_gj = b.torsional_stiffness_Nm2.at(x);
        last_inertia = b.torsional_inertia_kg_m.at(x);
    }
    EXPECT_LT(last_ei, 0.1 * b.bending_stiffness_Nm2.at(0));
}

// boards that differ only in their sidecut flex alike (as they share mass and inertia)
TEST(FlexBoard, TheSidecutDoesNotChangeTheBeam) {
    BoardDesign straight, r10;
    r10.sidecut_radius_m = 10;
    const BeamProperties a = board_beam(straight), b = board_beam(r10);
    EXPECT_EQ(a.bending_stiffness_Nm2.value, b.bending_stiffness_Nm2.value);
    EXPECT_EQ(a.torsional_stiffness_Nm2.value, b.torsional_stiffness_Nm2.value);
    EXPECT_EQ(a.mass_per_length_kg_m.value, b.mass_per_length_kg_m.value);
    EXPECT_EQ(a.torsional_inertia_kg_m.value, b.torsional_inertia_kg_m.value);
}

// frequencies go as sqrt(stiffness): ten times the stiffness, sqrt(10) the modes
TEST(FlexBoard, TenTimesStifferRaisesTheModesBySqrtTen) {
    BoardFlexShape stiff = default_flex_shape();
    stiff.centre_bending_stiffness_Nm2 *= 10;
    stiff.centre_torsional_stiffness_Nm2 *= 10;
    const BeamFrequencies base = free_free_frequencies(assemble_beam(board_beam(BoardDesign{})));
    const BeamFrequencies tenfold = free_free_frequencies(assemble_beam(board_beam(BoardDesign{}, stiff)));
    for (int n = 0; n < 3; ++n) {
        EXPECT_NEAR(tenfold.bending_Hz[n] / base.bending_Hz[n], std::sqrt(10.0), 1e-9);
        EXPECT_NEAR(tenfold.torsion_Hz[n] / base.torsion_Hz[n], std::sqrt(10.0), 1e-9);
    }
}

// the design's own profiles replace the derived ones; the scale multiplies
// both stiffnesses; a mass distribution is scaled to board_mass_kg
TEST(FlexBoard, GivenProfilesReplaceTheDerivedOnes) {
    BoardDesign design;
    design.flex.bending_stiffness_Nm2 = {{-0.5, 0.5}, {100.0, 300.0}};
    design.flex.mass_distribution = uniform_profile(7.0);
    design.flex.camber_m = {{-0.6, 0.0, 0.6}, {0.0, 0.005, 0.0}};
    design.flex.stiffness_scale = 2;
    const BeamProperties derived = board_beam(BoardDesign{});
    const BeamProperties b = board_beam(design);
    EXPECT_DOUBLE_EQ(b.bending_stiffness_Nm2.at(0.0), 2 * 200.0);
    EXPECT_DOUBLE_EQ(b.bending_stiffness_Nm2.at(0.7), 2 * 300.0);
    EXPECT_DOUBLE_EQ(b.torsional_stiffness_Nm2.at(0.3), 2 * derived.torsional_stiffness_Nm2.at(0.3));
    EXPECT_DOUBLE_EQ(b.mass_per_length_kg_m.at(0.2), design.board_mass_kg / design.length_m);
    EXPECT_DOUBLE_EQ(b.camber_m.at(0.0), 0.005);
    // the polar inertia follows the given mass: uniform mass, the derived width
    EXPECT_NEAR(b.torsional_inertia_kg_m.at(0.0) / derived.torsional_inertia_kg_m.at(0.0),
                b.mass_per_length_kg_m.at(0.0) / derived.mass_per_length_kg_m.at(0.0), 1e-12);
}

// the design's ratios hold at the board's own first and third modes
TEST(FlexBoard, DampingRatiosHoldAtTheBoardsFirstAndThirdModes) {
    BoardDesign design;
    design.flex.bending_damping_ratio = 0.004;
    design.flex.torsion_damping_ratio = 0.009;
    const BeamSystem s = assemble_beam(board_beam(design));
    const BeamModalDamping zeta = free_free_damping_ratios(s, damping_matrix(s, board_damping(design, s)));
    for (const int n : {0, 2}) {
        EXPECT_NEAR(zeta.bending[n], 0.004, 1e-9) << "mode " << n + 1;
        EXPECT_NEAR(zeta.torsion[n], 0.009, 1e-9) << "mode " << n + 1;
    }
}

// the default damping keeps each of the first three modes in the measured
// ranges (Fuss et al. 2010: 0.3-0.6 % bending, 0.6-1 % torsion)
TEST(FlexBoard, DefaultDampingOfThreeModesIsInTheMeasuredRanges) {
    const BoardDesign design;
    const BeamSystem s = assemble_beam(board_beam(design));
    const BeamModalDamping zeta = free_free_damping_ratios(s, damping_matrix(s, board_damping(design, s)));
    for (int n = 0; n < 3; ++n) {
        EXPECT_GE(zeta.bending[n], 0.003) << "bending mode " << n + 1;
        EXPECT_LE(zeta.bending[n], 0.006) << "bending mode " << n + 1;
        EXPECT_GE(zeta.torsion[n], 0.006) << "torsion mode " << n + 1;
        EXPECT_LE(zeta.torsion[n], 0.010) << "torsion mode " << n + 1;
    }
}

}  // namespace
}  // namespace snowdem::solver::flex
