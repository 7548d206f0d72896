// The rider at height against the point-mass rider on a small bed: the edge
// angle each holds, the rider's lean, final Y and the cost of a run. The
// default board on a layer of loose 20 mm spheres over a rough floor (1.7 m x
// 0.6 m, 10 deg), or with --settled on a small settled bed. A validation
// program, not a test:
//   rider_lean [--duration S] [--target-deg DEG] [--damping NMS] [--settled] [--series]
#include "service/cli/option_help.h"
#include "solver/board_run.h"
#include "solver/errors.h"
#include "solver/snow_bed.h"
#include "tests/solver/test_beds.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

using namespace snowdem;

namespace {

constexpr double kDeg = std::numbers::pi / 180;

struct Case {
    std::string name;
    solver::Study study;
    solver::BoardDesign board;
};

void print_series(const solver::RunRecord& r) {
    std::printf("  %7s %9s %8s %9s %8s\n", "t_s", "edge_deg", "lean_deg", "F_Z_N", "contacts");
    for (const auto& s : r.samples)
        if (std::lround(s.t_s * 1000) % 10 == 0)
            std::printf("  %7.3f %9.2f %8.2f %9.1f %8d\n", s.t_s, s.edge_angle_rad / kDeg, s.rider_lean_rad / kDeg,
                        s.snow_force_N.z(), s.contacts);
}

void print_run(const Case& c, const solver::SnowBed& bed, double hold_from_s, bool series) {
    solver::RunRecord r;
    try {
        r = solver::run_board(c.study, c.board, bed, 0);
    } catch (const solver::NumericalFailure& e) {
        std::printf("%-34s %s\n", c.name.c_str(), e.what());
        std::fflush(stdout);
        return;
    }
    double mean = 0, lo = 1e9, hi = -1e9, largest = 0, lean = 0;
    int n = 0;
    for (const auto& s : r.samples) {
        const double deg = s.edge_angle_rad / kDeg;
        largest = std::max(largest, std::abs(deg));
        if (s.t_s < hold_from_s) continue;
        mean += deg, lean += s.rider_lean_rad / kDeg, ++n;
        lo = std::min(lo, deg), hi = std::max(hi, deg);
    }
    if (n) mean /= n, lean /= n;
    std::printf("%-34s %9.2f %7.2f %7.2f %8.1f %8.2f %9.4f %6s %8.2f\n", c.name.c_str(), mean, lo, hi, largest, lean,
                r.summary.final_lateral_m, r.summary.left_slope ? "yes" : "no", r.summary.wall_s);
    if (series) print_series(r);
    std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
    double duration_s = 0.5, target_deg = 40, damping = 50;
    bool settled = false, series = false;
    CLI::App app("the leaning rider at height against the point-mass rider on a small bed", "rider_lean");
    service::use_house_help(app);
    app.add_option("--duration", duration_s, "each run's simulated time (s)")->check(service::within(0.05, 5.0));
    app.add_option("--target-deg", target_deg, "the edge angle the controller holds (deg)")->check(service::within(0.0, 60.0));
    app.add_option("--damping", damping, "the controller's rate gain (N m s/rad): near critical for the roll about the edge")
        ->check(service::within(0.0, 1000.0));
    app.add_flag("--settled", settled, "a small settled bed (1.7 m x 0.6 m, 3 layers, seed 1) instead of the loose layer");
    app.add_flag("--series", series, "each run's edge angle, lean, F_Z and contacts every 10 ms");
    if (const auto code = service::parse_command_line(app, argc, argv)) return *code;

    solver::SnowBed bed;
    if (settled) {
        solver::BedParams p;
        p.length_m = 1.7;
        p.width_m = 0.6;
        p.layers = 3;
        bed = solver::build_bed(solver::SnowParams{}, p, 1);
    } else {
        bed = test::loose_layer_bed(1.7, 0.6);
    }
    solver::Study base;
    base.snow = bed.snow;
    base.bed = bed.bed;
    base.run.duration_s = duration_s;
    base.run.start_from_uphill_m = 0.6;
    const solver::TorqueSegment steering{0.0, 0.4, Eigen::Vector3d(0, 0, 5)};
    std::vector<Case> cases;
    cases.push_back({"point mass, paper torques", base, {}});
    Case open = {"point mass, -100 N m open loop", base, {}};
    open.study.run.torques = {{0.0, 1e9, Eigen::Vector3d(-100, 0, 0)}, steering};
    cases.push_back(open);
    Case pid = {"point mass, controller", base, {}};
    pid.study.run.torques = {steering};
    pid.study.run.edge_control.enabled = true;
    pid.study.run.edge_control.target_edge_angle_deg = target_deg;
    pid.study.run.edge_control.damping_Nm_s_per_rad = damping;
    cases.push_back(pid);
    Case lean = pid;
    lean.name = "rider at height, controller";
    lean.study.run.rider.at_height = true;
    cases.push_back(lean);
    Case flex = lean;
    flex.name = "rider at height, controller, flex";
    flex.board.flex.flexible = true;
    cases.push_back(flex);

    const double hold_from_s = base.run.edge_control.start_s + base.run.edge_control.ramp_s + 0.1;
    std::printf("bed: %s, %zu particles (%zu mobile), %.1f deg; default board; %.2f s runs; target %.1f deg, rate gain"
                " %.0f N m s/rad; held = over t >= %.2f s\n",
                settled ? "settled 1.7 m x 0.6 m, 3 layers" : "loose layer 1.7 m x 0.6 m", bed.particles.size(),
                bed.particles.count(solver::kMobile), bed.bed.slope_angle_rad / kDeg, duration_s, target_deg, damping,
                hold_from_s);
    std::printf("%-34s %9s %7s %7s %8s %8s %9s %6s %8s\n", "case", "edge_deg", "min", "max", "largest", "lean_deg",
                "final_Y_m", "left", "wall_s");
    for (const Case& c : cases) print_run(c, bed, hold_from_s, series);
    return 0;
}
