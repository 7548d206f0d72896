// The paper's study (Yoshida, Hojo & Kuratani 2018, Figures 3-6): four
// boards (straight, R15, R10, R5) under the same loads on the same beds,
// beds added until the comparisons resolve. Asserts the paper's finding on
// the trajectory as resolved verdicts and prints the attack-angle table
// beside the paper's statement. tests/paper/README.md gives the resolution
// and the rate at which a correct model would fail it.
#include "schema/results_codec.h"
#include "schema/scenario_codec.h"
#include "solver/study.h"
#include "solver/stats/linear_fit.h"
#include "solver/study_comparison.h"

#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>
#include <cstdio>
#include <string>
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
    ASSERT_GT(study.compare.max_bed_count, study.bed_count) << "the beds are added until resolved";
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

    std::printf("\n%s\n", schema::format_comparisons(result.comparisons).c_str());

    std::map<std::string, solver::BoardStats> row;
    for (const auto& r : result.table) row[r.board_name] = r;
    const auto& none = row.at("straight");
    const auto& r15 = row.at("R15");
    const auto& r10 = row.at("R10");
    const auto& r5 = row.at("R5");
    const auto y = [](const solver::BoardStats& s) { return s.final_lateral_m.mean; };

    // Figure 3: the lateral (+Y) travel grows as the sidecut radius shrinks:
    // each board turns further than the one before it in the list (R15 than
    // straight, R10 than R15, R5 than R10), a verdict the beds resolve
    // (the paired difference's interval above zero), and the turn is to +Y.
    EXPECT_GT(y(none), 0.0) << "the turn must go to +Y";
    const auto final_y = [&](const std::string& a, const std::string& b) -> const solver::MetricComparison* {
        for (const auto& c : result.comparisons)
            if (c.a == a && c.b == b && c.metric == "final_lateral_m") return &c;
        return nullptr;
    };
    for (const auto& [a, b] : {std::pair{"R15", "straight"}, std::pair{"R10", "R15"}, std::pair{"R5", "R10"}}) {
        const solver::MetricComparison* c = final_y(a, b);
        ASSERT_NE(c, nullptr) << a << " - " << b;
        EXPECT_EQ(stats::verdict_name(c->result.verdict), "greater")
            << "final Y " << a << " - " << b << ": " << c->result.difference << " m, interval [" << c->result.ci_low
            << ", " << c->result.ci_high << "] over " << c->result.n << " beds";
        std::printf("final Y %s - %s: %+.4f m [%+.4f, %+.4f] over %d beds, effect size %.2f: %s\n", a, b,
                    c->result.difference, c->result.ci_low, c->result.ci_high, c->result.n, c->result.effect_size,
                    std::string(stats::verdict_name(c->result.verdict)).c_str());
    }
    // over all runs the final Y grows with the sidecut curvature 1/R: the
    // least-squares slope's interval lies above zero
    std::vector<double> curvature, final_lateral;
    for (const auto& run : result.runs)
        for (const auto& b : study.boards)
            if (b.name == run.board_name) {
                curvature.push_back(b.straight() ? 0.0 : 1.0 / b.sidecut_radius_m);
                final_lateral.push_back(run.summary.final_lateral_m);
            }
    const stats::LineFit fit = stats::fit_line(curvature, final_lateral);
    std::printf("final Y vs curvature 1/R: slope %.3f m per 1/m, 95 %% interval [%.3f, %.3f] (%d runs)\n", fit.slope,
                fit.slope_ci_low, fit.slope_ci_high, fit.n);
    EXPECT_GT(fit.slope_ci_low, 0.0);
    std::printf("order of mean final Y: R5 %.3f, R10 %.3f, R15 %.3f, straight %.3f m: %s (paper: R5 > R10 > R15 >= straight)\n",
                y(r5), y(r10), y(r15), y(none),
                y(r5) > y(r10) && y(r10) > y(r15) && y(r15) >= y(none) ? "the paper's order" : "NOT the paper's order");

    // Figure 5: attack angle. Printed beside the paper's statement, not asserted:
    // the paper gives no sign convention (docs/model.md defines ours).
    std::printf("\nattack angle after the steering torque (t >= %.1f s), mean +- sd over %d beds\n",
                study.run.steering_end_s, none.final_lateral_m.n);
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
