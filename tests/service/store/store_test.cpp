// The store on each backend: submissions, idempotency, listing, cancel; and
// the SQLite file's own migrations and settings.
#include "service/store/migrations.h"
#include "service/store/sqlite_store.h"
#include "store_backend.h"

#include <gtest/gtest.h>

namespace snowdem::test {
namespace {

using service::NewRun;
using service::SqliteStore;
using StoreQueries = StoreBackend;
using service::Submission;
using service::SubmitOutcome;

Submission make_submission(int runs, std::optional<std::string> key = std::nullopt, std::string body = "{}") {
    Submission s;
    s.route = "POST /v1/studies";
    s.idempotency_key = std::move(key);
    s.request_json = std::move(body);
    s.study = service::NewStudy{"s", s.request_json, "{}", 1};
    for (int i = 0; i < runs; ++i) s.runs.push_back(NewRun{i, 0, "b" + std::to_string(i), "key", "{}", "{}"});
    s.respond = [](std::int64_t study, const std::vector<std::int64_t>& ids) {
        return service::StoredResponse{202, "{\"id\":" + std::to_string(study) + ",\"n\":" + std::to_string(ids.size()) + "}",
                                       "/v1/studies/" + std::to_string(study)};
    };
    return s;
}

TEST(SqliteStore, MigrationsSetUserVersionAndReopenIsANoOp) {
    TempDir dir;
    const int newest = service::embedded_migrations().back().version;
    EXPECT_GE(newest, 2);
    {
        SqliteStore store(dir.file("a.db"));
        EXPECT_EQ(service::schema_version(store.db()), newest);
    }
    SqliteStore again(dir.file("a.db"));
    EXPECT_EQ(service::schema_version(again.db()), newest);
    EXPECT_EQ(count_rows(dir.file("a.db"), "sqlite_schema", "name = 'frames'"), 1);
}

TEST(SqliteStore, OpensInWalModeWithForeignKeys) {
    TempDir dir;
    SqliteStore store(dir.file("a.db"));
    auto mode = store.db().prepare("PRAGMA journal_mode");
    ASSERT_TRUE(mode.step());
    EXPECT_EQ(mode.text(0), "wal");
    auto fk = store.db().prepare("PRAGMA foreign_keys");
    ASSERT_TRUE(fk.step());
    EXPECT_EQ(fk.int64(0), 1);
}

TEST(SqliteStore, RefusesADatabaseNewerThanItsMigrations) {
    TempDir dir;
    {
        service::Db db(dir.file("a.db"));
        db.exec("PRAGMA user_version = 999");
    }
    EXPECT_THROW(SqliteStore(dir.file("a.db")), std::runtime_error);
}

TEST_P(StoreQueries, SubmitWritesStudyAndRunsInBoardOrder) {
    const SubmitOutcome out = store().submit(make_submission(3));
    ASSERT_EQ(out.kind, SubmitOutcome::Kind::created);
    EXPECT_EQ(out.response.location, "/v1/studies/1");
    const auto runs = store().study_runs(1);
    ASSERT_EQ(runs.size(), 3u);
    for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(runs[i].board_index, i);
        EXPECT_EQ(runs[i].status, service::RunStatus::queued);
        EXPECT_EQ(runs[i].attempts, 0);
    }
}

TEST_P(StoreQueries, IdempotencyKeyReplaysAndRefusesAnotherBody) {
    const auto first = store().submit(make_submission(2, "k1", "{\"a\":1}"));
    const auto again = store().submit(make_submission(2, "k1", "{\"a\":1}"));
    EXPECT_EQ(again.kind, SubmitOutcome::Kind::replayed);
    EXPECT_EQ(again.response.body, first.response.body);
    const auto other = store().submit(make_submission(2, "k1", "{\"a\":2}"));
    EXPECT_EQ(other.kind, SubmitOutcome::Kind::key_conflict);
    EXPECT_EQ(count("runs"), 2);
    EXPECT_EQ(count("studies"), 1);
}

TEST_P(StoreQueries, QueueBoundRefusesWithoutWriting) {
    auto s = make_submission(3);
    s.max_queued = 4;
    EXPECT_EQ(store().submit(s).kind, SubmitOutcome::Kind::created);
    const auto full = store().submit(s);
    EXPECT_EQ(full.kind, SubmitOutcome::Kind::queue_full);
    EXPECT_EQ(full.queued, 3);
    EXPECT_EQ(count("runs"), 3);
}

TEST_P(StoreQueries, ListRunsPagesWithoutGapsOrRepeats) {
    store().submit(make_submission(7));
    service::RunQuery q;
    q.limit = 3;
    std::vector<std::int64_t> seen;
    for (int page = 0; page < 5; ++page) {
        const auto p = store().list_runs(q);
        for (const auto& r : p.runs) seen.push_back(r.id);
        if (!p.next_after_id) break;
        q.after_id = *p.next_after_id;
    }
    EXPECT_EQ(seen, (std::vector<std::int64_t>{1, 2, 3, 4, 5, 6, 7}));
}

TEST_P(StoreQueries, CancelQueuedIsImmediate) {
    store().submit(make_submission(1));
    const auto after = store().request_cancel(1);
    ASSERT_TRUE(after);
    EXPECT_EQ(after->status, service::RunStatus::cancelled);
    EXPECT_TRUE(after->finished_at.has_value());
    EXPECT_FALSE(store().request_cancel(99));
}

INSTANTIATE_TEST_SUITE_P(Backends, StoreQueries, ::testing::ValuesIn(test_backends()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace snowdem::test
