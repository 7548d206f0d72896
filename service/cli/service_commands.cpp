// `snowdem serve` and `snowdem worker`.
#include "service/api/auth.h"
#include "service/app/service_app.h"
#include "service/cli/commands.h"
#include "service/cli/option_help.h"
#include "service/cli/shared_options.h"
#include "service/cli/signals.h"
#include "service/common/log.h"
#include "service/store/open_store.h"
#include "service/worker/solver_runner.h"

#include <CLI/CLI.hpp>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <thread>

namespace snowdem::service {
namespace {

int core_count() { return static_cast<int>(std::max(1u, std::thread::hardware_concurrency())); }

// What `serve` and `worker` share: the store, the bed cache, the leases and
// the solver's threads and frames. The defaults are WorkerOptions'.
struct WorkerFlags {
    std::string db_path = "snowdem.db";
    std::string bed_cache;
    double bed_lock_stale_s = BedSupplyOptions{}.lock_stale_s;
    WorkerOptions worker;
    int threads = 1;
    double frame_interval_s = 0.05;
    CLI::Option* threads_option = nullptr;
    CLI::Option* renew_option = nullptr;

    BedSupplyOptions beds() const { return {bed_cache, bed_lock_stale_s, db_path}; }
};

void add_worker_flags(CLI::App& sub, WorkerFlags& f, const std::string& threads_default) {
    sub.add_option("--db", f.db_path, "the store: a SQLite file (created and migrated when missing) or a postgresql:// URL")
        ->type_name("FILE|URL");
    add_bed_cache_option(sub, f.bed_cache);
    sub.add_option("--bed-lock-stale-s", f.bed_lock_stale_s,
                   "a bed's builder silent this long (stopped, hung) is given up on: build it here (s)")
        ->type_name("S")
        ->check(within(0.5, 86400));
    sub.add_option("--lease-s", f.worker.lease_s, "a run's lease: a worker silent this long loses its run (s)")
        ->type_name("S")
        ->check(within(0.5, 3600));
    f.renew_option = sub.add_option("--renew-s", f.worker.renew_interval_s, "lease renewal and progress period (s)")
                         ->type_name("S")
                         ->check(within(0.05, 3600))
                         ->default_str("the smaller of " + CLI::detail::to_string(f.worker.renew_interval_s) +
                                       " and lease-s / 3");
    sub.add_option("--poll-s", f.worker.poll_interval_s, "idle wait between claims (s)")->type_name("S")->check(within(0.01, 60));
    f.threads_option = sub.add_option("--threads", f.threads, "solver threads of one run")
                           ->type_name("N")
                           ->check(within(1, 1024))
                           ->default_str(threads_default);
    sub.add_option("--frame-interval-s", f.frame_interval_s, "simulated time between stored frames (s); 0: none")
        ->type_name("S")
        ->check(within(0, 1000));
    sub.callback([&f] {
        if (!*f.renew_option) f.worker.renew_interval_s = std::min(f.worker.renew_interval_s, f.worker.lease_s / 3);
        if (f.worker.renew_interval_s >= f.worker.lease_s)
            throw CLI::ValidationError("--renew-s", "must be shorter than --lease-s");
    });
}

int usage_error(const char* command, const std::exception& e) {
    std::fprintf(stderr, "snowdem %s: %s\n", command, e.what());
    return 2;
}

struct ServeFlags {
    ServeOptions options;  ///< workers, limits, http threads; host, port and token below
    WorkerFlags common;
    std::string listen = "127.0.0.1:8080";
    std::string token_file;
    CLI::Option* token_option = nullptr;
    double retention_days = 0;  ///< 0: no age limit
    long retention_count = 0;   ///< 0: no count limit
};

int serve(const ServeFlags& f) {
    ServeOptions o = f.options;
    try {
        parse_listen(f.listen, &o.host, &o.port);
        if (*f.token_option) o.token = read_token_file(f.token_file);
    } catch (const std::exception& e) {
        return usage_error("serve", e);
    }
    o.db_path = f.common.db_path;
    o.worker = f.common.worker;
    o.retention.max_age_s = f.retention_days * 86400;
    o.retention.max_studies = f.retention_count;
    // a count is exceeded by the next submissions: look every minute rather than hourly
    if (f.retention_count > 0) o.retention.check_every_s = 60;
    const std::string& bed_cache = f.common.bed_cache;
    const int threads = *f.common.threads_option ? f.common.threads : std::max(1, core_count() / std::max(1, o.workers));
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
        ServiceApp app(o, make_solver_runner(f.common.beds(), threads, f.common.frame_interval_s));
        app_ptr = &app;
        log_line("serve", "listening on http://" + o.host + ":" + std::to_string(app.port()) + " (db " + printable_store_spec(o.db_path) +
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

int work(const WorkerFlags& f) {
    WorkerOptions w = f.worker;
    w.db_path = f.db_path;
    const int threads = *f.threads_option ? f.threads : core_count();
    StopSignal stop;
    SignalWatcher signals([&](int) {
        log_line(w.name, "signal: stopping (a running job goes back to the queue)");
        stop.stop();
    });
    open_store(w.db_path, w.busy_timeout_ms);  // migrate and fail early on a bad path
    Worker worker(w, make_solver_runner(f.beds(), threads, f.frame_interval_s));
    log_line(w.name, "working on " + printable_store_spec(w.db_path) + " (bed cache " + f.bed_cache + ")");
    worker.run(stop);
    log_line(w.name, "stopped");
    return 0;
}

}  // namespace

Command add_serve_command(CLI::App& app) {
    auto f = std::make_shared<ServeFlags>();
    ServeOptions& o = f->options;
    Limits& limits = o.limits;
    CLI::App* sub = app.add_subcommand("serve", "the HTTP API and in-process workers on one store");
    sub->add_option("--listen", f->listen, "address to serve on: HOST:PORT, [V6]:PORT or :PORT (port 0: any free)")
        ->type_name("ADDRESS");
    // two runs at a time where there are two cores: a compact run scales
    // only ~1.4x from 1 to 2 threads; two runs side by side get ~1.5x more done
    o.workers = std::min(2, core_count());
    sub->add_option("--workers", o.workers, "in-process workers, each running one run at a time")
        ->type_name("N")
        ->check(within(0, 64));
    f->token_option = sub->add_option("--token-file", f->token_file,
                                      "file holding the bearer token that writes need; required off loopback")
                          ->type_name("FILE");
    sub->add_option("--max-queued", limits.max_queued, "queued runs before a submission gets 429")
        ->type_name("N")
        ->check(within(1, 1e6));
    sub->add_option("--max-particles", limits.max_particles, "particles of one bed before a submission gets 422")
        ->type_name("N")
        ->check(within(1, 1e8));
    sub->add_option("--max-duration-s", limits.max_duration_s, "simulated time of one run before 422 (s)")
        ->type_name("S")
        ->check(within(0.001, 3600));
    sub->add_option("--max-attempts", limits.max_attempts, "claims of one run before it fails")
        ->type_name("N")
        ->check(within(1, 100));
    sub->add_option("--retention-days", f->retention_days,
                    "delete studies, with their runs and results, this long after their last run ended "
                    "(checked hourly; default: keep them)")
        ->type_name("DAYS")
        ->check(within(0.0001, 36500));
    sub->add_option("--retention-count", f->retention_count,
                    "keep the newest N studies; delete older finished ones, with their runs and results "
                    "(checked every minute; default: keep them)")
        ->type_name("N")
        ->check(within(1, 1e9));
    sub->add_option("--http-threads", o.http_threads, "HTTP threads; a keep-alive connection holds one while open")
        ->type_name("N")
        ->check(within(1, 256));
    add_worker_flags(*sub, f->common, "the cores shared among the workers");
    return {sub, [f] { return serve(*f); }};
}

Command add_worker_command(CLI::App& app) {
    auto f = std::make_shared<WorkerFlags>();
    CLI::App* sub = app.add_subcommand("worker", "a worker process on the store that `serve` uses");
    char host[256] = "host";
    gethostname(host, sizeof host - 1);
    f->worker.name = std::string("worker-") + host + "-" + std::to_string(getpid());
    sub->add_option("--id", f->worker.name, "lease owner name, unique among the workers")
        ->type_name("NAME")
        ->default_str("worker-HOSTNAME-PID");
    add_worker_flags(*sub, *f, "all cores");
    return {sub, [f] { return work(*f); }};
}

}  // namespace snowdem::service
