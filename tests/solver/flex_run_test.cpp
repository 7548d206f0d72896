// A flexible board in a run: on two supports under the rider it bends as
// the static beam says, made stiff it follows the rigid board, and its bits
// do not depend on the threads.
#include "solver/board_run.h"
#include "solver/flex/beam_static.h"
#include "solver/flex/board_beam.h"
#include "solver/flex/rigid_modes.h"
#include "solver/snow_bed.h"
#include "solver/time_step.h"
#include "tests/solver/test_beds.h"

#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>

namespace snowdem {
namespace {

// Two rows of fixed 20 mm spheres across the board's width, their tops
// level at z = 0, at the board's contact points x0 +- a on a level bed.
solver::SnowBed two_supports(double x0_m, double a_m, double width_m) {
    solver::SnowBed bed;
    bed.bed.slope_angle_rad = 0;
    bed.bed.length_m = 2 * x0_m;
    bed.bed.width_m = 1.0;
    const double d = bed.snow.particle_diameter_m;
    for (const double x : {x0_m - a_m, x0_m + a_m})
        for (double y = -width_m / 2 + d / 2; y < width_m / 2; y += d)
            bed.particles.add(x, y, -d / 2, d / 2, solver::sphere_mass(bed.snow, d), solver::kFixed);
    bed.surface_height_m = 0;
    bed.key = "two-supports";
    return bed;
}

// The default board on the supports at its contact points, at rest: the
// rider's weight at the bindings bends it between them by 9 cm. The rider
// bounces on the board's spring at ~1.7 Hz, damped little by the board's own
// damping (its modal mass is a few kg against the rider's 60), so the beam is
// damped 90 % a mode here and the bend averaged over the last 0.5 s of 2 s
// (the bounce then ~3 mm). Against the static beam on point supports at the
// same stations with the same loads (the rider's half weight at each binding,
// the board's own weight distributed): the run's supports are spheres, so
// under a base tilted by s at the support the contact moves by r s (2 mm at
// s = 0.2, 0.3 % of a) and the bent surface is first order in s; 1 % covers
// them and the bounce's remainder.
TEST(FlexRun, BoardOnTwoSupportsBendsAsTheStaticBeam) {
    solver::Study study;
    study.snow.friction_board = 0;  // no axial force held at the supports
    study.run.duration_s = 2.0;
    study.run.torques.clear();
    study.run.initial_speed_m_s = 0;
    solver::BoardDesign board;
    board.flex.flexible = true;
    board.flex.bending_damping_ratio = 0.9;
    board.flex.torsion_damping_ratio = 0.9;
    const double x0 = 1.0, a = board.effective_edge_m / 2;
    const solver::SnowBed bed = two_supports(x0, a, board.width_m);
    study.bed = bed.bed;
    study.run.start_from_uphill_m = x0;
    using namespace solver::flex;
    const BeamSystem system = assemble_beam(board_beam(board), board.flex.elements);
    const double g = 9.81;
    Eigen::VectorXd loads = -g * (system.mass * rigid_modes(system).col(0));  // the board's weight
    for (const double x : {-board.stance_width_m / 2, board.stance_width_m / 2})
        add_point_load(system, x, -0.5 * board.rider_mass_kg * g, 0, loads);
    std::vector<int> fixed;
    for (int i = 0; i < system.nodes(); ++i)
        if (std::abs(std::abs(system.node_x_m[i]) - a) < 1e-9) fixed.push_back(system.deflection_dof(i)), fixed.push_back(system.twist_dof(i));
    ASSERT_EQ(fixed.size(), 4u);  // the supports fall on nodes
    const double expected_m = beam_point(system, solve_static(system, loads, fixed), 0.0).deflection_m;
    ASSERT_LT(expected_m, -0.01);  // the rider bends the board by more than a centimetre
    // at the default step (2 beam sub-steps) and at half of it (1)
    for (const double dt_fraction : {20.0, 40.0}) {
        study.run.dt_s = solver::shortest_contact_time(study.snow) / dt_fraction;
        const solver::RunRecord r = solver::run_board(study, board, bed, 0);
        double bend_m = 0;
        int n = 0;
        for (const auto& s : r.samples)
            if (s.t_s > 1.5) bend_m += s.bend_m, ++n;
        bend_m /= n;
        std::printf("dt = t_c/%.0f: mean bend %.5f m, the static beam's %.5f m\n", dt_fraction, bend_m, expected_m);
        EXPECT_NEAR(bend_m, expected_m, 0.01 * std::abs(expected_m)) << "dt = t_c/" << dt_fraction;
        EXPECT_NEAR(r.samples.back().twist_rad, 0, 1e-4) << "dt = t_c/" << dt_fraction;  // symmetric: no twist
    }
}

// Largest distance between two runs' board centres over their samples (m).
double largest_gap_m(const solver::RunRecord& a, const solver::RunRecord& b) {
    double gap = 0;
    for (std::size_t k = 0; k < std::min(a.samples.size(), b.samples.size()); ++k)
        gap = std::max(gap, (a.samples[k].position_m - b.samples[k].position_m).norm());
    return gap;
}

// The rigid board is the stiff limit: the paper's edging and steering on
// a layer of loose spheres over 0.1 s, the board 100 times stiffer than the
// default against the rigid one. The centres' largest
// gap over the run falls with the board's compliance: within 0.1 mm (a
// two-hundredth of a sphere) for the stiff board, more than ten times that
// for the default one, which bends by millimetres.
TEST(FlexRun, StiffBoardFollowsTheRigidBoard) {
    const solver::SnowBed bed = test::loose_layer_bed(1.7, 0.45);
    solver::Study study;
    study.snow = bed.snow;
    study.bed = bed.bed;
    study.run.duration_s = 0.1;
    study.run.start_from_uphill_m = 0.8;
    solver::BoardDesign rigid;
    const solver::RunRecord base = solver::run_board(study, rigid, bed, 0);
    solver::BoardDesign stiff = rigid, soft = rigid;
    stiff.flex.flexible = soft.flex.flexible = true;
    stiff.flex.stiffness_scale = 100;
    const solver::RunRecord stiff_run = solver::run_board(study, stiff, bed, 0);
    const solver::RunRecord soft_run = solver::run_board(study, soft, bed, 0);
    const double stiff_m = largest_gap_m(base, stiff_run), soft_m = largest_gap_m(base, soft_run);
    double stiff_bend_m = 0, soft_bend_m = 0;
    for (std::size_t k = 0; k < stiff_run.samples.size(); ++k) {
        stiff_bend_m = std::max(stiff_bend_m, std::abs(stiff_run.samples[k].bend_m));
        soft_bend_m = std::max(soft_bend_m, std::abs(soft_run.samples[k].bend_m));
    }
    std::printf("largest gap to the rigid board over %.2f s: stiff %.3g m, default %.3g m; largest |bend| %.3g m, %.3g m\n",
                study.run.duration_s, stiff_m, soft_m, stiff_bend_m, soft_bend_m);
    EXPECT_GT(base.samples.back().contacts, 50);
    EXPECT_GT(soft_bend_m, 1e-3);  // the default board bends by millimetres
    EXPECT_LT(stiff_m, 1e-4);
    EXPECT_GT(soft_m, 10 * stiff_m);
}

// a flexible board's run gives the same bits on one thread and on two (the
// beam is stepped and loaded by one thread, in the candidates' order)
TEST(FlexRun, ThreadCountChangesNoBit) {
    const solver::SnowBed bed = test::loose_layer_bed(1.7, 0.45);
    solver::Study study;
    study.bed = bed.bed;
    study.run.duration_s = 0.03;
    study.run.start_from_uphill_m = 0.8;
    solver::BoardDesign board;
    board.flex.flexible = true;
    const int before = omp_get_max_threads();
    omp_set_num_threads(1);
    const solver::RunRecord one = solver::run_board(study, board, bed, 0);
    omp_set_num_threads(2);
    const solver::RunRecord two = solver::run_board(study, board, bed, 0);
    omp_set_num_threads(before);
    ASSERT_EQ(one.samples.size(), two.samples.size());
    EXPECT_NE(one.samples.back().bend_m, 0.0);
    for (std::size_t k = 0; k < one.samples.size(); ++k) {
        ASSERT_EQ(one.samples[k].position_m, two.samples[k].position_m) << k;
        ASSERT_EQ(one.samples[k].bend_m, two.samples[k].bend_m) << k;
    }
}

}  // namespace
}  // namespace snowdem
