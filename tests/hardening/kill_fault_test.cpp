// kill -9 at random points of a run, of `snowdem worker` processes and of the
// `snowdem serve` process: every accepted run ends succeeded after re-claim or
// restart, none runs to completion twice, no partial result shows as complete,
// and the database passes PRAGMA integrity_check after every kill.
// Trials: $SNOWDEM_FAULT_TRIALS (default 10 each); seed: $SNOWDEM_FAULT_SEED.
#include "harden_support.h"
#include "server_fixture.h"

#include <signal.h>

#include <iostream>
#include <thread>

namespace snowdem::test {
namespace {

using nlohmann::json;

constexpr double kLeaseS = 0.6;       // short, so a killed claim is re-queued quickly
constexpr double kMaxKillDelayS = 2.5;  // a tiny run takes about 1-2 s: kills land before, in and after it

void sleep_s(double s) { std::this_thread::sleep_for(std::chrono::duration<double>(s)); }

/// Where the kill landed, for the log: the victim's run, its phase and progress.
std::string kill_point(const std::string& db, const std::string& owner) {
    const std::string where = "FROM runs WHERE status = 'running' AND lease_owner = '" + owner + "'";
    const std::string id = query_text(db, "SELECT id " + where);
    if (id.empty()) return "idle or between runs";
    return "run " + id + " phase " + query_text(db, "SELECT coalesce(phase, '-') " + where) + " progress " +
           query_text(db, "SELECT round(progress, 2) " + where);
}

void expect_consistent(const std::string& db, int trial, int* survived) {
    const auto problems = audit_results(db);
    const std::string integrity = integrity_check(db);
    for (const auto& p : problems) ADD_FAILURE() << "trial " << trial << ": " << p;
    EXPECT_EQ(integrity, "ok") << "trial " << trial;
    if (problems.empty() && integrity == "ok") ++*survived;
}

/// Every run succeeded, once, with one succeeded attempt; printed as a figure.
void expect_all_succeeded_once(const std::string& db, long expected_runs) {
    EXPECT_EQ(count_rows(db, "runs"), expected_runs);
    EXPECT_EQ(count_rows(db, "runs", "status != 'succeeded'"), 0)
        << query_text(db, "SELECT group_concat(id || ':' || status || ':' || coalesce(error, ''), '; ') FROM runs "
                          "WHERE status != 'succeeded'");
    EXPECT_EQ(count_rows(db, "attempts", "outcome = 'succeeded'"), expected_runs);
    EXPECT_EQ(count_rows(db, "attempts", "ended_at IS NULL"), 0);
    EXPECT_EQ(count_rows(db, "summaries"), expected_runs);
    for (const auto& p : audit_results(db)) ADD_FAILURE() << p;
    EXPECT_EQ(integrity_check(db), "ok");
}

class KillFaultTest : public ServerTest {};

TEST_F(KillFaultTest, WorkerKilledAtRandomPointsLosesNoRunAndRunsNoneTwice) {
    service::ServeOptions options = test_serve_options(db(), 0);  // the API only; work in child processes
    options.limits.max_attempts = 100;                             // kills must not exhaust the attempts
    start_server(options);
    auto submit = [&] {  // long_run(): seconds of wall time, so most kills land mid-run
        auto res = post_json("/v1/runs", long_run());
        if (!res || res->status != 202) ADD_FAILURE() << "submission refused";
    };
    for (int i = 0; i < 2; ++i) submit();

    std::mt19937 rng = fault_rng();
    std::uniform_real_distribution<double> delay(0.05, kMaxKillDelayS);
    const int trials = fault_trials(10);
    int survived = 0;
    for (int trial = 0; trial < trials; ++trial) {
        if (count_rows(db(), "runs", "status != 'succeeded'") < 2) submit();  // keep work to kill
        const std::string name = "victim-" + std::to_string(trial);
        Child victim(fast_worker_args(db(), name, kLeaseS));
        sleep_s(delay(rng));
        const std::string where = kill_point(db(), name);
        victim.signal(SIGKILL);
        victim.wait(5);
        std::cout << "[ kill -9 worker ] trial " << trial << ": " << where << "\n";
        expect_consistent(db(), trial, &survived);
    }
    Child rescuer(fast_worker_args(db(), "rescuer", 3.0));
    const long runs = count_rows(db(), "runs");
    EXPECT_TRUE(wait_for([&] { return count_rows(db(), "runs", "status = 'succeeded'") == runs; }, 120));
    expect_all_succeeded_once(db(), runs);
    std::cout << "[ kill -9 worker ] survived " << survived << " / " << trials << " trials; " << runs
              << " runs, attempts " << count_rows(db(), "attempts") << ", lease_expired "
              << count_rows(db(), "attempts", "outcome = 'lease_expired'") << "\n";
    EXPECT_EQ(survived, trials);
    rescuer.signal(SIGTERM);
    EXPECT_EQ(rescuer.wait(10), 0);
}

TEST_F(KillFaultTest, ServerKilledAtRandomPointsLosesNoAcceptedRun) {
    const std::vector<std::string> serve_args = {"--workers", "1", "--lease-s", std::to_string(kLeaseS),
                                                 "--renew-s", "0.1", "--poll-s", "0.05", "--max-attempts", "100"};
    std::mt19937 rng = fault_rng();
    std::uniform_real_distribution<double> delay(0.05, kMaxKillDelayS);
    const int trials = fault_trials(10);
    int survived = 0;
    std::vector<long> accepted;
    for (int trial = 0; trial < trials; ++trial) {
        ServeProcess serve(db(), serve_args);
        ASSERT_TRUE(serve.started()) << "trial " << trial << ": serve did not start";
        httplib::Client c("127.0.0.1", serve.port());
        c.set_read_timeout(5, 0);
        auto res = c.Post("/v1/runs", tiny_run(0.3, "t" + std::to_string(trial)).dump(), "application/json");
        ASSERT_TRUE(res);
        ASSERT_EQ(res->status, 202) << res->body;
        accepted.push_back(json::parse(res->body)["id"].get<long>());
        // a second submission races the kill: if it was answered 202 it must survive
        const double kill_after = delay(rng);
        std::thread racer([&] {
            sleep_s(kill_after * 0.9);
            httplib::Client r("127.0.0.1", serve.port());
            auto late = r.Post("/v1/runs", tiny_run(0.3, "race").dump(), "application/json");
            if (late && late->status == 202) accepted.push_back(json::parse(late->body)["id"].get<long>());
        });
        sleep_s(kill_after);
        const std::string where = kill_point(db(), "serve-" + std::to_string(serve.child().pid()));
        serve.child().signal(SIGKILL);
        serve.child().wait(5);
        racer.join();
        std::cout << "[ kill -9 serve ] trial " << trial << " after " << kill_after << " s: " << where << "\n";
        expect_consistent(db(), trial, &survived);
        for (long id : accepted) EXPECT_EQ(count_rows(db(), "runs", "id = " + std::to_string(id)), 1) << "run " << id;
    }
    ServeProcess last(db(), serve_args);
    ASSERT_TRUE(last.started());
    const long runs = count_rows(db(), "runs");
    EXPECT_GE(runs, static_cast<long>(accepted.size()));
    EXPECT_TRUE(wait_for([&] { return count_rows(db(), "runs", "status = 'succeeded'") == runs; }, 120));
    expect_all_succeeded_once(db(), runs);
    std::cout << "[ kill -9 serve ] survived " << survived << " / " << trials << " trials; " << accepted.size()
              << " accepted runs (" << runs << " stored), attempts " << count_rows(db(), "attempts") << "\n";
    EXPECT_EQ(survived, trials);
    last.child().signal(SIGTERM);
    EXPECT_EQ(last.child().wait(20), 0);
}

}  // namespace
}  // namespace snowdem::test
