#include "results_codec.h"

#include "solver/study_metrics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string_view>

namespace snowdem::schema {

namespace {

using nlohmann::json;
using solver::AverageBin;
using solver::Sample;

constexpr double kDegPerRad = 180.0 / 3.14159265358979323846;

/// One CSV/JSON column: its unit-suffixed name and how to read it from a row.
template <class Row>
struct Column {
    const char* name;
    double (*get)(const Row&);
    bool integer = false;
};

// Order is the documented header (results_codec.h): the contract columns
// first, then the attitude, spin and torque.
const Column<Sample> kSampleColumns[] = {
    {"t_s", [](const Sample& s) { return s.t_s; }},
    {"x_m", [](const Sample& s) { return s.position_m.x(); }},
    {"y_m", [](const Sample& s) { return s.position_m.y(); }},
    {"z_m", [](const Sample& s) { return s.position_m.z(); }},
    {"vx_mps", [](const Sample& s) { return s.velocity_m_s.x(); }},
    {"vy_mps", [](const Sample& s) { return s.velocity_m_s.y(); }},
    {"vz_mps", [](const Sample& s) { return s.velocity_m_s.z(); }},
    {"roll_deg", [](const Sample& s) { return s.roll_pitch_yaw_rad.x() * kDegPerRad; }},
    {"pitch_deg", [](const Sample& s) { return s.roll_pitch_yaw_rad.y() * kDegPerRad; }},
    {"yaw_deg", [](const Sample& s) { return s.roll_pitch_yaw_rad.z() * kDegPerRad; }},
    {"F_X_N", [](const Sample& s) { return s.snow_force_N.x(); }},
    {"F_Y_N", [](const Sample& s) { return s.snow_force_N.y(); }},
    {"F_Z_N", [](const Sample& s) { return s.snow_force_N.z(); }},
    {"f_x_N", [](const Sample& s) { return s.snow_force_board_N.x(); }},
    {"f_y_N", [](const Sample& s) { return s.snow_force_board_N.y(); }},
    {"f_z_N", [](const Sample& s) { return s.snow_force_board_N.z(); }},
    {"attack_angle_deg", [](const Sample& s) { return s.attack_angle_rad * kDegPerRad; }},
    {"edge_angle_deg", [](const Sample& s) { return s.edge_angle_rad * kDegPerRad; }},
    {"contacts", [](const Sample& s) { return static_cast<double>(s.contacts); }, true},
    {"qw", [](const Sample& s) { return s.attitude.w(); }},
    {"qx", [](const Sample& s) { return s.attitude.x(); }},
    {"qy", [](const Sample& s) { return s.attitude.y(); }},
    {"qz", [](const Sample& s) { return s.attitude.z(); }},
    {"wx_radps", [](const Sample& s) { return s.angular_velocity_rad_s.x(); }},
    {"wy_radps", [](const Sample& s) { return s.angular_velocity_rad_s.y(); }},
    {"wz_radps", [](const Sample& s) { return s.angular_velocity_rad_s.z(); }},
    {"T_X_Nm", [](const Sample& s) { return s.snow_torque_Nm.x(); }},
    {"T_Y_Nm", [](const Sample& s) { return s.snow_torque_Nm.y(); }},
    {"T_Z_Nm", [](const Sample& s) { return s.snow_torque_Nm.z(); }},
    {"bend_m", [](const Sample& s) { return s.bend_m; }},
    {"twist_deg", [](const Sample& s) { return s.twist_rad * kDegPerRad; }},
};

const Column<AverageBin> kAverageColumns[] = {
    {"t_start_s", [](const AverageBin& a) { return a.t_start_s; }},
    {"t_end_s", [](const AverageBin& a) { return a.t_end_s; }},
    {"F_X_N", [](const AverageBin& a) { return a.snow_force_N.x(); }},
    {"F_Y_N", [](const AverageBin& a) { return a.snow_force_N.y(); }},
    {"F_Z_N", [](const AverageBin& a) { return a.snow_force_N.z(); }},
    {"f_x_N", [](const AverageBin& a) { return a.snow_force_board_N.x(); }},
    {"f_y_N", [](const AverageBin& a) { return a.snow_force_board_N.y(); }},
    {"f_z_N", [](const AverageBin& a) { return a.snow_force_board_N.z(); }},
    {"attack_angle_deg", [](const AverageBin& a) { return a.attack_angle_rad * kDegPerRad; }},
    {"edge_angle_deg", [](const AverageBin& a) { return a.edge_angle_rad * kDegPerRad; }},
    {"y_m", [](const AverageBin& a) { return a.y_m; }},
    {"samples", [](const AverageBin& a) { return static_cast<double>(a.samples); }, true},
};

/// A JSON number, or null where the number is not finite (JSON has no inf/NaN).
json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

template <class Row, std::size_t N>
std::string to_csv(const Column<Row> (&columns)[N], const std::vector<Row>& rows) {
    std::string out;
    for (std::size_t c = 0; c < N; ++c) {
        if (c) out += ',';
        out += columns[c].name;
    }
    out += '\n';
    out.reserve(out.size() * (rows.size() + 1) + rows.size() * N * 16);
    char cell[40];
    for (const Row& row : rows) {
        for (std::size_t c = 0; c < N; ++c) {
            const double v = columns[c].get(row);
            if (columns[c].integer) std::snprintf(cell, sizeof cell, "%s%.0f", c ? "," : "", v);
            else std::snprintf(cell, sizeof cell, "%s%.9g", c ? "," : "", v);  // 9 digits: 1 nm on a 1 m position
            out += cell;
        }
        out += '\n';
    }
    return out;
}

template <class Row, std::size_t N>
json to_json(const Column<Row> (&columns)[N], const std::vector<Row>& rows) {
    json names = json::array();
    for (const auto& c : columns) names.push_back(c.name);
    json table = json::array();
    for (const Row& row : rows) {
        json r = json::array();
        for (const auto& c : columns) {
            const double v = c.get(row);
            if (c.integer) r.push_back(static_cast<long long>(v));
            else r.push_back(number_or_null(v));
        }
        table.push_back(std::move(r));
    }
    return {{"columns", std::move(names)}, {"rows", std::move(table)}};
}

json encode_stat(const solver::Stat& s) {
    return {{"mean", s.n ? number_or_null(s.mean) : json(nullptr)},
            {"stddev", number_or_null(s.stddev)},
            {"ci95", json::array({number_or_null(s.ci_low), number_or_null(s.ci_high)})},
            {"n", s.n}};
}

/// Characters a terminal shows (UTF-8 continuation bytes take no column).
std::size_t display_width(std::string_view s) {
    std::size_t n = 0;
    for (unsigned char c : s)
        if ((c & 0xC0) != 0x80) ++n;
    return n;
}

std::string pad(const std::string& s, std::size_t width, bool left_align) {
    const std::size_t w = display_width(s);
    const std::string fill(w < width ? width - w : 0, ' ');
    return left_align ? s + fill : fill + s;
}

/// "0.288 ± 0.005" (the spread only when there is more than one bed).
/// "mean +- half-width of the interval", or the mean alone from one bed.
std::string mean_ci(const solver::Stat& s, double scale, int decimals) {
    if (s.n == 0) return "-";  // e.g. no steady turn on any bed
    if (!std::isfinite(s.mean)) return "inf";
    char text[80];
    const double half = 0.5 * (s.ci_high - s.ci_low);
    if (s.n > 1 && std::isfinite(half))
        std::snprintf(text, sizeof text, "%.*f \u00b1 %.*f", decimals, s.mean * scale, decimals, half * scale);
    else
        std::snprintf(text, sizeof text, "%.*f", decimals, s.mean * scale);
    return text;
}

/// Fixed-width text of `cells` (the first row the header, underlined).
std::string text_table(const std::vector<std::vector<std::string>>& cells) {
    std::vector<std::size_t> width(cells.front().size(), 0);
    for (const auto& row : cells)
        for (std::size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], display_width(row[c]));
    std::string out;
    for (std::size_t r = 0; r < cells.size(); ++r) {
        for (std::size_t c = 0; c < cells[r].size(); ++c) {
            out += c ? "  " : "";
            out += pad(cells[r][c], width[c], c == 0);
        }
        out += '\n';
        if (r == 0) {
            std::size_t total = 0;
            for (std::size_t w : width) total += w;
            out += std::string(total + 2 * (width.size() - 1), '-') + '\n';
        }
    }
    return out;
}

std::string number_text(double v, const char* format) {
    if (!std::isfinite(v)) return v > 0 ? "inf" : (v < 0 ? "-inf" : "-");
    char text[64];
    std::snprintf(text, sizeof text, format, v);
    return text;
}

}  // namespace

std::string timeseries_csv(const solver::RunRecord& run) { return to_csv(kSampleColumns, run.samples); }
std::string averages_csv(const solver::RunRecord& run) { return to_csv(kAverageColumns, run.averages); }
json timeseries_json(const solver::RunRecord& run) { return to_json(kSampleColumns, run.samples); }
json averages_json(const solver::RunRecord& run) { return to_json(kAverageColumns, run.averages); }

std::string pressure_profile_csv(const solver::RunRecord& run) {
    const solver::PressureProfile& p = run.pressure;
    std::string out = "x_m,base_N_m,edge_N_m,total_N_m\n";
    char line[128];
    for (std::size_t k = 0; k < p.x_m.size(); ++k) {
        std::snprintf(line, sizeof line, "%.9g,%.9g,%.9g,%.9g\n", p.x_m[k], p.base_N_m[k], p.edge_N_m[k],
                      p.base_N_m[k] + p.edge_N_m[k]);
        out += line;
    }
    return out;
}

json encode_pressure_profile(const solver::PressureProfile& p) {
    json base = json::array(), edge = json::array();
    for (std::size_t k = 0; k < p.x_m.size(); ++k) {
        base.push_back(number_or_null(p.base_N_m[k]));
        edge.push_back(number_or_null(p.edge_N_m[k]));
    }
    return {{"x_m", p.x_m}, {"base_N_m", std::move(base)}, {"edge_N_m", std::move(edge)}, {"samples", p.samples}};
}

json encode_summary(const solver::RunSummary& s) {
    return {
        {"final_lateral_m", number_or_null(s.final_lateral_m)},
        {"max_lateral_m", number_or_null(s.max_lateral_m)},
        {"max_abs_force_Y_N", number_or_null(s.max_abs_force_Y_N)},
        {"mean_attack_angle_deg", number_or_null(s.mean_attack_angle_rad * kDegPerRad)},
        {"mean_edge_angle_deg", number_or_null(s.mean_edge_angle_rad * kDegPerRad)},
        {"sink_m", number_or_null(s.sink_m)},
        {"turn_radius_m", number_or_null(s.turn_radius_m)},  // null: straight path
        {"skid", s.skid ? "skid" : "carve"},
        {"left_slope", s.left_slope},
        {"left_slope_t_s", s.left_slope ? number_or_null(s.left_slope_t_s) : json(nullptr)},
        {"steps", s.steps},
        {"particles", s.particles},
        {"wall_s", number_or_null(s.wall_s)},
        {"particle_steps_per_s", number_or_null(s.particle_steps_per_s)},
        {"seed", s.seed},
        {"version", s.version},
    };
}

json encode_table(const std::vector<solver::BoardStats>& table) {
    json out = json::array();
    for (const auto& row : table) {
        out.push_back({
            {"board", row.board_name},
            {"final_lateral_m", encode_stat(row.final_lateral_m)},
            {"max_lateral_m", encode_stat(row.max_lateral_m)},
            {"max_abs_force_Y_N", encode_stat(row.max_abs_force_Y_N)},
            {"mean_attack_angle_deg", encode_stat(row.mean_attack_angle_deg)},
            {"mean_edge_angle_deg", encode_stat(row.mean_edge_angle_deg)},
            {"sink_m", encode_stat(row.sink_m)},
            {"turn_radius_m", encode_stat(row.turn_radius_m)},
            {"left_slope_count", row.left_slope_count},
        });
    }
    return out;
}

std::string format_table(const std::vector<solver::BoardStats>& table) {
    const std::vector<std::string> header = {"board",      "final Y (m)", "max |F_Y| (N)",  "attack (deg)",
                                             "edge (deg)", "sink (mm)",   "turn radius (m)", "left slope"};
    std::vector<std::vector<std::string>> cells = {header};
    for (const auto& r : table) {
        cells.push_back({
            r.board_name,
            mean_ci(r.final_lateral_m, 1, 3),
            mean_ci(r.max_abs_force_Y_N, 1, 1),
            mean_ci(r.mean_attack_angle_deg, 1, 2),
            mean_ci(r.mean_edge_angle_deg, 1, 2),
            mean_ci(r.sink_m, 1000, 1),
            mean_ci(r.turn_radius_m, 1, 2),
            std::to_string(r.left_slope_count) + "/" + std::to_string(r.final_lateral_m.n),
        });
    }
    return text_table(cells);
}

json encode_comparisons(const std::vector<solver::MetricComparison>& comparisons) {
    json out = json::array();
    for (const auto& c : comparisons) {
        const auto& r = c.result;
        out.push_back({
            {"a", c.a},
            {"b", c.b},
            {"metric", std::string(c.metric)},
            {"difference", r.n ? number_or_null(r.difference) : json(nullptr)},
            {"ci95", json::array({number_or_null(r.ci_low), number_or_null(r.ci_high)})},
            {"verdict", std::string(stats::verdict_name(r.verdict))},
            {"members", r.members ? json(*r.members) : json(nullptr)},
            {"n", r.n},
            {"effect_size", number_or_null(r.effect_size)},
        });
    }
    return out;
}

json encode_sweep(const solver::Study& study, const std::vector<solver::SweepResponse>& responses) {
    if (responses.empty()) return nullptr;
    json metrics = json::object();
    for (const auto& r : responses) {
        json value = json::array(), mean = json::array(), ci = json::array();
        for (const auto& p : r.points) {
            value.push_back(p.value);
            mean.push_back(p.stat.n ? number_or_null(p.stat.mean) : json(nullptr));
            ci.push_back(json::array({number_or_null(p.stat.ci_low), number_or_null(p.stat.ci_high)}));
        }
        metrics[std::string(r.metric)] = {
            {"value", value}, {"mean", mean}, {"ci95", ci},
            {"slope", number_or_null(r.fit.slope)},
            {"slope_ci95", json::array({number_or_null(r.fit.slope_ci_low), number_or_null(r.fit.slope_ci_high)})},
            {"intercept", number_or_null(r.fit.intercept)},
            {"r_squared", number_or_null(r.fit.r_squared)},
            {"n", r.fit.n},
        };
    }
    return {{"field", study.sweep.field}, {"fit", study.sweep.fit_inverse ? "inverse" : "linear"}, {"metrics", metrics}};
}

std::string format_sweep(const solver::Study& study, const std::vector<solver::SweepResponse>& responses) {
    if (responses.empty()) return "";
    const std::string x = study.sweep.fit_inverse ? "1/" + study.sweep.field : study.sweep.field;
    std::vector<std::vector<std::string>> cells = {{"metric", "slope against " + x, "95 % interval", "R^2", "points"}};
    for (const auto& r : responses)
        cells.push_back({std::string(r.metric), number_text(r.fit.slope, "%+.4g"),
                         "[" + number_text(r.fit.slope_ci_low, "%+.4g") + ", " + number_text(r.fit.slope_ci_high, "%+.4g") + "]",
                         number_text(r.fit.r_squared, "%.3f"), std::to_string(r.fit.n)});
    return text_table(cells);
}

std::string format_comparisons(const std::vector<solver::MetricComparison>& comparisons) {
    std::vector<std::vector<std::string>> cells = {
        {"a - b", "metric", "difference", "95 % interval", "verdict", "members", "effect"}};
    for (const auto& c : comparisons) {
        const auto& r = c.result;
        const auto& metrics = solver::study_metrics();
        const auto m = std::find_if(metrics.begin(), metrics.end(), [&](const auto& x) { return x.key == c.metric; });
        const std::string label = m != metrics.end() ? std::string(m->label) : std::string(c.metric);
        // "-": fewer than two beds with a value (e.g. no steady turn), nothing to estimate from
        std::string members = r.n < 2 ? "-" : r.members ? std::to_string(*r.members) : "never";
        if (r.verdict != stats::Verdict::unresolved) members = "(" + std::to_string(r.n) + ")";
        cells.push_back({c.a + " - " + c.b, label, number_text(r.difference, "%+.4g"),
                         "[" + number_text(r.ci_low, "%+.4g") + ", " + number_text(r.ci_high, "%+.4g") + "]",
                         std::string(stats::verdict_name(r.verdict)), members, number_text(r.effect_size, "%+.2f")});
    }
    return text_table(cells);
}

}  // namespace snowdem::schema
