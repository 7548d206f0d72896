// `snowdem serve` and `snowdem worker`.
#include "service/api/auth.h"
#include "service/app/service_app.h"
#include "service/cli/cli_args.h"
#include "service/cli/commands.h"
#include "service/cli/signals.h"
#include "service/common/log.h"
#include "service/store/store.h"
#include "service/worker/solver_runner.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <thread>

namespace snowdem::service {
namespace {

/// --bed-cache, else $SNOWDEM_BED_CACHE, else ./bed-cache: the same cache as `snowdem run`.
std::string bed_cache_for(const CliArgs& f) {
    if (f.has("bed-cache")) return f.get("bed-cache", "");
    const char* env = std::getenv("SNOWDEM_BED_CACHE");
    return env && *env ? env : "bed-cache";
}

int core_count() { return static_cast<int>(std::max(1u, std::thread::hardware_concurrency())); }

/// Solver threads of one job: --threads, else the cores shared among the workers.
int solver_threads(const CliArgs& f, int workers) {
    const int cores = core_count();
    return static_cast<int>(f.get_long("threads", std::max(1, cores / std::max(1, workers)), 1, 1024));
}

void read_worker_flags(const CliArgs& f, WorkerOptions& w) {
    w.lease_s = f.get_double("lease-s", w.lease_s, 0.5, 3600);
    w.renew_interval_s = f.get_double("renew-s", std::min(w.renew_interval_s, w.lease_s / 3), 0.05, 3600);
    w.poll_interval_s = f.get_double("poll-s", w.poll_interval_s, 0.01, 60);
    if (w.renew_interval_s >= w.lease_s)
        throw UsageError("--renew-s must be shorter than --lease-s");
}

const std::set<std::string> kWorkerOptions = {"db", "bed-cache", "lease-s", "renew-s", "poll-s", "threads",
                                              "frame-interval-s"};

/// The service commands take options only.
CliArgs parse_options(const Args& args, const std::set<std::string>& options) {
    CliArgs f(args, options, {});
    if (!f.positionals().empty()) throw UsageError("unexpected argument '" + f.positionals().front() + "'");
    return f;
}

/// Simulated seconds between stored frames (0: none).
double frame_interval(const CliArgs& f) { return f.get_double("frame-interval-s", 0.05, 0, 1000); }

int usage_error(const char* command, const std::exception& e) {
    std::fprintf(stderr, "snowdem %s: %s\n", command, e.what());
    return 2;
}

}  // namespace

int cmd_serve(const Args& args) {
    ServeOptions o;
    std::string bed_cache;
    int threads = 1;
    double frame_interval_s = 0.05;
    try {
        std::set<std::string> options = kWorkerOptions;
        options.insert({"listen", "workers", "token-file", "max-queued", "http-threads", "max-particles",
                        "max-duration-s", "max-attempts"});
        const CliArgs f = parse_options(args, options);
        parse_listen(f.get("listen", "127.0.0.1:8080"), &o.host, &o.port);
        o.db_path = f.get("db", "snowdem.db");
        // two runs at a time where there are two cores: a compact run scales
        // only ~1.4x from 1 to 2 threads; two runs side by side get ~1.5x more done (docs/performance.md)
        o.workers = static_cast<int>(f.get_long("workers", std::min(2, core_count()), 0, 64));
        if (f.has("token-file")) o.token = read_token_file(f.get("token-file", ""));
        o.limits.max_queued = f.get_long("max-queued", static_cast<long>(o.limits.max_queued), 1, 1'000'000);
        o.limits.max_particles = f.get_long("max-particles", static_cast<long>(o.limits.max_particles), 1, 100'000'000);
        o.limits.max_duration_s = f.get_double("max-duration-s", o.limits.max_duration_s, 0.001, 3600);
        o.limits.max_attempts = static_cast<int>(f.get_long("max-attempts", o.limits.max_attempts, 1, 100));
        o.http_threads = static_cast<int>(f.get_long("http-threads", o.http_threads, 1, 256));
        read_worker_flags(f, o.worker);
        bed_cache = bed_cache_for(f);
        threads = solver_threads(f, o.workers);
        frame_interval_s = frame_interval(f);
    } catch (const std::exception& e) {
        return usage_error("serve", e);
    }
    // Block the signals before any thread starts; the watcher turns them into a stop.
    ServiceApp* app_ptr = nullptr;
    std::atomic<bool> stopping{false};
    SignalWatcher signals([&](int sig) {
        log_line("serve", std::string(sig == SIGINT ? "SIGINT" : "SIGTERM") +
                              (stopping ? ": already stopping" : ": stopping (running jobs go back to the queue)"));
        stopping = true;
        if (app_ptr) app_ptr->request_stop();
    });
    try {
        ServiceApp app(o, make_solver_runner(bed_cache, threads, frame_interval_s));
        app_ptr = &app;
        log_line("serve", "listening on http://" + o.host + ":" + std::to_string(app.port()) + " (db " + o.db_path +
                              ", " + std::to_string(o.workers) + " worker(s) of " + std::to_string(threads) +
                              " thread(s), bed cache " + bed_cache +
                              (o.token ? ", token required for writes" : "") + ")");
        if (!stopping) app.serve();
        app.stop();
        app_ptr = nullptr;
    } catch (const std::invalid_argument& e) {
        app_ptr = nullptr;
        return usage_error("serve", e);
    } catch (...) {
        app_ptr = nullptr;
        throw;
    }
    log_line("serve", "stopped");
    return 0;
}

int cmd_worker(const Args& args) {
    WorkerOptions w;
    std::string bed_cache;
    int threads = 1;
    double frame_interval_s = 0.05;
    try {
        std::set<std::string> options = kWorkerOptions;
        options.insert("id");
        const CliArgs f = parse_options(args, options);
        w.db_path = f.get("db", "snowdem.db");
        char host[256] = "host";
        gethostname(host, sizeof host - 1);
        w.name = f.get("id", std::string("worker-") + host + "-" + std::to_string(getpid()));
        read_worker_flags(f, w);
        bed_cache = bed_cache_for(f);
        threads = solver_threads(f, 1);
        frame_interval_s = frame_interval(f);
    } catch (const std::exception& e) {
        return usage_error("worker", e);
    }
    StopSignal stop;
    SignalWatcher signals([&](int) {
        log_line(w.name, "signal: stopping (a running job goes back to the queue)");
        stop.stop();
    });
    Store(w.db_path, w.busy_timeout_ms);  // migrate and fail early on a bad path
    Worker worker(w, make_solver_runner(bed_cache, threads, frame_interval_s));
    log_line(w.name, "working on " + w.db_path + " (bed cache " + bed_cache + ")");
    worker.run(stop);
    log_line(w.name, "stopped");
    return 0;
}

}  // namespace snowdem::service
