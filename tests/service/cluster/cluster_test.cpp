// A cluster on one PostgreSQL store: the server in-process, `snowdem worker`
// processes beside it, and the faults a worker on another machine meets
// (killed, paused past its lease). Runs only on the test server
// (ctest's cluster_tests_postgresql).
#include "../store/pg_test_schema.h"
#include "../server_fixture.h"

#include <signal.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <thread>

namespace snowdem::test {
namespace {

using nlohmann::json;

class ClusterTest : public ServerTest {
protected:
    void SetUp() override {
        const std::string url = postgres_test_url();
        if (url.empty()) {
            if (postgres_required()) FAIL() << "no PostgreSQL test server in CI: every backend must be tested";
            GTEST_SKIP() << "no PostgreSQL test server (ctest's cluster_tests_postgresql starts one)";
        }
        pg_ = std::make_unique<PgTestSchema>(url);
        start_server(test_serve_options(pg_->spec(), 0));
    }
    void TearDown() override {
        stop_server();
        pg_.reset();
    }
    std::vector<std::string> worker_args(const std::string& id, double lease_s = 1.5, double poll_s = 0.05) {
        return {"worker", "--db", pg_->spec(), "--bed-cache", shared_bed_cache(), "--id", id, "--threads", "1",
                "--lease-s", std::to_string(lease_s), "--renew-s", "0.1", "--poll-s", std::to_string(poll_s)};
    }
    long submit_run(const json& body) {
        auto res = post_json("/v1/runs", body);
        if (!res || res->status != 202) {
            ADD_FAILURE() << "POST /v1/runs: " << (res ? res->body : "no response");
            return -1;
        }
        return json::parse(res->body)["id"].get<long>();
    }
    std::string worker_of(long id) {
        const json r = get_json("/v1/runs/" + std::to_string(id));
        return r["worker"].is_string() ? r["worker"].get<std::string>() : "";
    }
    long attempts(long id, const std::string& worker, const std::string& outcome) {
        return pg_->count("attempts", "run_id = " + std::to_string(id) + " AND worker = '" + worker +
                                          "' AND outcome = '" + outcome + "'");
    }

    std::unique_ptr<PgTestSchema> pg_;
};

TEST_F(ClusterTest, TwoWorkerProcessesFinishAStudyWithEachRunCommittedOnce) {
    auto res = post_json("/v1/studies", tiny_study(4));
    ASSERT_TRUE(res);
    ASSERT_EQ(res->status, 202) << res->body;
    const json ids = json::parse(res->body)["run_ids"];
    Child a(worker_args("wa")), b(worker_args("wb"));
    for (const auto& id : ids) ASSERT_TRUE(wait_run(id.get<long>(), "succeeded", 120)) << "run " << id;
    EXPECT_EQ(pg_->count("attempts", "outcome = 'succeeded'"), 4);
    EXPECT_EQ(pg_->count("attempts"), 4);  // no run claimed twice
    EXPECT_EQ(pg_->count("summaries"), 4);
    EXPECT_GT(pg_->count("frames"), 0);
}

TEST_F(ClusterTest, WorkersOnTwoHostsGetTheStudysBedFromTheStore) {
    auto res = post_json("/v1/studies", tiny_study(2));
    ASSERT_TRUE(res);
    ASSERT_EQ(res->status, 202) << res->body;
    const json ids = json::parse(res->body)["run_ids"];
    // two hosts: a bed cache each, both empty
    TempDir host_a, host_b;
    auto on_host = [&](const std::string& id, const std::string& cache) {
        std::vector<std::string> args = worker_args(id);
        args[4] = cache;  // --bed-cache
        return args;
    };
    Child a(on_host("wa", host_a.path())), b(on_host("wb", host_b.path()));
    for (const auto& id : ids) ASSERT_TRUE(wait_run(id.get<long>(), "succeeded", 120)) << "run " << id;
    EXPECT_EQ(pg_->count("beds"), 1);
    EXPECT_EQ(pg_->count("bed_builds"), 0);
    // each host that ran a run keeps its copy
    long hosts_with_the_bed = 0;
    for (const TempDir* host : {&host_a, &host_b})
        for (const auto& e : std::filesystem::directory_iterator(host->path()))
            hosts_with_the_bed += e.path().extension() == ".bin";
    EXPECT_GE(hosts_with_the_bed, 1);
}

TEST_F(ClusterTest, AWorkerPausedPastItsLeaseCannotCommitWhenItContinues) {
    const long id = submit_run(long_run());
    Child paused(worker_args("paused"));
    ASSERT_TRUE(wait_run(id, "running", 60));
    ASSERT_EQ(worker_of(id), "paused");
    // paused once past its bed: one stopped while it builds the bed holds the
    // bed's lock, and the rescuer would first wait out --bed-lock-stale-s
    ASSERT_TRUE(wait_for(
        [&] {
            const json run = get_json("/v1/runs/" + std::to_string(id));
            return run["phase"].is_string() && run["phase"].get<std::string>().rfind("run ", 0) == 0;
        },
        60));
    paused.signal(SIGSTOP);  // as a partitioned machine: alive, silent
    std::this_thread::sleep_for(std::chrono::milliseconds(2500));  // past its 1.5 s lease
    Child rescuer(worker_args("rescuer"));
    ASSERT_TRUE(wait_run(id, "succeeded", 120));
    EXPECT_EQ(worker_of(id), "rescuer");
    const long samples = pg_->count("samples", "run_id = " + std::to_string(id));
    ASSERT_GT(samples, 0);
    paused.signal(SIGCONT);
    // its renewal and any commit carry attempt 1; the run is at attempt 2
    std::this_thread::sleep_for(std::chrono::milliseconds(2000));
    EXPECT_TRUE(paused.running()) << "the paused worker must survive losing its run";
    EXPECT_EQ(attempts(id, "paused", "lease_expired"), 1);
    EXPECT_EQ(attempts(id, "paused", "succeeded"), 0);
    EXPECT_EQ(attempts(id, "rescuer", "succeeded"), 1);
    EXPECT_EQ(pg_->count("summaries", "run_id = " + std::to_string(id)), 1);
    EXPECT_EQ(pg_->count("samples", "run_id = " + std::to_string(id)), samples);
    EXPECT_EQ(get_json("/v1/runs/" + std::to_string(id))["status"], "succeeded");
}

TEST_F(ClusterTest, AKilledWorkersRunIsReleasedAfterItsLeaseAndCommittedOnce) {
    const long id = submit_run(long_run());
    Child doomed(worker_args("doomed"));
    ASSERT_TRUE(wait_run(id, "running", 60));
    doomed.signal(SIGKILL);
    ASSERT_FALSE(doomed.wait(10));  // died by the signal
    Child rescuer(worker_args("rescuer"));
    ASSERT_TRUE(wait_run(id, "succeeded", 120));
    EXPECT_EQ(attempts(id, "doomed", "lease_expired"), 1);
    EXPECT_EQ(attempts(id, "rescuer", "succeeded"), 1);
    EXPECT_EQ(pg_->count("summaries", "run_id = " + std::to_string(id)), 1);
}

TEST_F(ClusterTest, AnIdleWorkerIsWokenByNotifyLongBeforeItsPoll) {
    Child idle(worker_args("idle", 15.0, /*poll_s=*/20.0));
    ASSERT_TRUE(wait_for([&] { return pg_->count("workers", "name = 'idle'") == 1; }, 20));
    std::this_thread::sleep_for(std::chrono::milliseconds(1000));  // past its first claim: now LISTENing
    const long id = submit_run(tiny_run());
    // polling would leave the run queued for up to 20 s
    EXPECT_TRUE(wait_for([&] { return run_status(id) != "queued"; }, 5.0));
    EXPECT_TRUE(wait_run(id, "succeeded", 60));
}

/// A PostgreSQL server of the test's own (pg_test_server.sh), to crash and restart.
class OwnServer {
public:
    OwnServer() : dir_("/tmp/snowdem-pg-crash-" + std::to_string(::getpid())) { ok_ = script("start"); }
    ~OwnServer() {
        script("stop");
        for (const char* action : {"start", "crash", "resume", "stop"}) std::remove((dir_ + "-" + action + ".log").c_str());
    }
    bool ok() const { return ok_; }
    bool script(const std::string& action) {
        const std::string cmd = "bash '" SNOWDEM_SOURCE_DIR "/tests/service/store/pg_test_server.sh' " + action + " '" +
                                dir_ + "' > '" + dir_ + "-" + action + ".log' 2>&1";
        return std::system(cmd.c_str()) == 0;
    }
    std::string url() const { return "postgresql://snowdem@/snowdem_test?host=" + dir_ + "&port=5432"; }

private:
    std::string dir_;
    bool ok_ = false;
};

TEST_F(ClusterTest, ThePostgresqlServerCrashingMidRunLosesNothingAndCommitsTheRunOnce) {
    OwnServer db;
    ASSERT_TRUE(db.ok()) << "pg_test_server.sh start failed";
    stop_server();  // this test's server works on its own database
    auto own = std::make_unique<PgTestSchema>(db.url());
    start_server(test_serve_options(own->spec(), 0));
    const long running = submit_run(long_run());
    const long queued = submit_run(tiny_run());
    std::vector<std::string> args = worker_args("w");
    args[2] = own->spec();
    Child worker(args);
    ASSERT_TRUE(wait_run(running, "running", 60));
    ASSERT_TRUE(db.script("crash"));
    auto down = http().Get(("/v1/runs/" + std::to_string(running)).c_str());
    ASSERT_TRUE(down);
    EXPECT_EQ(down->status, 503) << down->body;
    std::this_thread::sleep_for(std::chrono::milliseconds(1000));
    ASSERT_TRUE(db.script("resume"));
    ASSERT_TRUE(wait_run(running, "succeeded", 120));
    ASSERT_TRUE(wait_run(queued, "succeeded", 120));
    EXPECT_TRUE(worker.running());
    for (long id : {running, queued}) {
        EXPECT_EQ(own->count("summaries", "run_id = " + std::to_string(id)), 1) << "run " << id;
        EXPECT_EQ(own->count("attempts", "run_id = " + std::to_string(id) + " AND outcome = 'succeeded'"), 1)
            << "run " << id;
    }
    worker.signal(SIGTERM);
    EXPECT_EQ(worker.wait(20), 0);
    stop_server();
    own.reset();
}

}  // namespace
}  // namespace snowdem::test
