// cluster_bench: a 16-run study of short runs on one PostgreSQL store, worked
// by 1, 2 and 4 `snowdem worker` processes of one thread each: wall time,
// throughput and scaling efficiency; then the store's own cost of a run, its
// claim and its commit (the results of a run of the study, frames apart),
// timed in this process. Not a test: a quiet machine gives figures to quote.
//
//     cluster_bench --db postgresql://snowdem@/snowdem_test?host=/tmp/pg   # 16 runs of 0.3 s, 1 2 4 workers
//     cluster_bench --db URL --runs 4 --duration-s 0.05 --workers 1,2      # a smoke run
//     cluster_bench --db URL --frame-interval-s 0                          # runs without frames
//
// Each worker count gets a schema of its own in the database (dropped after),
// and the bed is settled once before the clock starts (every worker loads it).
#include "service/api/submission.h"
#include "service/store/open_store.h"
#include "../service/store/pg_test_schema.h"
#include "../service/test_support.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

using namespace snowdem;
using Clock = std::chrono::steady_clock;

namespace {

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

struct Settings {
    std::string db;
    int runs = 16;
    double duration_s = 0.3;
    std::vector<int> workers = {1, 2, 4};
    std::string bed_cache = "bed-cache";
    std::string frame_interval_s = "0.05";  ///< the workers' --frame-interval-s (0: no frames)
};

/// `runs` boards (16 at most a study) on one small bed, `duration_s` each.
std::string study_body(const Settings& s) {
    nlohmann::json study = test::tiny_study(s.runs, s.duration_s);
    study["name"] = "cluster_bench";
    return study.dump();
}

/// Enqueues the study in the store at `spec`; returns the count of runs.
std::size_t submit(const std::string& spec, const std::string& body) {
    const service::PreparedSubmission p = service::prepare_study(body, service::Limits{});
    if (p.rejection) throw std::runtime_error("the study is refused: " + p.rejection->body);
    service::Submission sub;
    sub.route = "POST /v1/studies";
    sub.request_json = p.request_json;
    sub.study = p.study;
    sub.runs = p.runs;
    sub.respond = [](std::int64_t, const std::vector<std::int64_t>&) { return service::StoredResponse{}; };
    service::open_store(spec)->submit(sub);
    return p.runs.size();
}

std::vector<std::string> worker_args(const Settings& s, const std::string& spec, const std::string& id) {
    return {"worker", "--db", spec, "--bed-cache", s.bed_cache, "--id", id, "--threads", "1", "--poll-s", "0.5",
            "--frame-interval-s", s.frame_interval_s};
}

/// Waits until every run of the store at `spec` has ended; false on a failed run or after `timeout_s`.
bool wait_all_done(const std::string& spec, double timeout_s) {
    auto store = service::open_store(spec, 5000, false);
    const auto t0 = Clock::now();
    while (seconds_since(t0) < timeout_s) {
        const service::StatusCounts c = store->count_by_status();
        if (c.failed + c.cancelled > 0) return false;
        if (c.queued + c.running == 0) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return false;
}

/// Wall time of the study with `n` workers, from their start to the last commit (s); < 0 on failure.
double study_wall_s(const Settings& s, const std::string& url, int n) {
    test::PgTestSchema schema(url);
    const std::size_t runs = submit(schema.spec(), study_body(s));
    const auto t0 = Clock::now();
    std::vector<std::unique_ptr<test::Child>> workers;
    for (int i = 0; i < n; ++i)
        workers.push_back(std::make_unique<test::Child>(worker_args(s, schema.spec(), "bench-" + std::to_string(i + 1)),
                                                        "/dev/null", "/dev/null"));
    const bool done = wait_all_done(schema.spec(), 60.0 * double(runs));
    const double wall_s = seconds_since(t0);
    for (auto& w : workers) w->signal(SIGTERM), w->wait(30);
    return done ? wall_s : -1;
}

struct Percentiles {
    double p50_ms, p95_ms, max_ms;
};
Percentiles percentiles(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    auto at = [&](double q) { return 1e3 * v[std::min(v.size() - 1, std::size_t(q * double(v.size())))]; };
    return {at(0.5), at(0.95), 1e3 * v.back()};
}

/// The store's share of a run: claim, then commit of a real run's results
/// (record and summary; frames apart), `runs` times in one process.
void store_overhead(const Settings& s, const std::string& url) {
    test::PgTestSchema schema(url);
    submit(schema.spec(), study_body(Settings{s.db, 1, s.duration_s, {1}, s.bed_cache, s.frame_interval_s}));
    {
        test::Child one(worker_args(s, schema.spec(), "bench-results"), "/dev/null", "/dev/null");
        if (!wait_all_done(schema.spec(), 120)) throw std::runtime_error("the run for its results did not succeed");
        one.signal(SIGTERM), one.wait(30);
    }
    auto store = service::open_store(schema.spec(), 5000, false);
    service::RunResults results;
    results.record = *store->read_record(1, /*with_samples=*/true);
    submit(schema.spec(), study_body(s));
    std::vector<double> claim_s, commit_s;
    for (int i = 0; i < s.runs; ++i) {
        auto t0 = Clock::now();
        const auto job = store->claim("bench", 60);
        claim_s.push_back(seconds_since(t0));
        if (!job) throw std::runtime_error("nothing to claim");
        t0 = Clock::now();
        if (!store->succeed(*job, "bench", results)) throw std::runtime_error("the commit was refused");
        commit_s.push_back(seconds_since(t0));
    }
    std::vector<double> both(claim_s.size());
    for (std::size_t i = 0; i < both.size(); ++i) both[i] = claim_s[i] + commit_s[i];
    std::printf("\nstore overhead a run (%d runs, %zu samples a run, frames apart): p50 / p95 / max ms\n", s.runs,
                results.record.samples.size());
    for (const auto& [name, v] : {std::pair{"claim", claim_s}, std::pair{"commit", commit_s}, std::pair{"claim + commit", both}}) {
        const Percentiles p = percentiles(v);
        std::printf("  %-16s %8.2f %8.2f %8.2f\n", name, p.p50_ms, p.p95_ms, p.max_ms);
    }
    std::printf("  target: claim + commit <= 50 ms\n");
}

}  // namespace

int main(int argc, char** argv) {
    Settings s;
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string a = argv[i], v = argv[i + 1];
        if (a == "--db") s.db = v;
        else if (a == "--runs") s.runs = std::clamp(std::atoi(v.c_str()), 1, 16);
        else if (a == "--duration-s") s.duration_s = std::atof(v.c_str());
        else if (a == "--bed-cache") s.bed_cache = v;
        else if (a == "--frame-interval-s") s.frame_interval_s = v;
        else if (a == "--workers") {
            s.workers.clear();
            std::stringstream in(v);
            for (std::string n; std::getline(in, n, ',');) s.workers.push_back(std::max(1, std::atoi(n.c_str())));
        } else {
            s.db.clear();
            break;
        }
    }
    if (s.db.empty() || s.workers.empty()) {
        std::fprintf(stderr, "usage: cluster_bench --db POSTGRESQL_URL [--runs N<=16] [--duration-s S] "
                             "[--workers 1,2,4] [--bed-cache DIR] [--frame-interval-s S]\n");
        return 2;
    }
    std::printf("cluster_bench: %d runs of %.3g s on a 0.6 x 0.5 m bed, frames every %s s, workers of 1 thread, %u cores\n",
                s.runs, s.duration_s, s.frame_interval_s.c_str(), std::thread::hardware_concurrency());
    // settle the bed once, outside the clock
    if (study_wall_s(Settings{s.db, 1, s.duration_s, {1}, s.bed_cache, s.frame_interval_s}, s.db, 1) < 0) {
        std::fprintf(stderr, "cluster_bench: the warm-up run failed\n");
        return 1;
    }
    std::printf("%-8s %10s %14s %12s\n", "workers", "wall_s", "runs_per_min", "efficiency");
    double one_s = 0;
    for (int n : s.workers) {
        const double wall_s = study_wall_s(s, s.db, n);
        if (wall_s < 0) {
            std::fprintf(stderr, "cluster_bench: a run failed with %d workers\n", n);
            return 1;
        }
        if (n == s.workers.front()) one_s = wall_s * n;  // the single-worker time, from the first row
        std::printf("%-8d %10.2f %14.1f %12.2f\n", n, wall_s, 60.0 * s.runs / wall_s, one_s / (n * wall_s));
        std::fflush(stdout);
    }
    std::printf("efficiency: T(first row) x its workers / (N x T(N)); 1 = linear\n");
    store_overhead(s, s.db);
    return 0;
}
