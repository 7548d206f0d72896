#include "mode_series_csv.h"

#include "mode_comparison.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>

namespace snowdem::bench {

using solver::RunRecord;

void write_csv(const std::string& path, const RunRecord& full, const RunRecord& active) {
    std::ofstream out(path);
    const std::string o = "active";
    out << "t_s,y_full_m,y_" + o + "_m,F_Y_full_N,F_Y_" + o + "_N,attack_full_deg,attack_" + o +
               "_deg,edge_full_deg,edge_" + o + "_deg,contacts_full,contacts_" + o + "\n";
    const std::size_t n = std::min(full.samples.size(), active.samples.size());
    char line[400];
    // every digit of a double (%.17g): how two runs part while they still
    // agree to 1e-9 is what --compare precision and nudge measure with it
    for (std::size_t k = 0; k < n; ++k) {
        const auto &a = full.samples[k], &b = active.samples[k];
        std::snprintf(line, sizeof line, "%.6f,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%d,%d\n", a.t_s,
                      a.position_m.y() - full.samples.front().position_m.y(),
                      b.position_m.y() - active.samples.front().position_m.y(), a.snow_force_N.y(),
                      b.snow_force_N.y(), a.attack_angle_rad * kDeg, b.attack_angle_rad * kDeg,
                      a.edge_angle_rad * kDeg, b.edge_angle_rad * kDeg, a.contacts, b.contacts);
        out << line;
    }
}

// The averaging bins of every member of both modes: per bin, each mode's
// mean of F_Y, Y, attack and edge angle, and the difference's standard error.
void write_bins_csv(const std::string& path, const std::vector<std::vector<solver::AverageBin>> (&bins)[2]) {
    if (bins[1].empty()) return;  // (--active-only leaves bins[0] empty: its columns are written as nan)
    std::ofstream out(path);
    out << "t_start_s,t_end_s,F_Y_full_N,F_Y_active_N,F_Y_diff_se_N,y_full_m,y_active_m,y_diff_se_m,"
           "attack_full_deg,attack_active_deg,attack_diff_se_deg,edge_full_deg,edge_active_deg,edge_diff_se_deg\n";
    std::size_t n = SIZE_MAX;
    for (const auto& mode : bins)
        for (const auto& member : mode) n = std::min(n, member.size());
    const auto& times = bins[1][0];  // every member has the same bins
    using Get = double (*)(const solver::AverageBin&);
    const Get fields[4] = {[](const solver::AverageBin& b) { return b.snow_force_N.y(); },
                           [](const solver::AverageBin& b) { return b.y_m; },
                           [](const solver::AverageBin& b) { return b.attack_angle_rad * kDeg; },
                           [](const solver::AverageBin& b) { return b.edge_angle_rad * kDeg; }};
    for (std::size_t k = 0; k < n; ++k) {
        out << times[k].t_start_s << ',' << times[k].t_end_s;
        for (const Get get : fields) {
            double mean[2], var_of_mean[2];
            for (int mode = 0; mode < 2; ++mode) {
                std::vector<double> xs;
                for (const auto& member : bins[mode]) xs.push_back(get(member[k]));
                const double sd = sd_of(xs);
                mean[mode] = mean_of(xs);
                var_of_mean[mode] = sd * sd / xs.size();
            }
            out << ',' << mean[0] << ',' << mean[1] << ',' << std::sqrt(var_of_mean[0] + var_of_mean[1]);
        }
        out << '\n';
    }
}

}  // namespace snowdem::bench
