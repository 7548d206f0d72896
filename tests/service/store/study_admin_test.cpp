// The study list (its metric sort among them), a study's cancel, the delete of
// runs and studies and the retention limit's purge, on each backend.
#include "store_backend.h"

#include "service/common/clock.h"

#include <gtest/gtest.h>

namespace snowdem::test {
namespace {

using service::RunStatus;
using service::StudyQuery;
using StudyAdmin = StoreBackend;

service::Submission study_submission(const std::string& name, int runs, std::optional<std::string> key = {}) {
    service::Submission s;
    s.route = "POST /v1/studies";
    s.idempotency_key = std::move(key);
    s.request_json = "{\"name\":\"" + name + "\"}";
    s.study = service::NewStudy{name, s.request_json, "{}", 1};
    for (int i = 0; i < runs; ++i) s.runs.push_back({i, 0, "b" + std::to_string(i), "key", "{}", "{}"});
    s.respond = [](std::int64_t study, const std::vector<std::int64_t>&) {
        return service::StoredResponse{202, "{}", "/v1/studies/" + std::to_string(study)};
    };
    return s;
}

service::RunResults some_results() {
    service::RunResults r;
    r.record.samples.resize(4);
    r.record.averages.resize(2);
    r.record.summary.version = "test";
    r.frames.push_back({0, 0.0, std::string("\x89PNG\r\n", 6)});
    r.files.push_back({"board.stl", "model/stl", "solid"});
    return r;
}

std::vector<std::int64_t> ids_of(const service::StudyPage& p) {
    std::vector<std::int64_t> ids;
    for (const auto& s : p.studies) ids.push_back(s.id);
    return ids;
}

TEST_P(StudyAdmin, ListCountsRunsByStatusAndDerivesTheStudyStatus) {
    auto& st = store();
    st.submit(study_submission("Alpha board", 2));  // study 1, runs 1-2
    st.submit(study_submission("beta", 3));         // study 2, runs 3-5
    ASSERT_TRUE(st.claim("w", 10));                  // run 1: study 1 running
    ASSERT_TRUE(st.request_cancel(2));               // run 2 cancelled
    const auto all = st.list_studies({});
    ASSERT_EQ(all.studies.size(), 2u);
    EXPECT_EQ(ids_of(all), (std::vector<std::int64_t>{2, 1}));  // newest first by default
    const auto& alpha = all.studies[1];
    EXPECT_EQ(alpha.name, "Alpha board");
    EXPECT_EQ(alpha.status, "running");
    EXPECT_EQ(alpha.runs.running, 1);
    EXPECT_EQ(alpha.runs.cancelled, 1);
    EXPECT_EQ(alpha.runs.total(), 2);
    EXPECT_EQ(all.studies[0].status, "queued");
    EXPECT_EQ(all.studies[0].runs.queued, 3);
    EXPECT_FALSE(all.next_offset);
}

TEST_P(StudyAdmin, ListFiltersByStatusAndNameAndSorts) {
    auto& st = store();
    st.submit(study_submission("Alpha board", 1));
    st.submit(study_submission("beta", 1));
    st.submit(study_submission("alphabet", 1));
    ASSERT_TRUE(st.request_cancel(2));  // beta's only run: cancelled
    StudyQuery q;
    q.name_contains = "ALPHA";
    EXPECT_EQ(ids_of(st.list_studies(q)), (std::vector<std::int64_t>{3, 1}));
    q.sort = service::StudySort::name;
    EXPECT_EQ(ids_of(st.list_studies(q)), (std::vector<std::int64_t>{1, 3}));
    q = {};
    q.status = "cancelled";
    EXPECT_EQ(ids_of(st.list_studies(q)), (std::vector<std::int64_t>{2}));
    q = {};
    q.sort = service::StudySort::status;  // cancelled < queued
    EXPECT_EQ(ids_of(st.list_studies(q)), (std::vector<std::int64_t>{2, 1, 3}));
    q.sort = service::StudySort::created_at;
    EXPECT_EQ(ids_of(st.list_studies(q)), (std::vector<std::int64_t>{1, 2, 3}));
}

TEST_P(StudyAdmin, ListPagesWithoutGapsOrRepeats) {
    auto& st = store();
    for (int i = 0; i < 5; ++i) st.submit(study_submission("s" + std::to_string(i), 1));
    StudyQuery q;
    q.limit = 2;
    std::vector<std::int64_t> seen;
    for (int page = 0; page < 5; ++page) {
        const auto p = st.list_studies(q);
        for (const auto& s : p.studies) seen.push_back(s.id);
        if (!p.next_offset) break;
        q.offset = *p.next_offset;
    }
    EXPECT_EQ(seen, (std::vector<std::int64_t>{5, 4, 3, 2, 1}));
}

/// Claims the oldest queued run and succeeds it with this final Y and attack angle.
void succeed_next(service::Store& st, double final_lateral_m, double attack_rad) {
    const auto job = st.claim("w", 10);
    ASSERT_TRUE(job);
    auto results = some_results();
    results.record.summary.final_lateral_m = final_lateral_m;
    results.record.summary.mean_attack_angle_rad = attack_rad;
    ASSERT_TRUE(st.succeed(*job, "w", results));
}

TEST_P(StudyAdmin, ListSortsByAMetricsMeanOverSucceededRunsWithStudiesWithoutOneLast) {
    auto& st = store();
    st.submit(study_submission("one", 1));    // run 1
    st.submit(study_submission("two", 2));    // runs 2-3
    st.submit(study_submission("none", 1));   // run 4: never succeeds
    st.submit(study_submission("three", 1));  // run 5
    succeed_next(st, 0.5, 0.1);
    succeed_next(st, 0.1, 0.0);
    succeed_next(st, 0.3, 0.0);
    ASSERT_TRUE(st.request_cancel(4));
    succeed_next(st, -0.25, 0.0);
    StudyQuery q;
    q.metric = "final_lateral_m";
    q.sort = service::StudySort::metric;
    auto page = st.list_studies(q);
    EXPECT_EQ(ids_of(page), (std::vector<std::int64_t>{4, 2, 1, 3}));  // -0.25, mean(0.1, 0.3), 0.5, none
    ASSERT_EQ(page.studies.size(), 4u);
    ASSERT_TRUE(page.studies[1].metric);
    EXPECT_NEAR(*page.studies[1].metric, 0.2, 1e-15);  // the mean of two doubles, one rounding
    EXPECT_FALSE(page.studies[3].metric);
    q.sort = service::StudySort::metric_desc;
    EXPECT_EQ(ids_of(st.list_studies(q)), (std::vector<std::int64_t>{1, 2, 4, 3}));  // none last either way
    // in the table's unit: degrees
    q.metric = "mean_attack_angle_deg";
    page = st.list_studies(q);
    EXPECT_EQ(ids_of(page), (std::vector<std::int64_t>{1, 4, 2, 3}));  // 4 and 2 tie at 0: by id, descending
    ASSERT_TRUE(page.studies[0].metric);
    EXPECT_NEAR(*page.studies[0].metric, 0.1 * 180 / 3.14159265358979323846, 1e-12);
    // paged in that order
    q.limit = 3;
    page = st.list_studies(q);
    EXPECT_EQ(ids_of(page), (std::vector<std::int64_t>{1, 4, 2}));
    ASSERT_TRUE(page.next_offset);
    q.offset = *page.next_offset;
    EXPECT_EQ(ids_of(st.list_studies(q)), (std::vector<std::int64_t>{3}));
    // another sort lists no metric
    EXPECT_FALSE(st.list_studies({}).studies[0].metric);
}

TEST_P(StudyAdmin, RetentionDeletesOnlyStudiesThatEndedBeforeTheCutOff) {
    auto& st = store();
    st.submit(study_submission("ended", 2));    // runs 1-2, cancelled below
    st.submit(study_submission("running", 2));  // runs 3-4
    st.submit(study_submission("empty", 0));
    ASSERT_TRUE(st.cancel_study(1));
    ASSERT_TRUE(st.claim("w", 10));  // run 3 runs: study 2 is not finished
    ASSERT_TRUE(st.request_cancel(4));
    // everything here ended just now: a cut-off an hour ago keeps it all
    EXPECT_TRUE(st.delete_studies_finished_before(service::unix_now_s() - 3600).empty());
    EXPECT_EQ(count("studies"), 3);
    const auto deleted = st.delete_studies_finished_before(service::unix_now_s() + 60);
    EXPECT_EQ(deleted, (std::vector<std::int64_t>{1, 3}));
    EXPECT_FALSE(st.get_study(1));
    EXPECT_FALSE(st.get_study(3));
    ASSERT_TRUE(st.get_study(2));
    EXPECT_EQ(count("runs"), 2);
    EXPECT_EQ(count("runs", "study_id = 1"), 0);
}

TEST_P(StudyAdmin, RetentionByCountKeepsTheNewestAndEveryUnfinishedStudy) {
    auto& st = store();
    for (const char* name : {"s1", "s2", "s3", "s4", "s5"}) st.submit(study_submission(name, 1));  // run k: study k
    const auto job = st.claim("w", 10);  // run 1
    ASSERT_TRUE(job);
    ASSERT_TRUE(st.succeed(*job, "w", some_results()));
    ASSERT_EQ(count("frames"), 1);
    ASSERT_TRUE(st.claim("w", 10));  // run 2 runs: study 2 is not finished
    ASSERT_TRUE(st.cancel_study(3));
    // studies 4 and 5 are the newest two (queued: kept either way); of 1-3 the finished go
    EXPECT_EQ(st.delete_studies_beyond_newest(2), (std::vector<std::int64_t>{1, 3}));
    EXPECT_FALSE(st.get_study(1));
    EXPECT_FALSE(st.get_study(3));
    for (std::int64_t id : {2, 4, 5}) EXPECT_TRUE(st.get_study(id)) << id;
    for (const char* table : {"samples", "averages", "summaries", "frames", "run_files"})
        EXPECT_EQ(count(table), 0) << table;
    EXPECT_EQ(count("runs"), 3);
    // beyond the newest one: 2 runs and 4 is queued, so nothing goes
    EXPECT_TRUE(st.delete_studies_beyond_newest(1).empty());
    ASSERT_TRUE(st.cancel_study(4));
    EXPECT_EQ(st.delete_studies_beyond_newest(1), (std::vector<std::int64_t>{4}));
    EXPECT_TRUE(st.delete_studies_beyond_newest(10).empty());
    EXPECT_EQ(count("studies"), 2);
}

TEST_P(StudyAdmin, CancelStudyEndsQueuedRunsAndAsksRunningOnesToStop) {
    auto& st = store();
    st.submit(study_submission("s", 3));
    st.submit(study_submission("other", 1));
    const auto job = st.claim("w", 10);
    ASSERT_TRUE(job);
    const auto running = st.cancel_study(1);
    ASSERT_TRUE(running);
    EXPECT_EQ(*running, 1);
    EXPECT_EQ(st.get_run(2)->status, RunStatus::cancelled);
    EXPECT_EQ(st.get_run(3)->status, RunStatus::cancelled);
    EXPECT_TRUE(st.get_run(3)->finished_at);
    EXPECT_EQ(st.get_run(1)->status, RunStatus::running);
    EXPECT_TRUE(st.renew(*job, "w", 10, 0.5, "run").cancel_requested);
    EXPECT_EQ(st.get_run(4)->status, RunStatus::queued);  // another study's run is untouched
    EXPECT_FALSE(st.cancel_study(99));
}

TEST_P(StudyAdmin, DeleteRunTakesItsResultsFramesAndFiles) {
    auto& st = store();
    enqueue_runs(st, 2);
    const auto job = st.claim("w", 10);
    ASSERT_TRUE(job);
    ASSERT_TRUE(st.succeed(*job, "w", some_results()));
    ASSERT_EQ(count("frames"), 1);
    EXPECT_TRUE(st.delete_run(1));
    EXPECT_FALSE(st.get_run(1));
    for (const char* table : {"samples", "averages", "summaries", "frames", "run_files", "attempts"})
        EXPECT_EQ(count(table), 0) << table;
    EXPECT_TRUE(st.get_run(2));
    EXPECT_FALSE(st.delete_run(1));
}

TEST_P(StudyAdmin, ALateCommitForADeletedRunIsRefusedAndLeavesNothing) {
    auto& st = store();
    enqueue_runs(st, 1);
    const auto job = st.claim("w", 10);
    ASSERT_TRUE(job);
    ASSERT_TRUE(st.delete_run(job->run_id));  // deleted while it runs
    EXPECT_FALSE(st.renew(*job, "w", 10, 0.5, "run").held);
    EXPECT_FALSE(st.succeed(*job, "w", some_results()));
    EXPECT_FALSE(st.fail(*job, "w", "late"));
    EXPECT_FALSE(st.release(*job, "w"));
    for (const char* table : {"runs", "samples", "averages", "summaries", "frames", "run_files", "attempts"})
        EXPECT_EQ(count(table), 0) << table;
}

TEST_P(StudyAdmin, DeleteStudyTakesItsRunsAndItsIdempotencyKey) {
    auto& st = store();
    ASSERT_EQ(st.submit(study_submission("s", 2, "key-1")).kind, service::SubmitOutcome::Kind::created);
    st.submit(study_submission("kept", 1));
    const auto job = st.claim("w", 10);
    ASSERT_TRUE(job);
    EXPECT_TRUE(st.delete_study(1));
    EXPECT_FALSE(st.get_study(1));
    EXPECT_EQ(count("runs"), 1);
    EXPECT_EQ(count("studies"), 1);
    EXPECT_FALSE(st.succeed(*job, "w", some_results()));
    EXPECT_EQ(count("samples"), 0);
    // the key would replay a response naming the deleted study: it goes with it
    EXPECT_EQ(st.submit(study_submission("s", 2, "key-1")).kind, service::SubmitOutcome::Kind::created);
    EXPECT_FALSE(st.delete_study(1));
}

INSTANTIATE_TEST_SUITE_P(Backends, StudyAdmin, ::testing::ValuesIn(test_backends()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace snowdem::test
