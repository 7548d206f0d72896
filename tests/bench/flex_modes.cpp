// The default board's beam against the measured board (free-free modes:
// bending 16 / 37 / 65 Hz, torsion 30 / 54 / 86 Hz; Fuss et al. 2010), at
// three discretisations, with its profiles and the explicit step it needs
// against the DEM's step on the default snow, and each mode's damping ratio
// (measured: 0.3-0.6 % bending, 0.6-1 % torsion). A validation program, not a test:
//   flex_modes [ELEMENTS...]      (default: 15 30 60)
#include "service/cli/option_help.h"
#include "solver/board_run.h"
#include "solver/flex/beam_modes.h"
#include "solver/flex/beam_stability.h"
#include "solver/flex/board_beam.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <vector>

using namespace snowdem::solver;
using namespace snowdem::solver::flex;

int main(int argc, char** argv) {
    std::vector<int> meshes = {15, kDefaultBeamElements, 60};
    CLI::App app("the default board's beam modes against the measured board's, and its step", "flex_modes");
    snowdem::service::use_house_help(app);
    app.add_option("ELEMENTS", meshes, "beam elements of each discretisation")->check(snowdem::service::within(1, 10000));
    if (const auto code = snowdem::service::parse_command_line(app, argc, argv)) return *code;
    const BoardDesign design;
    const BeamProperties beam = board_beam(design);
    const BoardFlexShape shape = default_flex_shape();

    std::printf("default board: length %.3f m, mass %.3f kg, width %.3f m, contact points at +-%.3f m\n",
                design.length_m, design.board_mass_kg, design.width_m, design.effective_edge_m / 2);
    std::printf("shape: EI_c %.1f N m^2, GJ_c %.1f N m^2, core tip depth %.3f, torsion tip depth %.3f, "
                "skin mass share %.2f, tip width floor %.2f\n",
                shape.centre_bending_stiffness_Nm2, shape.centre_torsional_stiffness_Nm2, shape.core_tip_depth_ratio,
                shape.torsion_tip_depth_ratio, shape.skin_mass_share, shape.tip_width_floor);
    std::printf("\n%8s %12s %12s %14s %16s\n", "x_m", "EI_Nm2", "GJ_Nm2", "mass_kg_m", "inertia_kg_m");
    for (const double x : {0.0, 0.15, 0.3, 0.45, 0.6, 0.675, 0.75})
        std::printf("%8.3f %12.2f %12.2f %14.4f %16.6f\n", x, beam.bending_stiffness_Nm2.at(x),
                    beam.torsional_stiffness_Nm2.at(x), beam.mass_per_length_kg_m.at(x), beam.torsional_inertia_kg_m.at(x));

    const double measured_bending_Hz[3] = {16, 37, 65}, measured_torsion_Hz[3] = {30, 54, 86};
    for (const int elements : meshes) {
        const BeamSystem s = assemble_beam(beam, elements);
        const BeamFrequencies f = free_free_frequencies(s);
        // the rigid translation's kinetic energy: the assembled mass
        Eigen::VectorXd unit = Eigen::VectorXd::Zero(s.dofs());
        for (int i = 0; i < s.nodes(); ++i) unit[s.deflection_dof(i)] = 1;
        std::printf("\n%d elements (assembled mass %.6f kg)\n%-9s %5s %12s %12s %9s %10s\n", elements,
                    unit.dot(s.mass * unit), "mode", "n", "model_Hz", "measured_Hz", "diff_%",
                    "damping_%");
        // each mode's ratio from the damping matrix the stepper uses
        const BeamModalDamping zeta = free_free_damping_ratios(s, damping_matrix(s, board_damping(design, s)));
        for (int n = 0; n < 3; ++n)
            std::printf("%-9s %5d %12.2f %12.1f %+9.1f %10.2f\n", "bending", n + 1, f.bending_Hz[n],
                        measured_bending_Hz[n], 100 * (f.bending_Hz[n] / measured_bending_Hz[n] - 1),
                        100 * zeta.bending[n]);
        for (int n = 0; n < 3; ++n)
            std::printf("%-9s %5d %12.2f %12.1f %+9.1f %10.2f\n", "torsion", n + 1, f.torsion_Hz[n],
                        measured_torsion_Hz[n], 100 * (f.torsion_Hz[n] / measured_torsion_Hz[n] - 1),
                        100 * zeta.torsion[n]);
        const double omega_rad_s = highest_frequency_rad_s(s);
        const double dem_dt_s = choose_time_step(SnowParams{}, design, RunParams{});
        std::printf("highest frequency %.4g rad/s (dense %.4g), critical step %.4g s; DEM step %.4g s: %d sub-steps\n",
                    omega_rad_s, std::sqrt(beam_eigenvalues(s).maxCoeff()), critical_step_s(omega_rad_s), dem_dt_s,
                    beam_sub_steps(dem_dt_s, critical_step_s(omega_rad_s)));
    }
    return 0;
}
