// Claims, leases and ends of jobs on a real SQLite file.
#include "service/store/run_result_rows.h"
#include "service/store/store.h"
#include "service/worker/job_queue.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <thread>

namespace snowdem::test {
namespace {

using service::JobQueue;
using service::RunStatus;
using service::Store;

void enqueue(Store& store, int runs) {
    service::Submission s;
    s.route = "POST /v1/runs";
    s.request_json = "{}";
    s.max_attempts = 2;
    for (int i = 0; i < runs; ++i) s.runs.push_back({0, 0, "b", "key", "{}", "{}"});
    s.respond = [](std::int64_t, const std::vector<std::int64_t>&) { return service::StoredResponse{}; };
    store.submit(s);
}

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

TEST(JobQueue, ClaimTakesTheOldestQueuedJobOnce) {
    TempDir dir;
    Store store(dir.file("q.db"));
    enqueue(store, 2);
    JobQueue q(store.db());
    const auto a = q.claim("w1", 10);
    const auto b = q.claim("w2", 10);
    const auto c = q.claim("w3", 10);
    ASSERT_TRUE(a && b);
    EXPECT_EQ(a->run_id, 1);
    EXPECT_EQ(b->run_id, 2);
    EXPECT_FALSE(c);
    EXPECT_EQ(a->attempt, 1);
    EXPECT_EQ(store.get_run(1)->lease_owner, "w1");
}

TEST(JobQueue, SucceedWritesEveryResultRowWithTheStatus) {
    TempDir dir;
    Store store(dir.file("q.db"));
    enqueue(store, 1);
    JobQueue q(store.db());
    const auto job = q.claim("w1", 10);
    ASSERT_TRUE(job);
    ASSERT_TRUE(q.succeed(*job, "w1", results_of(50)));
    EXPECT_EQ(store.get_run(1)->status, RunStatus::succeeded);
    EXPECT_EQ(count_rows(dir.file("q.db"), "samples", "run_id = 1"), 50);
    const auto rec = service::read_record(store.db(), 1);
    ASSERT_TRUE(rec);
    ASSERT_EQ(rec->samples.size(), 50u);
    EXPECT_DOUBLE_EQ(rec->samples[7].position_m.y(), 3.5);
    EXPECT_DOUBLE_EQ(rec->samples[7].attack_angle_rad, 0.07);
    EXPECT_EQ(rec->samples[7].contacts, 7);
    EXPECT_TRUE(std::isinf(rec->summary.turn_radius_m));  // stored as NULL
    EXPECT_EQ(service::list_frames(store.db(), 1).size(), 1u);
}

TEST(JobQueue, ALostLeaseCannotWriteResults) {
    TempDir dir;
    Store store(dir.file("q.db"));
    enqueue(store, 1);
    JobQueue q(store.db());
    const auto job = q.claim("w1", 0.05);
    ASSERT_TRUE(job);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    EXPECT_EQ(q.reap_expired(), 1);
    EXPECT_EQ(store.get_run(1)->status, RunStatus::queued);
    EXPECT_FALSE(q.succeed(*job, "w1", results_of(5)));
    EXPECT_EQ(count_rows(dir.file("q.db"), "samples"), 0);
    EXPECT_FALSE(q.renew(1, "w1", 10, 0.5, "x").held);
}

TEST(JobQueue, ExpiredLeasesRequeueThenFailAfterMaxAttempts) {
    TempDir dir;
    Store store(dir.file("q.db"));
    enqueue(store, 1);  // max_attempts 2
    JobQueue q(store.db());
    for (int attempt = 1; attempt <= 2; ++attempt) {
        const auto job = q.claim("w", 0.01);
        ASSERT_TRUE(job);
        EXPECT_EQ(job->attempt, attempt);
        std::this_thread::sleep_for(std::chrono::milliseconds(30));
        EXPECT_EQ(q.reap_expired(), 1);
    }
    const auto row = store.get_run(1);
    EXPECT_EQ(row->status, RunStatus::failed);
    ASSERT_TRUE(row->error);
    EXPECT_NE(row->error->find("gave up after 2 attempts"), std::string::npos) << *row->error;
    EXPECT_EQ(count_rows(dir.file("q.db"), "attempts", "outcome = 'lease_expired'"), 2);
}

TEST(JobQueue, ReleaseRequeuesWithoutCountingTheAttempt) {
    TempDir dir;
    Store store(dir.file("q.db"));
    enqueue(store, 1);
    JobQueue q(store.db());
    const auto job = q.claim("w", 10);
    ASSERT_TRUE(q.release(*job, "w"));
    const auto row = store.get_run(1);
    EXPECT_EQ(row->status, RunStatus::queued);
    EXPECT_EQ(row->attempts, 0);
    EXPECT_FALSE(row->lease_owner);
}

TEST(JobQueue, RenewReportsProgressAndCancelRequests) {
    TempDir dir;
    Store store(dir.file("q.db"));
    enqueue(store, 1);
    JobQueue q(store.db());
    const auto job = q.claim("w", 10);
    auto s = q.renew(1, "w", 10, 0.4, "run b");
    EXPECT_TRUE(s.held);
    EXPECT_FALSE(s.cancel_requested);
    EXPECT_DOUBLE_EQ(store.get_run(1)->progress, 0.4);
    store.request_cancel(1);
    EXPECT_EQ(store.get_run(1)->status, RunStatus::running);
    s = q.renew(1, "w", 10, 0.5, "run b");
    EXPECT_TRUE(s.cancel_requested);
    EXPECT_TRUE(q.cancel(*job, "w"));
    EXPECT_EQ(store.get_run(1)->status, RunStatus::cancelled);
}

}  // namespace
}  // namespace snowdem::test
