#include "service/store/sqlite_store.h"

#include "service/common/clock.h"
#include "service/store/migrations.h"
#include "service/store/row_readers.h"
#include "service/store/run_result_rows.h"
#include "service/store/study_looks.h"

#include <stdexcept>

namespace snowdem::service {

SqliteStore::SqliteStore(const std::string& path, int busy_timeout_ms, bool migrate_schema) : db_(path, busy_timeout_ms) {
    if (migrate_schema) migrate(db_);
}

SqliteStore::SqliteStore(ReadOnly, const std::string& path, int busy_timeout_ms)
    : db_(path, busy_timeout_ms, OpenMode::read_only) {
    const auto& migrations = embedded_migrations();
    const int newest = migrations.empty() ? 0 : migrations.back().version;
    const int version = schema_version(db_);
    if (version != newest)
        throw std::runtime_error("database '" + path + "' is read-only with schema version " +
                                 std::to_string(version) + "; this snowdem needs version " + std::to_string(newest) +
                                 " and cannot migrate a file it cannot write");
}

void SqliteStore::ping() {
    auto st = db_.prepare("SELECT count(*) FROM sqlite_schema");
    st.step();
}

namespace {

std::optional<StoredResponse> find_key(Db& db, const std::string& key, std::string* route,
                                       std::string* request_json) {
    auto st = db.prepare(
        "SELECT route, request_json, status, response_json, location FROM idempotency_keys WHERE key = ?1");
    st.bind(1, key);
    if (!st.step()) return std::nullopt;
    *route = st.text(0);
    *request_json = st.text(1);
    return StoredResponse{static_cast<int>(st.int64(2)), st.text(3), st.text(4)};
}

long queued_count(Db& db) {
    auto st = db.prepare("SELECT count(*) FROM runs WHERE status = 'queued'");
    st.step();
    return static_cast<long>(st.int64(0));
}

}  // namespace

SubmitOutcome SqliteStore::submit(const Submission& s) {
    Transaction tx(db_);
    SubmitOutcome out;
    if (s.idempotency_key) {
        std::string route, request_json;
        if (auto prior = find_key(db_, *s.idempotency_key, &route, &request_json)) {
            out.kind = (route == s.route && request_json == s.request_json) ? SubmitOutcome::Kind::replayed
                                                                            : SubmitOutcome::Kind::key_conflict;
            out.response = *prior;
            return out;  // rolls back: nothing written
        }
    }
    if (s.max_queued > 0) {
        out.queued = queued_count(db_);
        if (out.queued + static_cast<long>(s.runs.size()) > s.max_queued) {
            out.kind = SubmitOutcome::Kind::queue_full;
            return out;
        }
    }
    const double now = unix_now_s();
    std::int64_t study_id = 0;
    if (s.study) {
        auto st = db_.prepare(
            "INSERT INTO studies (name, request_json, scenario_json, bed_count, created_at) "
            "VALUES (?1, ?2, ?3, ?4, ?5)");
        st.bind(1, s.study->name).bind(2, s.study->request_json).bind(3, s.study->scenario_json);
        st.bind(4, s.study->bed_count).bind(5, now);
        st.run();
        study_id = db_.last_insert_rowid();
    }
    const std::vector<std::int64_t> run_ids =
        insert_runs(db_, s.study ? std::optional<std::int64_t>(study_id) : std::nullopt, s.runs, s.max_attempts, now);
    out.response = s.respond(study_id, run_ids);
    if (s.idempotency_key) {
        auto st = db_.prepare(
            "INSERT INTO idempotency_keys (key, route, request_json, status, response_json, location, created_at) "
            "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7)");
        st.bind(1, *s.idempotency_key).bind(2, s.route).bind(3, s.request_json).bind(4, out.response.status);
        st.bind(5, out.response.body).bind(6, out.response.location).bind(7, now);
        st.run();
    }
    tx.commit();
    out.kind = SubmitOutcome::Kind::created;
    return out;
}

std::optional<RunRow> SqliteStore::get_run(std::int64_t id) {
    auto st = db_.prepare(std::string("SELECT ") + kRunColumns + " FROM runs WHERE id = ?1");
    st.bind(1, id);
    if (!st.step()) return std::nullopt;
    return read_run(st);
}

std::optional<StudyRow> SqliteStore::get_study(std::int64_t id) {
    auto st = db_.prepare(std::string("SELECT ") + kStudyColumns + " FROM studies WHERE id = ?1");
    st.bind(1, id);
    if (!st.step()) return std::nullopt;
    return read_study(st);
}

std::vector<RunRow> SqliteStore::study_runs(std::int64_t study_id) {
    auto st = db_.prepare(std::string("SELECT ") + kRunColumns +
                          " FROM runs WHERE study_id = ?1 ORDER BY board_index, bed_index");
    st.bind(1, study_id);
    std::vector<RunRow> rows;
    while (st.step()) rows.push_back(read_run(st));
    return rows;
}

RunPage SqliteStore::list_runs(const RunQuery& q) {
    // ?2/?3 NULL means "any": one statement for every filter combination.
    auto st = db_.prepare(std::string("SELECT ") + kRunColumns +
                          " FROM runs WHERE id > ?1 AND (?2 IS NULL OR status = ?2) "
                          "AND (?3 IS NULL OR study_id = ?3) ORDER BY id LIMIT ?4");
    st.bind(1, q.after_id);
    if (q.status) st.bind(2, to_string(*q.status)); else st.bind_null(2);
    if (q.study_id) st.bind(3, *q.study_id); else st.bind_null(3);
    st.bind(4, q.limit + 1);
    RunPage page;
    while (st.step()) page.runs.push_back(read_run(st));
    if (static_cast<int>(page.runs.size()) > q.limit) {
        page.runs.resize(static_cast<std::size_t>(q.limit));
        page.next_after_id = page.runs.back().id;
    }
    return page;
}

StatusCounts SqliteStore::count_by_status() {
    auto st = db_.prepare("SELECT status, count(*) FROM runs GROUP BY status");
    StatusCounts c;
    while (st.step()) {
        const auto s = parse_run_status(st.text(0));
        const long n = static_cast<long>(st.int64(1));
        if (s) c.of(*s) = n;
    }
    return c;
}

std::optional<RunRow> SqliteStore::request_cancel(std::int64_t id) {
    // One statement: SET expressions all read the row as it was before.
    auto st = db_.prepare(
        "UPDATE runs SET "
        "status = CASE WHEN status = 'queued' THEN 'cancelled' ELSE status END, "
        "finished_at = CASE WHEN status = 'queued' THEN ?2 ELSE finished_at END, "
        "cancel_requested = CASE WHEN status IN ('queued', 'running') THEN 1 ELSE cancel_requested END "
        "WHERE id = ?1");
    st.bind(1, id).bind(2, unix_now_s());
    st.run();
    return get_run(id);
}

std::optional<solver::RunRecord> SqliteStore::read_record(std::int64_t run_id, bool with_samples) {
    return service::read_record(db_, run_id, with_samples);
}

std::optional<solver::RunSummary> SqliteStore::read_summary(std::int64_t run_id) {
    return service::read_summary(db_, run_id);
}

std::vector<FrameInfo> SqliteStore::list_frames(std::int64_t run_id) { return service::list_frames(db_, run_id); }

std::optional<std::string> SqliteStore::read_frame(std::int64_t run_id, std::int64_t n) {
    return service::read_frame(db_, run_id, n);
}

std::optional<RunFile> SqliteStore::read_run_file(std::int64_t run_id, const std::string& name) {
    return service::read_run_file(db_, run_id, name);
}

JobSeconds SqliteStore::job_seconds(const std::vector<double>& bounds_s) {
    std::string sql = "SELECT count(*), coalesce(sum(d), 0)";
    for (std::size_t i = 0; i < bounds_s.size(); ++i) sql += ", coalesce(sum(d <= ?" + std::to_string(i + 1) + "), 0)";
    sql += " FROM (SELECT finished_at - started_at AS d FROM runs WHERE status = 'succeeded' AND started_at IS NOT NULL)";
    auto st = db_.prepare(sql);
    for (std::size_t i = 0; i < bounds_s.size(); ++i) st.bind(static_cast<int>(i + 1), bounds_s[i]);
    st.step();
    JobSeconds out;
    out.count = static_cast<long>(st.int64(0));
    out.sum_s = st.real(1);
    for (std::size_t i = 0; i < bounds_s.size(); ++i) out.at_most.push_back(static_cast<long>(st.int64(static_cast<int>(i + 2))));
    return out;
}

double SqliteStore::recent_particle_steps_per_s(int runs) {
    auto st = db_.prepare(
        "SELECT coalesce(avg(particle_steps_per_s), 0) FROM (SELECT s.particle_steps_per_s FROM "
        "summaries s JOIN runs r ON r.id = s.run_id ORDER BY r.finished_at DESC LIMIT ?1)");
    st.bind(1, runs);
    st.step();
    return st.real(0);
}

long SqliteStore::workers_seen_since(double unix_s) {
    auto st = db_.prepare("SELECT count(*) FROM workers WHERE last_seen_at > ?1");
    st.bind(1, unix_s);
    st.step();
    return static_cast<long>(st.int64(0));
}

}  // namespace snowdem::service
