// The paper's study (Yoshida, Hojo & Kuratani 2018, Figures 3-6): four
// boards (straight, R15, R10, R5) under the same loads on the same three
// snow beds. Asserts the paper's finding on the trajectory and prints the
// attack-angle table beside the paper's statement. See tests/paper/README.md
// for the chosen resolution.
#include "schema/results_codec.h"
#include "schema/scenario_codec.h"
#include "solver/study.h"

#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <utility>
#include <vector>

namespace snowdem {
namespace {

solver::Study load_study() {
    std::ifstream in(SNOWDEM_PAPER_STUDY);
    std::stringstream text;
    text << in.rdbuf();
    auto decoded = schema::decode_study_text(text.str());
    if (!decoded.ok()) throw std::runtime_error("bad paper study file: " + decoded.errors.front().message);
    return *decoded.value;
}

TEST(PaperStudy, SmallerSidecutRadiusTurnsHarder) {
    const solver::Study study = load_study();
    ASSERT_GE(study.bed_count, 3);
    solver::Observer observer;
    double last = -1;
    observer.on_progress = [&](const solver::Progress& p) {
        if (p.fraction - last >= 0.25 || p.fraction < last) {
            std::fprintf(stderr, "  %s %3.0f%% (%.2f M particle-steps/s)\n", p.phase.c_str(), 100 * p.fraction,
                         p.particle_steps_per_s / 1e6);
            last = p.fraction;
        }
        return true;
    };
    std::fprintf(stderr, "paper study: %zu boards x %d beds on %d threads\n", study.boards.size(), study.bed_count,
                 omp_get_max_threads());
    const auto result = solver::run_study(study, solver::BedCache(SNOWDEM_PAPER_BED_CACHE), observer);
    std::printf("\n%s\n", schema::format_table(result.table).c_str());

    std::map<std::string, solver::BoardStats> row;
    for (const auto& r : result.table) row[r.board_name] = r;
    const auto& none = row.at("straight");
    const auto& r15 = row.at("R15");
    const auto& r10 = row.at("R10");
    const auto& r5 = row.at("R5");
    const auto y = [](const solver::BoardStats& s) { return s.final_lateral_m.mean; };

    // Figure 3: the lateral (+Y) travel grows as the sidecut radius shrinks.
    // The order on the means, R5 > R10 > R15 >= straight, with the
    // turn to +Y and R5 - straight above twice the largest bed-to-bed spread;
    // and over all runs the final Y grows with the sidecut curvature 1/R
    // (least-squares slope above twice its standard error). R10 vs R15 is the
    // weakest link: 6 mm of sidecut depth a side apart, their mean gap (about
    // 0.01 m) is of the order of one bed's spread (see tests/paper/README.md).
    EXPECT_GT(y(none), 0.0) << "the turn must go to +Y";
    EXPECT_GT(y(r5), y(r10));
    EXPECT_GT(y(r10), y(r15));
    EXPECT_GE(y(r15), y(none));
    double spread = 0;
    for (const auto* s : {&none, &r15, &r10, &r5}) spread = std::max(spread, s->final_lateral_m.stddev);
    std::printf("R5 - straight = %.3f m, largest bed-to-bed standard deviation %.3f m\n", y(r5) - y(none), spread);
    EXPECT_GT(y(r5) - y(none), 2 * spread);
    std::vector<std::pair<double, double>> points;  // (1/R, final Y) of every run
    for (const auto& run : result.runs)
        for (const auto& b : study.boards)
            if (b.name == run.board_name) points.emplace_back(b.straight() ? 0.0 : 1.0 / b.sidecut_radius_m, run.summary.final_lateral_m);
    double mk = 0, my = 0;
    for (const auto& [k, yy] : points) mk += k, my += yy;
    mk /= points.size();
    my /= points.size();
    double skk = 0, sky = 0;
    for (const auto& [k, yy] : points) skk += (k - mk) * (k - mk), sky += (k - mk) * (yy - my);
    const double slope = sky / skk;
    double ssr = 0;
    for (const auto& [k, yy] : points) ssr += std::pow(yy - my - slope * (k - mk), 2);
    const double se = std::sqrt(ssr / (points.size() - 2) / skk);
    std::printf("final Y vs curvature 1/R: slope %.3f m per 1/m, standard error %.3f (%zu runs)\n", slope, se, points.size());
    EXPECT_GT(slope, 2 * se);
    std::printf("order of mean final Y: R5 %.3f, R10 %.3f, R15 %.3f, straight %.3f m: %s (paper: R5 > R10 > R15 >= straight)\n",
                y(r5), y(r10), y(r15), y(none),
                y(r5) > y(r10) && y(r10) > y(r15) && y(r15) >= y(none) ? "the paper's order" : "NOT the paper's order");

    // Figure 5: attack angle. Printed beside the paper's statement, not asserted:
    // the paper gives no sign convention (docs/model.md defines ours).
    std::printf("\nattack angle after the steering torque (t >= %.1f s), mean +- sd over %d beds\n",
                study.run.steering_end_s, study.bed_count);
    std::printf("%-10s %18s %18s\n", "board", "signed (deg)", "magnitude (deg)");
    for (const auto* s : {&none, &r15, &r10, &r5})
        std::printf("%-10s %+9.2f +- %5.2f %9.2f\n", s->board_name.c_str(), s->mean_attack_angle_deg.mean,
                    s->mean_attack_angle_deg.stddev, std::abs(s->mean_attack_angle_deg.mean));
    const bool magnitude_ordered = std::abs(r5.mean_attack_angle_deg.mean) > std::abs(none.mean_attack_angle_deg.mean);
    std::printf("paper (Fig. 5): a smaller sidecut radius increases the attack angle.\n"
                "here: |attack| of R5 %s that of the straight board; sign %s (paper: skid, heading ahead of travel)\n",
                magnitude_ordered ? "exceeds" : "does NOT exceed",
                r5.mean_attack_angle_deg.mean < 0 ? "negative: travel turns ahead of the heading (side-slip inward)"
                                                  : "positive: heading ahead of travel");
}

}  // namespace
}  // namespace snowdem
