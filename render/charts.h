#pragma once
// PNG charts of a study through gnuplot's pngcairo terminal: for each chart a
// data file and a script are written beside the PNG (so a chart can be
// re-made or restyled by hand: `gnuplot trajectory.gp`), then gnuplot runs.
#include "solver/run_record.h"
#include "solver/study.h"
#include "solver/sweep_response.h"

#include <filesystem>
#include <string>
#include <vector>

namespace snowdem::render {

struct ChartSettings {
    int width_px = 1280, height_px = 720;
    std::string font = "DejaVu Sans,13";
};

/// Writes, into dir (created):
///  - trajectory.png: centre paths of every run in the X-Y plane, relative to
///    the start (the paper's Fig. 3);
///  - lateral_force.png: F_Y (global) and f_y (board frame), 0.1 s averages
///    over time, two panels (Figs. 4 and 6);
///  - attack_angle.png: attack angle, 0.1 s averages over time (Fig. 5);
///  - pressure_profile.png, where a run has one: the contact force along the
///    board's length (RunRecord::pressure).
/// One colour per board, one dash pattern per bed. Returns the PNG paths in
/// that order. Throws std::runtime_error when gnuplot is missing or fails, and
/// std::invalid_argument when there is nothing to plot.
std::vector<std::filesystem::path> write_study_charts(const std::vector<solver::RunRecord>& runs,
                                                      const std::filesystem::path& dir,
                                                      const ChartSettings& settings = {});

/// Writes metrics.png into dir (created): per board, final Y, peak |F_Y| and
/// the attack angle, each as the mean with its interval over the beds as an
/// error bar (a bar spans the table's ci95). Returns its path; throws as
/// write_study_charts.
std::filesystem::path write_metrics_chart(const std::vector<solver::BoardStats>& table, const std::filesystem::path& dir,
                                          const ChartSettings& settings = {});

/// Writes sweep.png into dir (created): final Y, peak |F_Y| and the attack
/// angle against the swept field's value, each step's mean with its interval
/// as an error bar and the fitted line (a curve against the value when the fit
/// is against 1 / value), its slope and interval in the panel's title. Returns
/// its path; throws as write_study_charts, and std::invalid_argument without a sweep.
std::filesystem::path write_sweep_chart(const std::vector<solver::SweepResponse>& responses,
                                        const solver::SweepParams& sweep, const std::filesystem::path& dir,
                                        const ChartSettings& settings = {});

}  // namespace snowdem::render
