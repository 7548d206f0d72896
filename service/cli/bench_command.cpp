// snowdem bench: times stepping of a settled bed and prints particle-steps/s,
// contacts per particle and peak memory. Optionally writes the same bed for
// LAMMPS (tests/bench/lammps_compare.sh runs both).
#include "service/cli/commands.h"
#include "service/cli/option_help.h"
#include "service/cli/progress_printer.h"
#include "service/cli/shared_options.h"
#include "service/export/lammps_export.h"

#include "solver/bench_bed.h"
#include "solver/dem_world.h"
#include "solver/time_step.h"

#include <CLI/CLI.hpp>
#include <omp.h>
#include <sys/resource.h>

#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

namespace snowdem::service {

namespace {

// The options of `snowdem bench`; the defaults are those its --help states.
struct BenchOptions {
    long particles = 100000;
    long steps = 2000;
    int threads = omp_get_max_threads();
    double skin_m = 0;  ///< set from the snow's particle diameter
    std::string bed_cache, lammps_data;
    bool unstreamed = false;
    std::string precision = "mixed";  ///< the pairs' contact law: mixed or double
};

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

int bench(const BenchOptions& o) {
    const solver::SnowParams snow;  // the default snow
    omp_set_num_threads(o.threads);
    const solver::BedCache cache(o.bed_cache);
    ProgressPrinter printer;
    solver::Observer observer;
    observer.on_progress = [&](const solver::Progress& p) { return printer(p); };
    solver::SnowBed bed = solver::make_bench_bed(snow, o.particles, cache, observer);
    printer.finish();

    solver::DemConfig cfg;
    cfg.particle = solver::particle_contact_params(snow);
    cfg.board = solver::board_contact_params(snow);
    const double theta = bed.bed.slope_angle_rad;
    cfg.gravity_m_s2 = 9.81 * Eigen::Vector3d(std::sin(theta), 0, -std::cos(theta));
    cfg.dt_s = solver::shortest_contact_time(snow) / 20;
    cfg.skin_m = o.skin_m;
    cfg.fast.streamed_steps = !o.unstreamed;
    cfg.pair_precision = o.precision == "mixed" ? solver::PairPrecision::kMixed : solver::PairPrecision::kDouble;
    const long mobile = static_cast<long>(bed.particles.count(solver::kMobile));
    const long total = static_cast<long>(bed.particles.size());
    if (!o.lammps_data.empty()) {
        write_lammps_bed(bed, cfg, o.lammps_data);
        std::printf("lammps data: %s\n", o.lammps_data.c_str());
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
    solver::dem_steps(cfg, s, o.steps);
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double cpu_s = cpu_seconds() - cpu0;
    const double rate = mobile * static_cast<double>(o.steps) / wall_s;
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    const double peak_bytes = usage.ru_maxrss * 1024.0;
    std::printf("bed: %ld mobile + %ld fixed particles (tiled %s), dt %.3g s, skin %.3g m, pair law %s\n", mobile,
                total - mobile, bed.key.c_str(), cfg.dt_s, cfg.skin_m, o.precision.c_str());
    std::printf("threads %d, steps %ld, wall %.3f s, cpu %.3f s, neighbour rebuilds %ld, streamed steps %ld\n", o.threads,
                o.steps, wall_s, cpu_s, s.neighbors.builds - builds0, s.streamed_steps - streamed0);
    // on a shared machine the wall clock includes time others took: the rate
    // per cpu-second shows what the code itself costs
    std::printf("particle_steps_per_cpu_s=%.0f\n", mobile * static_cast<double>(o.steps) / cpu_s);
    std::printf("pairs in list per particle %.2f, contacts per particle %.2f\n",
                static_cast<double>(s.neighbors.pairs()) / total, 2.0 * touching_pairs(s.neighbors) / total);
    std::printf("peak memory %.1f MiB, %.0f bytes per particle\n", peak_bytes / (1 << 20), peak_bytes / total);
    std::printf("state checksum %016llx\n", static_cast<unsigned long long>(state_checksum(s.particles)));
    std::printf("particle_steps_per_s=%.0f\n", rate);
    return 0;
}

}  // namespace

Command add_bench_command(CLI::App& app) {
    auto o = std::make_shared<BenchOptions>();
    const solver::SnowParams snow;  // the default snow
    o->skin_m = 0.1 * snow.particle_diameter_m;
    CLI::App* sub = app.add_subcommand(
        "bench", "time the stepping of a settled bed: particle-steps/s, contacts, peak memory, state checksum");
    sub->add_option("--particles", o->particles, "mobile particles of the bed")->type_name("N")->check(within(1000, 5e7));
    sub->add_option("--steps", o->steps, "time steps timed (after 50 of warm-up)")->type_name("N")->check(within(1, 1e8));
    sub->add_option("--threads", o->threads, "OpenMP threads")
        ->type_name("N")
        ->check(within(1, 256))
        ->default_str("all cores (" + std::to_string(o->threads) + ")");
    // a skin under 1 um would rebuild the list nearly every step; over a diameter lists far too many pairs
    sub->add_option("--skin", o->skin_m, "Verlet skin (m), written to the LAMMPS input too")
        ->type_name("M")
        ->check(within(1e-6, snow.particle_diameter_m))
        ->default_str("0.1 x the particle diameter (" + CLI::detail::to_string(o->skin_m) + ")");
    add_bed_cache_option(*sub, o->bed_cache);
    sub->add_option("--lammps-data", o->lammps_data, "also write the bed as a LAMMPS data file")->type_name("FILE");
    sub->add_flag("--unstreamed", o->unstreamed,
                  "every step's predict and force pass apart (FastPaths::streamed_steps off; the same bits)");
    sub->add_option("--pair-precision", o->precision,
                    "the pairs' contact law in float on double differences (mixed, as a study runs it: "
                    "run.mixed_precision) or all in double")
        ->type_name("LAW")
        ->check(one_of({"mixed", "double"}));
    return {sub, [o] { return bench(*o); }};
}

}  // namespace snowdem::service
