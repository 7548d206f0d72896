// Claims, leases and ends of jobs, on each backend.
#include "store_backend.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <thread>
#include <vector>

namespace snowdem::test {
namespace {

using service::RunStatus;
using JobQueue = StoreBackend;

service::RunResults results_of(int samples) {
    service::RunResults r;
    for (int i = 0; i < samples; ++i) {
        solver::Sample s;
        s.t_s = 0.001 * i;
        s.position_m = {1.0 * i, 0.5 * i, -0.1};
        s.attack_angle_rad = 0.01 * i;
        s.contacts = i;
        r.record.samples.push_back(s);
    }
    r.record.averages.resize(2);
    r.record.summary.final_lateral_m = 0.25;
    r.record.summary.turn_radius_m = std::numeric_limits<double>::infinity();
    r.record.summary.version = "test";
    r.frames.push_back({0, 0.0, std::string("\x89PNG\r\n", 6)});
    return r;
}

TEST_P(JobQueue, ClaimTakesTheOldestQueuedJobOnce) {
    auto& q = store();
    enqueue_runs(q, 2);
    const auto a = q.claim("w1", 10);
    const auto b = q.claim("w2", 10);
    const auto c = q.claim("w3", 10);
    ASSERT_TRUE(a && b);
    EXPECT_EQ(a->run_id, 1);
    EXPECT_EQ(b->run_id, 2);
    EXPECT_FALSE(c);
    EXPECT_EQ(a->attempt, 1);
    EXPECT_EQ(q.get_run(1)->lease_owner, "w1");
}

TEST_P(JobQueue, SucceedWritesEveryResultRowWithTheStatus) {
    auto& q = store();
    enqueue_runs(q, 1);
    const auto job = q.claim("w1", 10);
    ASSERT_TRUE(job);
    ASSERT_TRUE(q.succeed(*job, "w1", results_of(50)));
    EXPECT_EQ(q.get_run(1)->status, RunStatus::succeeded);
    EXPECT_EQ(count("samples", "run_id = 1"), 50);
    const auto rec = q.read_record(1, true);
    ASSERT_TRUE(rec);
    ASSERT_EQ(rec->samples.size(), 50u);
    EXPECT_DOUBLE_EQ(rec->samples[7].position_m.y(), 3.5);
    EXPECT_DOUBLE_EQ(rec->samples[7].attack_angle_rad, 0.07);
    EXPECT_EQ(rec->samples[7].contacts, 7);
    EXPECT_TRUE(std::isinf(rec->summary.turn_radius_m));  // stored as NULL
    EXPECT_EQ(q.list_frames(1).size(), 1u);
}

TEST_P(JobQueue, ALostLeaseCannotWriteResults) {
    auto& q = store();
    enqueue_runs(q, 1);
    const auto job = q.claim("w1", 0.05);
    ASSERT_TRUE(job);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    EXPECT_EQ(q.reap_expired(), 1);
    EXPECT_EQ(q.get_run(1)->status, RunStatus::queued);
    EXPECT_FALSE(q.succeed(*job, "w1", results_of(5)));
    EXPECT_EQ(count("samples"), 0);
    EXPECT_FALSE(q.renew(*job, "w1", 10, 0.5, "x").held);
}

TEST_P(JobQueue, ExpiredLeasesRequeueThenFailAfterMaxAttempts) {
    auto& q = store();
    enqueue_runs(q, 1);  // max_attempts 2
    for (int attempt = 1; attempt <= 2; ++attempt) {
        const auto job = q.claim("w", 0.01);
        ASSERT_TRUE(job);
        EXPECT_EQ(job->attempt, attempt);
        std::this_thread::sleep_for(std::chrono::milliseconds(30));
        EXPECT_EQ(q.reap_expired(), 1);
    }
    const auto row = q.get_run(1);
    EXPECT_EQ(row->status, RunStatus::failed);
    ASSERT_TRUE(row->error);
    EXPECT_NE(row->error->find("gave up after 2 attempts"), std::string::npos) << *row->error;
    EXPECT_EQ(count("attempts", "outcome = 'lease_expired'"), 2);
}

TEST_P(JobQueue, ReleaseRequeuesWithoutCountingTheAttempt) {
    auto& q = store();
    enqueue_runs(q, 1);
    const auto job = q.claim("w", 10);
    ASSERT_TRUE(q.release(*job, "w"));
    const auto row = q.get_run(1);
    EXPECT_EQ(row->status, RunStatus::queued);
    EXPECT_EQ(row->attempts, 0);
    EXPECT_FALSE(row->lease_owner);
}

TEST_P(JobQueue, RenewReportsProgressAndCancelRequests) {
    auto& q = store();
    enqueue_runs(q, 1);
    const auto job = q.claim("w", 10);
    auto s = q.renew(*job, "w", 10, 0.4, "run b");
    EXPECT_TRUE(s.held);
    EXPECT_FALSE(s.cancel_requested);
    EXPECT_DOUBLE_EQ(q.get_run(1)->progress, 0.4);
    q.request_cancel(1);
    EXPECT_EQ(q.get_run(1)->status, RunStatus::running);
    s = q.renew(*job, "w", 10, 0.5, "run b");
    EXPECT_TRUE(s.cancel_requested);
    EXPECT_TRUE(q.cancel(*job, "w"));
    EXPECT_EQ(q.get_run(1)->status, RunStatus::cancelled);
}

TEST_P(JobQueue, AnEarlierAttemptOfTheSameOwnerCannotCommit) {
    auto& q = store();
    enqueue_runs(q, 1);  // max_attempts 2
    const auto first = q.claim("w", 0.01);
    ASSERT_TRUE(first);
    std::this_thread::sleep_for(std::chrono::milliseconds(30));
    ASSERT_EQ(q.reap_expired(), 1);
    const auto second = q.claim("w", 10);  // the same name claims it again
    ASSERT_TRUE(second);
    EXPECT_EQ(second->attempt, 2);
    // the first attempt's late writes are refused by its attempt, the fencing token
    EXPECT_FALSE(q.renew(*first, "w", 10, 0.9, "late").held);
    EXPECT_FALSE(q.succeed(*first, "w", results_of(5)));
    EXPECT_FALSE(q.fail(*first, "w", "late"));
    EXPECT_EQ(count("samples"), 0);
    EXPECT_EQ(q.get_run(1)->status, RunStatus::running);
    EXPECT_TRUE(q.succeed(*second, "w", results_of(3)));
    EXPECT_EQ(count("samples"), 3);
}

TEST_P(JobQueue, ConcurrentClaimsOnSeparateConnectionsTakeEachRunOnce) {
    constexpr int kRuns = 40, kWorkers = 4;
    enqueue_runs(store(), kRuns);
    std::vector<std::vector<std::int64_t>> claimed(kWorkers);
    std::vector<std::thread> threads;
    for (int w = 0; w < kWorkers; ++w)
        threads.emplace_back([&, w] {
            auto mine = open();
            const std::string name = "w" + std::to_string(w);
            while (auto job = mine->claim(name, 30)) claimed[w].push_back(job->run_id);
        });
    for (auto& t : threads) t.join();
    std::vector<std::int64_t> all;
    for (const auto& c : claimed) all.insert(all.end(), c.begin(), c.end());
    std::sort(all.begin(), all.end());
    ASSERT_EQ(all.size(), static_cast<std::size_t>(kRuns));
    for (int i = 0; i < kRuns; ++i) EXPECT_EQ(all[i], i + 1);  // every run once, none twice
    EXPECT_EQ(count("attempts"), kRuns);
}

TEST_P(JobQueue, MetricsFiguresCountSucceededRunsAndLiveWorkers) {
    auto& q = store();
    enqueue_runs(q, 2);
    const auto job = q.claim("w", 10);
    ASSERT_TRUE(job);
    auto results = results_of(3);
    results.record.summary.particle_steps_per_s = 250.0;
    ASSERT_TRUE(q.succeed(*job, "w", results));
    const auto h = q.job_seconds({1e-9, 3600});
    EXPECT_EQ(h.count, 1);
    ASSERT_EQ(h.at_most.size(), 2u);
    EXPECT_EQ(h.at_most[1], 1);
    EXPECT_LE(h.at_most[0], h.at_most[1]);
    EXPECT_GE(h.sum_s, 0.0);
    EXPECT_DOUBLE_EQ(q.recent_particle_steps_per_s(10), 250.0);
    EXPECT_EQ(q.workers_seen_since(0), 0);
    q.heartbeat("w", 42, 1.0);
    EXPECT_EQ(q.workers_seen_since(0), 1);
    EXPECT_EQ(q.workers_seen_since(1e12), 0);
    const auto c = q.count_by_status();
    EXPECT_EQ(c.succeeded, 1);
    EXPECT_EQ(c.queued, 1);
}

INSTANTIATE_TEST_SUITE_P(Backends, JobQueue, ::testing::ValuesIn(test_backends()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace snowdem::test
