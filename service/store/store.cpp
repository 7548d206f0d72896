#include "service/store/store.h"

#include "service/common/clock.h"
#include "service/common/log.h"
#include "service/store/migrations.h"
#include "service/store/row_readers.h"
#include "service/store/study_looks.h"

#include <atomic>
#include <chrono>
#include <mutex>
#include <stdexcept>

namespace snowdem::service {

Store::Store(const std::string& path, int busy_timeout_ms, bool migrate_schema) : db_(path, busy_timeout_ms) {
    if (migrate_schema) migrate(db_);
}

Store::Store(ReadOnly, const std::string& path, int busy_timeout_ms)
    : db_(path, busy_timeout_ms, OpenMode::read_only) {
    const auto& migrations = embedded_migrations();
    const int newest = migrations.empty() ? 0 : migrations.back().version;
    const int version = schema_version(db_);
    if (version != newest)
        throw std::runtime_error("database '" + path + "' is read-only with schema version " +
                                 std::to_string(version) + "; this snowdem needs version " + std::to_string(newest) +
                                 " and cannot migrate a file it cannot write");
}

void Store::ping() {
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

SubmitOutcome Store::submit(const Submission& s) {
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

std::optional<RunRow> Store::get_run(std::int64_t id) {
    auto st = db_.prepare(std::string("SELECT ") + kRunColumns + " FROM runs WHERE id = ?1");
    st.bind(1, id);
    if (!st.step()) return std::nullopt;
    return read_run(st);
}

std::optional<StudyRow> Store::get_study(std::int64_t id) {
    auto st = db_.prepare(std::string("SELECT ") + kStudyColumns + " FROM studies WHERE id = ?1");
    st.bind(1, id);
    if (!st.step()) return std::nullopt;
    return read_study(st);
}

std::vector<RunRow> Store::study_runs(std::int64_t study_id) {
    auto st = db_.prepare(std::string("SELECT ") + kRunColumns +
                          " FROM runs WHERE study_id = ?1 ORDER BY board_index, bed_index");
    st.bind(1, study_id);
    std::vector<RunRow> rows;
    while (st.step()) rows.push_back(read_run(st));
    return rows;
}

RunPage Store::list_runs(const RunQuery& q) {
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

StatusCounts Store::count_by_status() {
    auto st = db_.prepare("SELECT status, count(*) FROM runs GROUP BY status");
    StatusCounts c;
    while (st.step()) {
        const auto s = parse_run_status(st.text(0));
        const long n = static_cast<long>(st.int64(1));
        if (!s) continue;
        switch (*s) {
            case RunStatus::queued: c.queued = n; break;
            case RunStatus::running: c.running = n; break;
            case RunStatus::succeeded: c.succeeded = n; break;
            case RunStatus::failed: c.failed = n; break;
            case RunStatus::cancelled: c.cancelled = n; break;
        }
    }
    return c;
}

std::optional<RunRow> Store::request_cancel(std::int64_t id) {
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

struct StorePool::Impl {
    std::mutex mutex;
    std::vector<std::unique_ptr<Store>> idle;
    std::atomic<bool> read_only{false};
    std::atomic<bool> reopening{false};      ///< one try_writable() at a time
    std::atomic<double> next_reopen_s{0.0};  ///< steady seconds of the next try
};

namespace {

double steady_now_s() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// Errors of a file that exists but cannot be written now: serve it read-only.
bool cannot_write(const SqliteError& e) {
    switch (e.code & 0xff) {
        case SQLITE_READONLY:
        case SQLITE_CANTOPEN:
        case SQLITE_PERM:
        case SQLITE_IOERR:
        case SQLITE_FULL:
            return true;
        default:
            return false;
    }
}

}  // namespace

StorePool::StorePool(std::string path, int busy_timeout_ms)
    : path_(std::move(path)), busy_timeout_ms_(busy_timeout_ms), impl_(std::make_unique<Impl>()) {
    try {
        impl_->idle.push_back(std::make_unique<Store>(path_, busy_timeout_ms_));  // migrates once, fails early
    } catch (const SqliteError& e) {
        if (!cannot_write(e)) throw;
        try {
            impl_->idle.push_back(std::make_unique<Store>(Store::ReadOnly{}, path_, busy_timeout_ms_));
        } catch (const std::exception& ro) {
            throw SqliteError(e.code, std::string(e.what()) + "; read-only neither: " + ro.what());
        }
        impl_->read_only = true;
        impl_->next_reopen_s = steady_now_s() + kReopenInterval_s;
        log_line("store", std::string("'") + path_ + "' cannot be written (" + e.what() +
                              "): serving reads, answering writes 503 until it can");
    }
}

StorePool::~StorePool() = default;

bool StorePool::read_only() const { return impl_->read_only; }

void StorePool::try_writable() {
    if (steady_now_s() < impl_->next_reopen_s || impl_->reopening.exchange(true)) return;
    // Outside the mutex: the migration's BEGIN IMMEDIATE may wait up to the busy timeout.
    std::unique_ptr<Store> writable;
    try {
        writable = std::make_unique<Store>(path_, busy_timeout_ms_);
    } catch (const SqliteError& e) {
        if (!cannot_write(e) && (e.code & 0xff) != SQLITE_BUSY) log_line("store", std::string("reopen: ") + e.what());
    }
    if (writable) {
        std::lock_guard lock(impl_->mutex);
        impl_->idle.clear();  // the read-only ones; those on loan are dropped on return
        impl_->idle.push_back(std::move(writable));
        impl_->read_only = false;
        log_line("store", "'" + path_ + "' can be written again: accepting writes");
    }
    impl_->next_reopen_s = steady_now_s() + kReopenInterval_s;
    impl_->reopening = false;
}

StorePool::Lease StorePool::acquire() {
    if (impl_->read_only) try_writable();
    {
        std::lock_guard lock(impl_->mutex);
        if (!impl_->idle.empty()) {
            auto s = std::move(impl_->idle.back());
            impl_->idle.pop_back();
            return Lease(*this, std::move(s));
        }
    }
    if (impl_->read_only)
        return Lease(*this, std::make_unique<Store>(Store::ReadOnly{}, path_, busy_timeout_ms_));
    return Lease(*this, std::make_unique<Store>(path_, busy_timeout_ms_, /*migrate_schema=*/false));
}

StorePool::Lease::~Lease() {
    if (!store_) return;
    std::lock_guard lock(pool_->impl_->mutex);
    // a read-only Store lent before the file became writable again is dropped
    if (store_->read_only() != pool_->impl_->read_only.load()) return;
    pool_->impl_->idle.push_back(std::move(store_));
}

}  // namespace snowdem::service
