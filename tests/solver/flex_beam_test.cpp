// The beam against closed forms: static deflections, free-free frequencies,
// energy without damping, the explicit step's limit, settling under damping.
#include "solver/flex/beam_modes.h"
#include "solver/flex/beam_stability.h"
#include "solver/flex/beam_static.h"
#include "solver/flex/beam_stepper.h"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace snowdem::solver::flex {
namespace {

constexpr double kLength_m = 1.5, kEI_Nm2 = 200, kGJ_Nm2 = 80, kMass_kg_m = 2.2, kInertia_kg_m = 0.0165;

BeamSystem uniform(int elements = kDefaultBeamElements) {
    return assemble_beam(uniform_beam(kLength_m, kEI_Nm2, kGJ_Nm2, kMass_kg_m, kInertia_kg_m), elements);
}

std::vector<int> clamped_at_first_node(const BeamSystem& s) { return {s.deflection_dof(0), s.slope_dof(0), s.twist_dof(0)}; }

// ---- static ------------------------------------------------------------------

// Hermite elements hold the exact cubic between nodal loads: the closed form
// to rounding at any mesh; 1 % is the brief's bound
TEST(FlexBeam, CantileverTipDeflectionIsPL3Over3EI) {
    for (const int elements : {10, kDefaultBeamElements}) {
        const BeamSystem s = uniform(elements);
        const int tip = s.nodes() - 1;
        Eigen::VectorXd f = Eigen::VectorXd::Zero(s.dofs());
        f[s.deflection_dof(tip)] = 10.0;   // N
        f[s.twist_dof(tip)] = 2.0;         // N m
        const Eigen::VectorXd u = solve_static(s, f, clamped_at_first_node(s));
        const double w_exact = 10.0 * std::pow(kLength_m, 3) / (3 * kEI_Nm2);
        const double slope_exact = 10.0 * kLength_m * kLength_m / (2 * kEI_Nm2);
        EXPECT_NEAR(u[s.deflection_dof(tip)], w_exact, 0.01 * w_exact) << elements << " elements";
        EXPECT_NEAR(u[s.slope_dof(tip)], slope_exact, 0.01 * slope_exact) << elements << " elements";
        // linear twist elements are exact for a tip torque too: phi = T L / GJ
        EXPECT_NEAR(u[s.twist_dof(tip)], 2.0 * kLength_m / kGJ_Nm2, 0.01 * 2.0 * kLength_m / kGJ_Nm2);
    }
}

TEST(FlexBeam, ThreePointBendMidDeflectionIsPL3Over48EI) {
    const double w_exact = 50.0 * std::pow(kLength_m, 3) / (48 * kEI_Nm2);
    // an even mesh puts the load on the middle node; an odd one inside an
    // element, where the consistent nodal loads stand for it
    for (const int elements : {kDefaultBeamElements, kDefaultBeamElements + 1}) {
        const BeamSystem s = uniform(elements);
        const int last = s.nodes() - 1;
        Eigen::VectorXd f = Eigen::VectorXd::Zero(s.dofs());
        add_point_load(s, 0.0, 50.0, 0.0, f);
        const Eigen::VectorXd u =
            solve_static(s, f, {s.deflection_dof(0), s.deflection_dof(last), s.twist_dof(0), s.twist_dof(last)});
        EXPECT_NEAR(beam_point(s, u, 0.0).deflection_m, w_exact, 0.01 * w_exact) << elements << " elements";
        // symmetric: no slope at the middle
        EXPECT_NEAR(beam_point(s, u, 0.0).slope, 0.0, 1e-9);
    }
}

// EI falling linearly from 300 to 100 N m^2 root to tip: the tip deflection
// under P by the unit-load method, w = int_0^L P (L - s)^2 / EI(s) ds
// (Simpson, 20 000 panels), against two meshes
TEST(FlexBeam, TaperedCantileverConvergesOnTheUnitLoadIntegral) {
    BeamProperties p = uniform_beam(kLength_m, kEI_Nm2, kGJ_Nm2, kMass_kg_m, kInertia_kg_m);
    p.bending_stiffness_Nm2 = {{-kLength_m / 2, kLength_m / 2}, {300.0, 100.0}};
    const double ei_root = 300, ei_tip = 100, load_N = 10;
    const int panels = 20000;
    double w_exact = 0;
    for (int k = 0; k <= panels; ++k) {
        const double s = kLength_m * k / panels;
        const double weight = (k == 0 || k == panels) ? 1 : (k % 2 ? 4 : 2);
        w_exact += weight * load_N * (kLength_m - s) * (kLength_m - s) / (ei_root + (ei_tip - ei_root) * s / kLength_m);
    }
    w_exact *= kLength_m / panels / 3;
    double error[2];
    const int meshes[2] = {10, kDefaultBeamElements};
    for (int m = 0; m < 2; ++m) {
        const BeamSystem s = assemble_beam(p, meshes[m]);
        Eigen::VectorXd f = Eigen::VectorXd::Zero(s.dofs());
        f[s.deflection_dof(s.nodes() - 1)] = load_N;
        const Eigen::VectorXd u = solve_static(s, f, clamped_at_first_node(s));
        error[m] = std::abs(u[s.deflection_dof(s.nodes() - 1)] / w_exact - 1);
    }
    EXPECT_LT(error[1], 0.01);
    EXPECT_LT(error[1], error[0]) << "no convergence: " << error[0] << " -> " << error[1];
}

TEST(FlexBeam, StaticSolveRefusesAFreeBeam) {
    const BeamSystem s = uniform(10);
    EXPECT_THROW(solve_static(s, Eigen::VectorXd::Zero(s.dofs()), {}), std::invalid_argument);
}

// ---- free-free frequencies ------------------------------------------------------

// f_n = (beta_n L)^2 / (2 pi L^2) sqrt(EI / rho A), beta_n L the roots of
// cos(bL) cosh(bL) = 1
TEST(FlexBeam, FreeFreeBendingFrequenciesMatchTheBetaLRoots) {
    const double beta_l[3] = {4.7300408, 7.8532046, 10.9956078};
    double coarse_error = 0;
    for (const int elements : {8, kDefaultBeamElements}) {
        const BeamFrequencies f = free_free_frequencies(uniform(elements));
        ASSERT_EQ(f.bending_Hz.size(), 3u);
        for (int n = 0; n < 3; ++n) {
            const double exact = beta_l[n] * beta_l[n] / (2 * std::numbers::pi * kLength_m * kLength_m) *
                                 std::sqrt(kEI_Nm2 / kMass_kg_m);
            const double error = std::abs(f.bending_Hz[n] / exact - 1);
            if (elements == kDefaultBeamElements) {
                EXPECT_LT(error, 0.02) << "mode " << n + 1;
                // Hermite elements converge as h^4: 8 -> 30 elements cuts the error ~200x
                if (n == 2) {
                    EXPECT_LT(error, coarse_error / 50) << coarse_error << " -> " << error;
                }
            } else if (n == 2) {
                coarse_error = error;
            }
        }
    }
}

// f_n = n / (2 L) sqrt(GJ / rho J)
TEST(FlexBeam, FreeFreeTorsionFrequenciesAreNPiOverL) {
    double coarse_error = 0;
    for (const int elements : {15, kDefaultBeamElements}) {
        const BeamFrequencies f = free_free_frequencies(uniform(elements));
        ASSERT_EQ(f.torsion_Hz.size(), 3u);
        for (int n = 1; n <= 3; ++n) {
            const double exact = n / (2 * kLength_m) * std::sqrt(kGJ_Nm2 / kInertia_kg_m);
            const double error = std::abs(f.torsion_Hz[n - 1] / exact - 1);
            if (elements == kDefaultBeamElements) {
                EXPECT_LT(error, 0.02) << "mode " << n;
                // linear elements converge as h^2: halving h cuts the error ~4x
                if (n == 3) {
                    EXPECT_LT(error, coarse_error / 3.5) << coarse_error << " -> " << error;
                }
            } else if (n == 3) {
                coarse_error = error;
            }
        }
    }
}

// ---- the explicit step -----------------------------------------------------------

TEST(FlexBeam, PowerIterationFindsTheHighestEigenvalueFromBelow) {
    for (const int elements : {10, kDefaultBeamElements}) {
        const BeamSystem s = uniform(elements);
        const double reference = std::sqrt(beam_eigenvalues(s).maxCoeff());
        const double estimate = highest_frequency_rad_s(s);
        EXPECT_LE(estimate, reference * (1 + 1e-9)) << elements << " elements";
        EXPECT_GE(estimate, reference * 0.995) << elements << " elements";
    }
}

// The largest energy seen over `steps` steps from rest at u0, relative to the
// initial: the velocity Verlet step conserves omega^2 x^2 + v^2 / (1 - (omega
// dt / 2)^2) in each mode, so started at rest the measured energy of a stable
// undamped run never exceeds the start's (to rounding); beyond omega dt = 2
// the top mode grows by more than 2x a step
double largest_energy_ratio(const BeamSystem& s, const Eigen::VectorXd& u0, double step_s, int steps,
                            const BeamDamping& damping = {}) {
    const BeamStepper stepper(s, damping, step_s);
    BeamState st{u0, Eigen::VectorXd::Zero(s.dofs())};
    const Eigen::VectorXd no_load = Eigen::VectorXd::Zero(s.dofs());
    const double e0 = strain_energy_J(s, u0);
    double largest = 1;
    for (int k = 0; k < steps; ++k) {
        stepper.step(st, no_load, 1);
        largest = std::max(largest, (strain_energy_J(s, st.u) + kinetic_energy_J(s, st.v)) / e0);
        if (!std::isfinite(largest)) return largest;
    }
    return largest;
}

Eigen::VectorXd random_shape(const BeamSystem& s) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> spread(-1e-3, 1e-3);
    Eigen::VectorXd u(s.dofs());
    for (int d = 0; d < s.dofs(); ++d) u[d] = spread(rng);
    return u;
}

// The chosen sub-step, and 0.99 of the estimated limit (which fails if the
// estimate were 1 % low), keep a run with every mode in it bounded; 1.1x
// the limit (which would pass if the estimate were 10 % high) diverges.
TEST(FlexBeam, StableBelowTheEstimatedLimitUnstableAbove) {
    for (const int elements : {10, kDefaultBeamElements}) {
        const BeamSystem s = uniform(elements);
        const double critical_s = critical_step_s(highest_frequency_rad_s(s));
        const Eigen::VectorXd u0 = random_shape(s);
        const double chosen_s = 1e-3 / beam_sub_steps(1e-3, critical_s);
        EXPECT_LE(chosen_s, kBeamStepSafety * critical_s);
        EXPECT_LE(largest_energy_ratio(s, u0, chosen_s, 4000), 1 + 1e-9) << elements << " elements";
        EXPECT_LE(largest_energy_ratio(s, u0, 0.99 * critical_s, 4000), 1 + 1e-9) << elements << " elements";
        EXPECT_GT(largest_energy_ratio(s, u0, 1.1 * critical_s, 4000), 1e6) << elements << " elements";
    }
}

// Damping taken centrally leaves the limit where it was: zeta 0.5 at 16 Hz
// is zeta ~ 10^3 at the top mode, where a damping force taken at the step's
// start would cap the step at ~2 / (omega_max * 2 zeta_max) (it would diverge
// at 0.99 of the limit); the damped run only loses energy
TEST(FlexBeam, HeavyDampingLeavesTheStepLimitInPlace) {
    const BeamSystem s = uniform();
    const double critical_s = critical_step_s(highest_frequency_rad_s(s));
    const BeamDamping heavy{0.5, 16.0, 0.5, 30.0};
    EXPECT_LE(largest_energy_ratio(s, random_shape(s), 0.99 * critical_s, 4000, heavy), 1 + 1e-9);
    // and Rayleigh, its mass part as heavy
    const BeamDamping heavy_rayleigh{0.5, 16.0, 0.5, 30.0, 100.0, 90.0};
    EXPECT_LE(largest_energy_ratio(s, random_shape(s), 0.99 * critical_s, 4000, heavy_rayleigh), 1 + 1e-9);
}

// A smooth bend and twist that leave the free ends free of moment, shear and
// torque (w'' = (x^2 - a^2)^2, phi' = cos(pi x / L)), free-free, undamped: the
// energy within 0.1 % over 1 s at the chosen sub-step; the deviation falls
// as dt^2 (halving the step cuts it ~4x)
TEST(FlexBeam, EnergyConservedWithoutDampingOverOneSecond) {
    const BeamSystem s = uniform();
    Eigen::VectorXd u0 = Eigen::VectorXd::Zero(s.dofs());
    const double a = kLength_m / 2, scale = 0.01 / std::pow(a, 6);  // ~1 cm at the tips
    for (int i = 0; i < s.nodes(); ++i) {
        const double x = s.node_x_m[i], x2 = x * x, a2 = a * a;
        u0[s.deflection_dof(i)] = scale * (x2 * x2 * x2 / 30 - a2 * x2 * x2 / 6 + a2 * a2 * x2 / 2);
        u0[s.slope_dof(i)] = scale * (x2 * x2 * x / 5 - 2 * a2 * x2 * x / 3 + a2 * a2 * x);
        u0[s.twist_dof(i)] = 0.05 * std::sin(std::numbers::pi * x / kLength_m);
    }
    const double e0 = strain_energy_J(s, u0);
    const double chosen_s = 1e-3 / beam_sub_steps(1e-3, critical_step_s(highest_frequency_rad_s(s)));
    // the largest deviation over `duration_s`, looked at every 4th step
    const auto deviation = [&](double step_s, double duration_s) {
        const BeamStepper stepper(s, BeamDamping{}, step_s);
        BeamState st{u0, Eigen::VectorXd::Zero(s.dofs())};
        const Eigen::VectorXd no_load = Eigen::VectorXd::Zero(s.dofs());
        double worst = 0;
        for (long n = 0; n < std::lround(duration_s / step_s) / 4; ++n) {
            stepper.step(st, no_load, 4);
            worst = std::max(worst, std::abs(strain_energy_J(s, st.u) + kinetic_energy_J(s, st.v) - e0) / e0);
        }
        return worst;
    };
    const double over_one_second = deviation(chosen_s, 1.0);
    EXPECT_LT(over_one_second, 1e-3);
    // the first bending period (~0.1 s) twice over: the order from a shorter run
    const double coarse = deviation(chosen_s, 0.2), fine = deviation(chosen_s / 2, 0.2);
    EXPECT_GT(coarse, 0.0);
    EXPECT_LT(fine, coarse / 3) << coarse << " -> " << fine;
}

// A cantilever under a constant tip load with damping (zeta 0.5 at its first
// mode, 3.516 / (2 pi L^2) sqrt(EI / rho A)) comes to rest on the static solution
TEST(FlexBeam, DampedCantileverSettlesOnTheStaticDeflection) {
    BeamSystem s = uniform(10);
    const std::vector<int> clamp = clamped_at_first_node(s);
    fix_dofs(s, clamp);
    Eigen::VectorXd f = Eigen::VectorXd::Zero(s.dofs());
    f[s.deflection_dof(s.nodes() - 1)] = 10.0;
    f[s.twist_dof(s.nodes() - 1)] = 2.0;
    const Eigen::VectorXd u_static = solve_static(s, f, clamp);
    const double f1_Hz = 3.516 / (2 * std::numbers::pi * kLength_m * kLength_m) * std::sqrt(kEI_Nm2 / kMass_kg_m);
    const double t1_Hz = 1 / (4 * kLength_m) * std::sqrt(kGJ_Nm2 / kInertia_kg_m);
    const BeamDamping damping{0.5, f1_Hz, 0.5, t1_Hz};
    const double step_s = 0.9 * critical_step_s(highest_frequency_rad_s(s));
    const BeamStepper stepper(s, damping, step_s);
    BeamState st = beam_at_rest(s);
    // e^(-zeta omega_1 t) below 1e-5 after 2 s
    stepper.step(st, f, static_cast<int>(2.0 / step_s));
    EXPECT_LT((st.u - u_static).norm(), 1e-4 * u_static.norm());
    for (const int d : clamp) EXPECT_EQ(st.u[d], 0.0);
}

// The first bending mode and the first twist mode, each alone, decay as
// exp(-2 zeta omega t) in energy with the set zeta (its reference frequency
// at the mode's); over whole periods the in-cycle ripple of the loss cancels
TEST(FlexBeam, FirstModesDecayAtTheSetDampingRatio) {
    const BeamSystem s = uniform();
    const int nb = s.bending_dofs(), nt = s.nodes();
    const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> bending(s.stiffness.topLeftCorner(nb, nb),
                                                                            s.mass.topLeftCorner(nb, nb));
    const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> twist(s.stiffness.bottomRightCorner(nt, nt),
                                                                          s.mass.bottomRightCorner(nt, nt));
    // the first elastic modes: after the two rigid ones in bending, the one in twist
    const double bending_rad_s = std::sqrt(bending.eigenvalues()[2]), twist_rad_s = std::sqrt(twist.eigenvalues()[1]);
    const double step_s = 1e-3 / beam_sub_steps(1e-3, critical_step_s(highest_frequency_rad_s(s)));
    const BeamDamping damping{0.005, bending_rad_s / (2 * std::numbers::pi), 0.008, twist_rad_s / (2 * std::numbers::pi)};
    const BeamStepper stepper(s, damping, step_s);
    struct Case {
        Eigen::VectorXd shape;
        double omega_rad_s, zeta;
    };
    Eigen::VectorXd bend_shape = Eigen::VectorXd::Zero(s.dofs()), twist_shape = Eigen::VectorXd::Zero(s.dofs());
    bend_shape.head(nb) = 0.01 * bending.eigenvectors().col(2).normalized();
    twist_shape.tail(nt) = 0.05 * twist.eigenvectors().col(1).normalized();
    for (const Case& c : {Case{bend_shape, bending_rad_s, 0.005}, Case{twist_shape, twist_rad_s, 0.008}}) {
        BeamState st{c.shape, Eigen::VectorXd::Zero(s.dofs())};
        const double e0 = strain_energy_J(s, st.u);
        const int steps = static_cast<int>(std::lround(10 * 2 * std::numbers::pi / c.omega_rad_s / step_s));  // 10 periods
        stepper.step(st, Eigen::VectorXd::Zero(s.dofs()), steps);
        const double e = strain_energy_J(s, st.u) + kinetic_energy_J(s, st.v);
        const double zeta = -std::log(e / e0) / (2 * c.omega_rad_s * steps * step_s);
        EXPECT_NEAR(zeta, c.zeta, 0.01 * c.zeta) << "omega " << c.omega_rad_s << " rad/s";
    }
}

// Rayleigh: zeta at both frequencies (the first and third modes here), below
// it between them; a free beam's rigid motion (translation, pitch, roll)
// keeps its speed while the elastic modes decay
TEST(FlexBeam, RayleighDampingHoldsTheRatioAtBothModesAndSparesRigidMotion) {
    const BeamSystem s = uniform();
    const BeamFrequencies f = free_free_frequencies(s);
    const BeamDamping d{0.005, f.bending_Hz[0], 0.008, f.torsion_Hz[0], f.bending_Hz[2], f.torsion_Hz[2]};
    const BeamModalDamping zeta = free_free_damping_ratios(s, damping_matrix(s, d));
    EXPECT_NEAR(zeta.bending[0], 0.005, 1e-9);
    EXPECT_NEAR(zeta.bending[2], 0.005, 1e-9);
    EXPECT_LT(zeta.bending[1], 0.005);
    EXPECT_NEAR(zeta.torsion[0], 0.008, 1e-9);
    EXPECT_NEAR(zeta.torsion[2], 0.008, 1e-9);
    EXPECT_LT(zeta.torsion[1], 0.008);

    Eigen::VectorXd rigid = Eigen::VectorXd::Zero(s.dofs());
    for (int i = 0; i < s.nodes(); ++i) {
        rigid[s.deflection_dof(i)] = 0.3 + 0.2 * s.node_x_m[i];  // m/s: rising and pitching
        rigid[s.slope_dof(i)] = 0.2;                              // 1/s
        rigid[s.twist_dof(i)] = 1.5;                              // rad/s: rolling
    }
    const double step_s = 1e-3 / beam_sub_steps(1e-3, critical_step_s(highest_frequency_rad_s(s)));
    const BeamStepper stepper(s, d, step_s);
    BeamState st{Eigen::VectorXd::Zero(s.dofs()), rigid};
    stepper.step(st, Eigen::VectorXd::Zero(s.dofs()), 2000);
    // rounding only: the damping force on a rigid motion is zero to ~1e-12 of M v
    EXPECT_LT((st.v - rigid).norm(), 1e-9 * rigid.norm());
}

TEST(FlexBeam, CamberIsTheUnloadedBase) {
    BeamProperties p = uniform_beam(kLength_m, kEI_Nm2, kGJ_Nm2, kMass_kg_m, kInertia_kg_m);
    p.camber_m = {{-0.75, 0.0, 0.75}, {0.0, 0.004, 0.0}};
    const BeamSystem s = assemble_beam(p);
    const BeamPoint mid = beam_point(s, Eigen::VectorXd::Zero(s.dofs()), 0.0);
    EXPECT_DOUBLE_EQ(mid.base_height_m, 0.004);
    EXPECT_DOUBLE_EQ(beam_point(s, Eigen::VectorXd::Zero(s.dofs()), 0.375).base_height_m, 0.002);
}

TEST(FlexBeam, InvalidPropertiesAreRefusedWithTheirField) {
    BeamProperties p = uniform_beam(kLength_m, kEI_Nm2, kGJ_Nm2, kMass_kg_m, kInertia_kg_m);
    p.torsional_stiffness_Nm2.value = {-1.0};
    EXPECT_NE(check(p).find("torsional_stiffness_Nm2"), std::string::npos);
    p = uniform_beam(kLength_m, kEI_Nm2, kGJ_Nm2, kMass_kg_m, kInertia_kg_m);
    p.camber_m = {{0.1, 0.0}, {0.0, 0.0}};
    EXPECT_NE(check(p).find("camber_m"), std::string::npos);
    EXPECT_THROW(assemble_beam(p), std::invalid_argument);
}

}  // namespace
}  // namespace snowdem::solver::flex
