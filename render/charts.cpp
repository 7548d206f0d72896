#include "charts.h"

#include "process.h"

#include "solver/run_sweep.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace snowdem::render {

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;
// Colour-blind-safe qualitative palette (Okabe-Ito), one per board.
constexpr const char* kPalette[] = {"#0072B2", "#E69F00", "#009E73", "#D55E00",
                                    "#CC79A7", "#56B4E9", "#F0E442", "#000000"};

/// gnuplot single-quoted string: '' stands for one quote.
std::string quote_single(const std::string& s) {
    std::string out = "'";
    for (char c : s) out += (c == '\'') ? std::string("''") : std::string(1, c);
    return out + "'";
}

/// gnuplot double-quoted string (backslash escapes).
std::string quote_double(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        out += c;
    }
    return out + "\"";
}

/// Colour per board name (in order of first appearance), dash per bed.
struct SeriesStyle {
    std::vector<std::string> colour, dash, title;
};

SeriesStyle styles(const std::vector<solver::RunRecord>& runs) {
    std::map<std::string, int> board_number;
    int beds = 0;
    for (const auto& r : runs) {
        board_number.emplace(r.board_name, int(board_number.size()));
        beds = std::max(beds, r.bed_index + 1);
    }
    SeriesStyle s;
    for (const auto& r : runs) {
        const int b = board_number[r.board_name];
        s.colour.push_back(kPalette[b % std::size(kPalette)]);
        s.dash.push_back(std::to_string(1 + r.bed_index % 5));
        s.title.push_back(beds > 1 ? r.board_name + ", bed " + std::to_string(r.bed_index + 1) : r.board_name);
    }
    return s;
}

std::ofstream open_for_writing(const std::filesystem::path& path) {
    std::ofstream out(path, std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + path.string());
    out.precision(9);
    return out;
}

std::string preamble(const ChartSettings& settings, const std::filesystem::path& png) {
    std::ostringstream gp;
    gp << "set terminal pngcairo size " << settings.width_px << "," << settings.height_px << " enhanced font "
       << quote_single(settings.font) << " linewidth 1.5\n"
       << "set output " << quote_single(png.string()) << "\n"
       << "set grid lc rgb '#d0d0d0' lw 0.8\n"
       << "set key outside right top box opaque\n"
       << "set border lw 1\n";
    return gp.str();
}

/// One `plot` clause per run over `data` (blocks by index).
std::string plot_clauses(const std::filesystem::path& data, const SeriesStyle& st, const std::string& columns,
                         const std::string& style, bool titles) {
    std::ostringstream gp;
    for (std::size_t i = 0; i < st.colour.size(); ++i) {
        gp << (i ? ", \\\n     " : "plot ") << (i ? "''" : quote_single(data.string())) << " index " << i
           << " using " << columns << " with " << style << " lc rgb '" << st.colour[i] << "' dt " << st.dash[i];
        if (titles)
            gp << " title " << quote_double(st.title[i]) << " noenhanced";
        else
            gp << " notitle";
    }
    gp << "\n";
    return gp.str();
}

std::filesystem::path run_gnuplot(const std::filesystem::path& script, const std::filesystem::path& png) {
    std::filesystem::remove(png);
    const ProcessResult r = run_process({"gnuplot", script.string()});
    if (r.exit_code != 0 || !std::filesystem::exists(png))
        throw std::runtime_error("gnuplot failed on " + script.string() + " (exit " + std::to_string(r.exit_code) +
                                 "): " + r.output);
    return png;
}

std::filesystem::path trajectory_chart(const std::vector<solver::RunRecord>& runs, const SeriesStyle& st,
                                       const std::filesystem::path& dir, const ChartSettings& settings) {
    const auto data = dir / "trajectory.dat", script = dir / "trajectory.gp", png = dir / "trajectory.png";
    {
        auto out = open_for_writing(data);
        for (std::size_t i = 0; i < runs.size(); ++i) {
            out << "# run " << i << " board " << runs[i].board_name << " bed " << runs[i].bed_index
                << "\n# t_s dX_m dY_m (from the start, global frame)\n";
            const auto& s = runs[i].samples;
            for (const auto& p : s)
                out << p.t_s << ' ' << p.position_m.x() - s.front().position_m.x() << ' '
                    << p.position_m.y() - s.front().position_m.y() << '\n';
            out << "\n\n";
        }
    }
    auto gp = open_for_writing(script);
    gp << preamble(settings, png)
       << "set title 'Board centre paths on the slope, X-Y plane (cf. paper Fig. 3)'\n"
       << "set xlabel 'X - X_0, down the slope (m)'\n"
       << "set ylabel 'Y - Y_0, across the slope (m)'\n"
       << "set xzeroaxis lt -1 lw 0.8\n"
       << plot_clauses(data, st, "2:3", "lines lw 2", true);
    gp.close();
    return run_gnuplot(script, png);
}

void write_averages(const std::vector<solver::RunRecord>& runs, const std::filesystem::path& data) {
    auto out = open_for_writing(data);
    for (std::size_t i = 0; i < runs.size(); ++i) {
        out << "# run " << i << " board " << runs[i].board_name << " bed " << runs[i].bed_index
            << "\n# t_mid_s F_Y_N f_y_N attack_deg edge_deg (0.1 s bins)\n";
        for (const auto& b : runs[i].averages)
            out << 0.5 * (b.t_start_s + b.t_end_s) << ' ' << b.snow_force_N.y() << ' ' << b.snow_force_board_N.y() << ' '
                << b.attack_angle_rad * kDeg << ' ' << b.edge_angle_rad * kDeg << '\n';
        out << "\n\n";
    }
}

std::filesystem::path lateral_force_chart(const SeriesStyle& st, const std::filesystem::path& data,
                                          const std::filesystem::path& dir, const ChartSettings& settings) {
    const auto script = dir / "lateral_force.gp", png = dir / "lateral_force.png";
    auto gp = open_for_writing(script);
    gp << preamble(settings, png) << "set multiplot layout 2,1 title 'Lateral snow force, 0.1 s averages'\n"
       << "set xzeroaxis lt -1 lw 0.8\n"
       << "set title 'global frame (cf. paper Fig. 4)'\n"
       << "set xlabel 't (s)'\nset ylabel 'F_Y (N)'\nset xrange [0:*]\n"
       << plot_clauses(data, st, "1:2", "linespoints pt 7 ps 0.7 lw 2", true)
       << "set title 'board frame (cf. paper Fig. 6)'\n"
       << "set ylabel 'f_y (N)'\n"
       << plot_clauses(data, st, "1:3", "linespoints pt 7 ps 0.7 lw 2", true) << "unset multiplot\n";
    gp.close();
    return run_gnuplot(script, png);
}

std::filesystem::path attack_angle_chart(const SeriesStyle& st, const std::filesystem::path& data,
                                         const std::filesystem::path& dir, const ChartSettings& settings) {
    const auto script = dir / "attack_angle.gp", png = dir / "attack_angle.png";
    auto gp = open_for_writing(script);
    gp << preamble(settings, png)
       << "set title 'Attack angle, 0.1 s averages (cf. paper Fig. 5); + = nose further into the turn than the velocity'\n"
       << "set xlabel 't (s)'\nset ylabel 'attack angle (deg)'\nset xrange [0:*]\n"
       << "set xzeroaxis lt -1 lw 0.8\n"
       << plot_clauses(data, st, "1:4", "linespoints pt 7 ps 0.7 lw 2", true);
    gp.close();
    return run_gnuplot(script, png);
}

// The runs' pressure profiles, the base's and the edges' summed; those
// without one (no samples in the summary's window) are left out.
std::filesystem::path pressure_profile_chart(const std::vector<solver::RunRecord>& runs, const SeriesStyle& all,
                                             const std::filesystem::path& dir, const ChartSettings& settings) {
    const auto data = dir / "pressure_profile.dat", script = dir / "pressure_profile.gp", png = dir / "pressure_profile.png";
    SeriesStyle st;
    {
        auto out = open_for_writing(data);
        for (std::size_t i = 0; i < runs.size(); ++i) {
            const solver::PressureProfile& p = runs[i].pressure;
            if (p.samples == 0) continue;
            st.colour.push_back(all.colour[i]), st.dash.push_back(all.dash[i]), st.title.push_back(all.title[i]);
            out << "# run " << i << " board " << runs[i].board_name << " bed " << runs[i].bed_index
                << "\n# x_m base_N_m edge_N_m total_N_m (normal force per length, t >= steering_end_s)\n";
            for (std::size_t k = 0; k < p.x_m.size(); ++k)
                out << p.x_m[k] << ' ' << p.base_N_m[k] << ' ' << p.edge_N_m[k] << ' ' << p.base_N_m[k] + p.edge_N_m[k]
                    << '\n';
            out << "\n\n";
        }
    }
    auto gp = open_for_writing(script);
    gp << preamble(settings, png)
       << "set title 'Contact force along the board (base and edges), mean after the steering'\n"
       << "set xlabel 'x along the board, tail - to nose + (m)'\nset ylabel 'normal force per length (N/m)'\n"
       << plot_clauses(data, st, "1:4", "steps lw 2", true);
    gp.close();
    return run_gnuplot(script, png);
}

}  // namespace

std::vector<std::filesystem::path> write_study_charts(const std::vector<solver::RunRecord>& runs,
                                                      const std::filesystem::path& dir, const ChartSettings& settings) {
    if (runs.empty()) throw std::invalid_argument("write_study_charts: no runs");
    for (const auto& r : runs)
        if (r.samples.empty()) throw std::invalid_argument("write_study_charts: run of '" + r.board_name + "' has no samples");
    if (!find_executable("gnuplot")) throw std::runtime_error("gnuplot is not installed (not on PATH): no charts written");
    std::filesystem::create_directories(dir);
    const SeriesStyle st = styles(runs);
    const auto averages = dir / "averages.dat";
    write_averages(runs, averages);
    std::vector<std::filesystem::path> paths = {trajectory_chart(runs, st, dir, settings),
                                                lateral_force_chart(st, averages, dir, settings),
                                                attack_angle_chart(st, averages, dir, settings)};
    if (std::any_of(runs.begin(), runs.end(), [](const solver::RunRecord& r) { return r.pressure.samples > 0; }))
        paths.push_back(pressure_profile_chart(runs, st, dir, settings));
    return paths;
}

std::filesystem::path write_metrics_chart(const std::vector<solver::BoardStats>& table, const std::filesystem::path& dir,
                                          const ChartSettings& settings) {
    if (table.empty()) throw std::invalid_argument("write_metrics_chart: no boards");
    if (!find_executable("gnuplot")) throw std::runtime_error("gnuplot is not installed (not on PATH): no charts written");
    std::filesystem::create_directories(dir);
    const auto data = dir / "metrics.dat", script = dir / "metrics.gp", png = dir / "metrics.png";
    {
        auto out = open_for_writing(data);
        out << "# board_index mean ci_low ci_high, one block a metric: final Y (m), max |F_Y| (N), attack (deg)\n";
        for (const auto stat : {&solver::BoardStats::final_lateral_m, &solver::BoardStats::max_abs_force_Y_N,
                                &solver::BoardStats::mean_attack_angle_deg}) {
            for (std::size_t b = 0; b < table.size(); ++b) {
                const solver::Stat& s = table[b].*stat;
                // one bed: no interval, the bar collapses onto the mean
                const double lo = std::isfinite(s.ci_low) ? s.ci_low : s.mean, hi = std::isfinite(s.ci_high) ? s.ci_high : s.mean;
                out << b << ' ' << s.mean << ' ' << lo << ' ' << hi << '\n';
            }
            out << "\n\n";
        }
    }
    std::ostringstream tics;
    for (std::size_t b = 0; b < table.size(); ++b)
        tics << (b ? ", " : "") << quote_double(table[b].board_name) << ' ' << b;
    auto gp = open_for_writing(script);
    gp << preamble(settings, png) << "set multiplot layout 1,3 title 'Mean over the beds with its interval'\n"
       << "unset key\nset xtics (" << tics.str() << ") noenhanced\nset xrange [-0.5:" << table.size() - 0.5 << "]\n";
    const char* titles[] = {"final Y (m)", "max |F_Y| (N)", "attack angle (deg)"};
    for (int m = 0; m < 3; ++m)
        gp << "set title " << quote_single(titles[m]) << "\n"
           << "plot " << quote_single(data.string()) << " index " << m
           << " using 1:2:3:4 with yerrorbars pt 7 ps 1.2 lw 2 lc rgb '" << kPalette[0] << "'\n";
    gp << "unset multiplot\n";
    gp.close();
    return run_gnuplot(script, png);
}

std::filesystem::path write_sweep_chart(const std::vector<solver::SweepResponse>& responses,
                                        const solver::SweepParams& sweep, const std::filesystem::path& dir,
                                        const ChartSettings& settings) {
    if (responses.empty() || sweep.field.empty()) throw std::invalid_argument("write_sweep_chart: no sweep");
    if (!find_executable("gnuplot")) throw std::runtime_error("gnuplot is not installed (not on PATH): no charts written");
    const std::pair<const char*, const char*> panels[] = {
        {"final_lateral_m", "final Y (m)"}, {"max_abs_force_Y_N", "max |F_Y| (N)"}, {"mean_attack_angle_deg", "attack angle (deg)"}};
    std::filesystem::create_directories(dir);
    const auto data = dir / "sweep.dat", script = dir / "sweep.gp", png = dir / "sweep.png";
    std::vector<const solver::SweepResponse*> shown;
    {
        auto out = open_for_writing(data);
        out << "# " << sweep.field << " mean ci_low ci_high, one block a metric: final Y (m), max |F_Y| (N), attack (deg)\n";
        for (const auto& panel : panels) {
            const char* key = panel.first;
            const auto it = std::find_if(responses.begin(), responses.end(),
                                         [key](const solver::SweepResponse& r) { return r.metric == key; });
            if (it == responses.end()) throw std::invalid_argument(std::string("write_sweep_chart: no response of ") + key);
            shown.push_back(&*it);
            for (const solver::SweepPoint& p : it->points) {
                if (!std::isfinite(p.stat.mean)) continue;
                const double lo = std::isfinite(p.stat.ci_low) ? p.stat.ci_low : p.stat.mean;
                const double hi = std::isfinite(p.stat.ci_high) ? p.stat.ci_high : p.stat.mean;
                out << p.value << ' ' << p.stat.mean << ' ' << lo << ' ' << hi << '\n';
            }
            out << "\n\n";
        }
    }
    auto gp = open_for_writing(script);
    gp << preamble(settings, png) << "set multiplot layout 1,3 title "
       << quote_single("Sweep of " + sweep.field + ": mean over the beds with its interval, and the fitted " +
                       (sweep.fit_inverse ? "line against 1/" + sweep.field : std::string("line")))
       << " noenhanced\nunset key\nset offsets graph 0.06, graph 0.06, graph 0.06, graph 0.06\n"
       << "set xlabel " << quote_single(solver::sweep_axis_label(sweep)) << " noenhanced\n";
    for (std::size_t m = 0; m < shown.size(); ++m) {
        const stats::LineFit& f = shown[m]->fit;
        std::ostringstream title, line;
        title.precision(3);
        title << panels[m].second << ", slope " << f.slope << " [" << f.slope_ci_low << ", " << f.slope_ci_high << "]";
        line.precision(12);
        line << f.intercept << " + " << f.slope << (sweep.fit_inverse ? " / x" : " * x");
        gp << "set title " << quote_single(title.str()) << " noenhanced\n"
           << "plot " << quote_single(data.string()) << " index " << m
           << " using 1:2:3:4 with yerrorbars pt 7 ps 1.2 lw 2 lc rgb '" << kPalette[0] << "'";
        if (f.n >= 2) gp << ", " << line.str() << " with lines lw 1.5 dt 2 lc rgb '" << kPalette[3] << "'";
        gp << "\n";
    }
    gp << "unset multiplot\n";
    gp.close();
    return run_gnuplot(script, png);
}

}  // namespace snowdem::render
