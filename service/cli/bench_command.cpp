// snowdem bench: times stepping of a settled bed and prints particle-steps/s,
// contacts per particle and peak memory. Optionally writes the same bed for
// LAMMPS (tests/bench/lammps_compare.sh runs both).
#include "service/cli/cli_args.h"
#include "service/cli/commands.h"
#include "service/cli/progress_printer.h"
#include "service/export/lammps_export.h"

#include "solver/bench_bed.h"
#include "solver/dem_world.h"
#include "solver/time_step.h"

#include <omp.h>
#include <sys/resource.h>

#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <memory>

namespace snowdem::service {

namespace {

constexpr const char* kBenchUsage =
    "usage: snowdem bench [--particles N] [--steps S] [--threads T] [--skin M] [--bed-cache DIR] [--lammps-data FILE] [--unstreamed]\n"
    "                    [--pair-precision mixed|double]\n"
    "  --pair-precision  the pairs' contact law in float on double differences (mixed, the default,\n"
    "                 as a study runs it: run.mixed_precision) or all in double (DemConfig::pair_precision)\n"
    "  --skin M       Verlet skin (m; default 0.1 x the particle diameter), written to the LAMMPS input too\n"
    "  --unstreamed   every step's predict and force pass apart (DemConfig::streamed_steps off; the same bits)\n";

double cpu_seconds() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

long touching_pairs(const solver::NeighborList& nl) {
    long n = 0;
    for (std::size_t k = 0; k < nl.pairs(); ++k)
        n += nl.spring_m[3 * k] != 0 || nl.spring_m[3 * k + 1] != 0 || nl.spring_m[3 * k + 2] != 0;
    return n;
}

// FNV-1a of the particles' positions and velocities: two runs (or two
// versions of the code) with the same thread count must print the same.
std::uint64_t state_checksum(const solver::Particles& p) {
    std::uint64_t h = 1469598103934665603ull;
    for (const auto* a : {&p.position_m, &p.velocity_m_s, &p.angular_velocity_rad_s}) {
        const auto* bytes = reinterpret_cast<const unsigned char*>(a->data());
        for (std::size_t k = 0; k < a->size() * sizeof(double); ++k) h = (h ^ bytes[k]) * 1099511628211ull;
    }
    return h;
}

}  // namespace

int cmd_bench(const Args& argv) {
    std::unique_ptr<CliArgs> args;
    long particles = 0, steps = 0, threads = 0;
    double skin_m = 0;
    std::string precision;          // the pair law: mixed (the default) or double
    const solver::SnowParams snow;  // the default snow
    try {
        args = std::make_unique<CliArgs>(argv, std::set<std::string>{"particles", "steps", "threads", "skin", "bed-cache", "lammps-data",
                                                               "pair-precision"},
                                         std::set<std::string>{"unstreamed"});
        if (!args->positionals().empty()) throw UsageError("unexpected argument " + args->positionals()[0]);
        particles = args->get_long("particles", 100000, 1000, 50000000);
        steps = args->get_long("steps", 2000, 1, 100000000);
        threads = args->get_long("threads", omp_get_max_threads(), 1, 256);
        // a skin under 1 um would rebuild the list nearly every step; over a diameter lists far too many pairs
        skin_m = args->get_double("skin", 0.1 * snow.particle_diameter_m, 1e-6, snow.particle_diameter_m);
        precision = args->get("pair-precision", "mixed");
        if (precision != "mixed" && precision != "double")
            throw UsageError("--pair-precision must be mixed or double, not '" + precision + "'");
    } catch (const UsageError& e) {
        std::fprintf(stderr, "snowdem bench: %s\n%s", e.what(), kBenchUsage);
        return 2;
    }
    omp_set_num_threads(static_cast<int>(threads));
    const char* env_cache = std::getenv("SNOWDEM_BED_CACHE");
    const solver::BedCache cache(args->get("bed-cache", env_cache ? env_cache : "bed-cache"));
    ProgressPrinter printer;
    solver::Observer observer;
    observer.on_progress = [&](const solver::Progress& p) { return printer(p); };
    solver::SnowBed bed = solver::make_bench_bed(snow, particles, cache, observer);
    printer.finish();

    solver::DemConfig cfg;
    cfg.particle = solver::particle_contact_params(snow);
    cfg.board = solver::board_contact_params(snow);
    const double theta = bed.bed.slope_angle_rad;
    cfg.gravity_m_s2 = 9.81 * Eigen::Vector3d(std::sin(theta), 0, -std::cos(theta));
    cfg.dt_s = solver::shortest_contact_time(snow) / 20;
    cfg.skin_m = skin_m;
    cfg.streamed_steps = !args->has("unstreamed");
    cfg.pair_precision = precision == "mixed" ? solver::PairPrecision::kMixed : solver::PairPrecision::kDouble;
    const long mobile = static_cast<long>(bed.particles.count(solver::kMobile));
    const long total = static_cast<long>(bed.particles.size());
    if (args->has("lammps-data")) {
        write_lammps_bed(bed, cfg, args->get("lammps-data", ""));
        std::printf("lammps data: %s\n", args->get("lammps-data", "").c_str());
    }

    solver::DemState s;
    s.particles = std::move(bed.particles);
    s.neighbors = solver::neighbor_list_from_contacts(s.particles.size(), bed.contacts);  // settled springs
    std::vector<solver::ContactRecord>().swap(bed.contacts);  // the list holds them now
    solver::dem_initialize(cfg, s);
    solver::dem_steps(cfg, s, 50);  // warm-up
    const long builds0 = s.neighbors.builds, streamed0 = s.streamed_steps;
    const auto start = std::chrono::steady_clock::now();
    const double cpu0 = cpu_seconds();
    solver::dem_steps(cfg, s, steps);
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double cpu_s = cpu_seconds() - cpu0;
    const double rate = mobile * static_cast<double>(steps) / wall_s;
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    const double peak_bytes = usage.ru_maxrss * 1024.0;
    std::printf("bed: %ld mobile + %ld fixed particles (tiled %s), dt %.3g s, skin %.3g m, pair law %s\n", mobile,
                total - mobile, bed.key.c_str(), cfg.dt_s, cfg.skin_m, precision.c_str());
    std::printf("threads %ld, steps %ld, wall %.3f s, cpu %.3f s, neighbour rebuilds %ld, streamed steps %ld\n", threads,
                steps, wall_s, cpu_s, s.neighbors.builds - builds0, s.streamed_steps - streamed0);
    // on a shared machine the wall clock includes time others took: the rate
    // per cpu-second shows what the code itself costs
    std::printf("particle_steps_per_cpu_s=%.0f\n", mobile * static_cast<double>(steps) / cpu_s);
    std::printf("pairs in list per particle %.2f, contacts per particle %.2f\n",
                static_cast<double>(s.neighbors.pairs()) / total, 2.0 * touching_pairs(s.neighbors) / total);
    std::printf("peak memory %.1f MiB, %.0f bytes per particle\n", peak_bytes / (1 << 20), peak_bytes / total);
    std::printf("state checksum %016llx\n", static_cast<unsigned long long>(state_checksum(s.particles)));
    std::printf("particle_steps_per_s=%.0f\n", rate);
    return 0;
}

}  // namespace snowdem::service
