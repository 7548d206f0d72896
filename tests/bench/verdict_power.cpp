// How often a study run until resolved fails to give `greater` to a pair whose
// true effect size (mean paired difference / sd of the differences) is d:
// normal members drawn with that effect, the study's own sequential plan and
// interval (solver/stats), every look taken until the comparison resolves.
// The pair's verdict is the one at the look where it stops; a study whose
// other comparisons keep it going to the last look is bounded by the last
// look's own rate, printed beside it.
//
//   verdict_power --min 4 --max 8 --step 2 --effect 3.4 [--effect 2.0 ...] [--draws 200000]
#include "solver/stats/paired_comparison.h"
#include "solver/stats/sequential_plan.h"
#include "service/cli/option_help.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <random>
#include <vector>

int main(int argc, char** argv) {
    using namespace snowdem::stats;
    CLI::App app("rates at which a pair of true effect size d is not found greater", "verdict_power");
    snowdem::service::use_house_help(app);
    SequentialPlan plan;
    std::vector<double> effects;
    long draws = 200000;
    using snowdem::service::within;
    app.add_option("--min", plan.min_members, "members of the first look")->type_name("N")->check(within(2, 1000));
    app.add_option("--max", plan.max_members, "members of the last look")->type_name("N")->check(within(2, 1000));
    app.add_option("--step", plan.step, "members added between looks")->type_name("N")->check(within(1, 1000));
    app.add_option("--effect", effects, "true effect sizes, mean paired difference / sd of the differences")
        ->type_name("D")
        ->required();
    app.add_option("--draws", draws, "studies simulated per effect")->type_name("N")->check(within(100, 1e8));
    if (const auto code = snowdem::service::parse_command_line(app, argc, argv)) return *code;
    if (plan.max_members < plan.min_members) plan.max_members = plan.min_members;

    const std::vector<int> looks = look_members(plan);
    const double level = per_look_level(plan);
    std::printf("looks at");
    for (int n : looks) std::printf(" %d", n);
    std::printf(" members, each at %.4f two-sided (Bonferroni over %zu looks); %ld studies per effect\n", level,
                looks.size(), draws);
    std::printf("%8s %22s %22s %18s\n", "effect", "P(not greater), stop", "P(not greater), last", "mean members");
    for (double d : effects) {
        std::mt19937_64 rng(20261225);
        std::normal_distribution<double> member(d, 1.0);  // a - b per member; sd 1, so the mean is d
        const std::vector<double> zeros(looks.back(), 0.0);
        long fail_stop = 0, fail_last = 0;
        double members_used = 0;
        std::vector<double> diff(looks.back());
        for (long k = 0; k < draws; ++k) {
            for (double& x : diff) x = member(rng);
            bool stopped = false;
            for (int n : looks) {
                const auto c = compare_paired({diff.data(), std::size_t(n)}, {zeros.data(), std::size_t(n)}, 0.0, level);
                const bool last = n == looks.back();
                if (!stopped && (c.verdict != Verdict::unresolved || last)) {
                    stopped = true;
                    fail_stop += c.verdict != Verdict::greater;
                    members_used += n;
                }
                if (last) fail_last += c.verdict != Verdict::greater;
            }
        }
        std::printf("%8.2f %22.5f %22.5f %18.2f\n", d, double(fail_stop) / draws, double(fail_last) / draws,
                    members_used / draws);
    }
    return 0;
}
