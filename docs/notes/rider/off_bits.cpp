// Prints the bits of a few runs' final states: built against main and against
// this branch, the two outputs must be identical with the rider at height off.
#include "solver/board_run.h"
#include "tests/solver/test_beds.h"
#include <cstdio>
#include <cstring>
#include <cstdint>
using namespace snowdem;
static std::uint64_t fnv(std::uint64_t h, const void* p, std::size_t n) {
    const unsigned char* c = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ c[i]) * 1099511628211ull;
    return h;
}
static void report(const char* name, const solver::RunRecord& r) {
    std::uint64_t h = 1469598103934665603ull;
    for (const auto& s : r.samples) {
        h = fnv(h, s.position_m.data(), 24); h = fnv(h, s.velocity_m_s.data(), 24);
        h = fnv(h, s.attitude.coeffs().data(), 32); h = fnv(h, s.angular_velocity_rad_s.data(), 24);
        h = fnv(h, s.snow_force_N.data(), 24); h = fnv(h, s.snow_torque_Nm.data(), 24);
        h = fnv(h, &s.bend_m, 8); h = fnv(h, &s.twist_rad, 8);
    }
    const auto& b = r.samples.back();
    std::printf("%-28s samples %zu hash %016llx final x %.17g y %.17g edge %.17g\n", name, r.samples.size(),
                (unsigned long long)h, b.position_m.x(), b.position_m.y(), b.edge_angle_rad);
}
int main() {
    const solver::SnowBed bed = test::loose_layer_bed(1.7, 0.45);
    solver::Study study;
    study.snow = bed.snow; study.bed = bed.bed;
    study.run.duration_s = 0.1; study.run.start_from_uphill_m = 0.8;
    solver::BoardDesign rigid, flex; flex.flex.flexible = true;
    report("rigid, paper torques", solver::run_board(study, rigid, bed, 0));
    report("flex, paper torques", solver::run_board(study, flex, bed, 0));
    study.run.edge_control.enabled = true; study.run.edge_control.target_edge_angle_deg = 20;
    study.run.torques = {{0, 0.4, Eigen::Vector3d(0, 0, 5)}};
    report("rigid, edge control", solver::run_board(study, rigid, bed, 0));
    report("flex, edge control", solver::run_board(study, flex, bed, 0));
    return 0;
}
