#include "run_sweep.h"

#include <algorithm>

namespace snowdem::solver {

std::span<const RunSweepField> run_sweep_fields() {
    // a short table on purpose: the parameters whose effect on a turn a
    // designer asks about, plus the numerical ones a convergence check sweeps
    static const RunSweepField fields[] = {
        {"run.initial_speed_m_s", "m/s", [](RunParams& r) -> double& { return r.initial_speed_m_s; }},
        {"run.duration_s", "s", [](RunParams& r) -> double& { return r.duration_s; }},
        {"run.dt_s", "s", [](RunParams& r) -> double& { return r.dt_s; }},
        {"run.start_from_uphill_m", "m", [](RunParams& r) -> double& { return r.start_from_uphill_m; }},
        {"run.edge_control.target_edge_angle_deg", "deg",
         [](RunParams& r) -> double& { return r.edge_control.target_edge_angle_deg; }},
        {"run.edge_control.stiffness_Nm_per_rad", "N m/rad",
         [](RunParams& r) -> double& { return r.edge_control.stiffness_Nm_per_rad; }},
    };
    return fields;
}

const RunSweepField* find_run_sweep_field(std::string_view field) {
    const auto fields = run_sweep_fields();
    const auto it = std::find_if(fields.begin(), fields.end(), [&](const RunSweepField& f) { return f.field == field; });
    return it == fields.end() ? nullptr : &*it;
}

RunParams run_of_board(const Study& study, std::size_t board_index) {
    RunParams run = study.run;
    const RunSweepField* field = find_run_sweep_field(study.sweep.field);
    if (field && board_index < study.sweep.values.size()) field->member(run) = study.sweep.values[board_index];
    return run;
}

std::string sweep_axis_label(const SweepParams& sweep) {
    const RunSweepField* field = find_run_sweep_field(sweep.field);
    return field ? sweep.field + " (" + std::string(field->unit) + ")" : sweep.field;
}

}  // namespace snowdem::solver
