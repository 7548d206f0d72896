#pragma once
// The SQLite store of studies and runs: one connection, migrated on open.
// Not thread-safe: give each thread its own Store (see StorePool).
#include "service/store/sqlite.h"
#include "service/store/store_types.h"

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace snowdem::service {

/// What a submission answers, stored with its Idempotency-Key for replay.
struct StoredResponse {
    int status = 202;
    std::string body;      ///< JSON text
    std::string location;  ///< Location header ("" for none)
};

/// A POST to enqueue: an optional study with its runs, or a single run.
struct Submission {
    std::string route;                           ///< "POST /v1/runs", "POST /v1/studies"
    std::optional<std::string> idempotency_key;
    std::string request_json;                    ///< canonical text of the body, compared on replay
    std::optional<NewStudy> study;
    std::vector<NewRun> runs;
    int max_attempts = 3;
    long max_queued = 0;                         ///< refuse when queued + new runs exceed this (0 = no bound)
    /// Builds the response from the new ids (study id 0 when there is no study).
    std::function<StoredResponse(std::int64_t study_id, const std::vector<std::int64_t>& run_ids)> respond;
};

struct SubmitOutcome {
    enum class Kind { created, replayed, key_conflict, queue_full } kind = Kind::created;
    StoredResponse response;  ///< created, replayed
    long queued = 0;          ///< queue length seen (queue_full)
};

class Store {
public:
    /// Opens the file (creating it) and applies the migrations unless `migrate_schema`
    /// is false (a further connection to a file already migrated).
    explicit Store(const std::string& path, int busy_timeout_ms = 5000, bool migrate_schema = true);

    /// Tag of the read-only constructor.
    struct ReadOnly {};
    /// Opens an existing file read-only (its file system cannot be written): reads
    /// work, every write throws SqliteError SQLITE_READONLY. Throws when the file
    /// is missing or its schema is not this snowdem's newest (it cannot migrate).
    Store(ReadOnly, const std::string& path, int busy_timeout_ms = 5000);

    Db& db() { return db_; }
    bool read_only() const { return db_.read_only(); }

    /// Enqueues atomically: the idempotency check, the queue bound, every row.
    SubmitOutcome submit(const Submission& s);

    std::optional<RunRow> get_run(std::int64_t id);
    std::optional<StudyRow> get_study(std::int64_t id);
    /// Runs of a study in board-major order.
    std::vector<RunRow> study_runs(std::int64_t study_id);
    RunPage list_runs(const RunQuery& q);
    StatusCounts count_by_status();

    /// queued -> cancelled now; running -> cancel_requested (the worker stops it).
    /// Returns the row after the change, or nothing when there is no such run.
    std::optional<RunRow> request_cancel(std::int64_t id);

    /// A cheap read that proves the file answers.
    void ping();

private:
    Db db_;
};

/// Stores for the HTTP handler threads: one connection per concurrent user.
///
/// A file that cannot be written at start (read-only file system or file)
/// puts the pool in read-only mode: it lends read-only Stores, so reads are
/// served and writes fail with SQLITE_READONLY (the API answers 503). While in
/// that mode, acquire() tries a writable connection again at most every
/// `kReopenInterval_s`; once one opens (and migrates) the pool is writable
/// again and its read-only Stores are dropped, without a restart.
class StorePool {
public:
    /// Seconds between two tries to open the file writable while read-only.
    static constexpr double kReopenInterval_s = 0.5;

    explicit StorePool(std::string path, int busy_timeout_ms = 5000);
    ~StorePool();

    /// RAII loan of a Store; returned to the pool on destruction.
    class Lease {
    public:
        Lease(StorePool& pool, std::unique_ptr<Store> store) : pool_(&pool), store_(std::move(store)) {}
        Lease(Lease&&) = default;
        ~Lease();
        Store& operator*() { return *store_; }
        Store* operator->() { return store_.get(); }

    private:
        StorePool* pool_;
        std::unique_ptr<Store> store_;
    };
    Lease acquire();
    const std::string& path() const { return path_; }
    /// True while the file cannot be written (see the class comment).
    bool read_only() const;

private:
    struct Impl;
    void try_writable();

    std::string path_;
    int busy_timeout_ms_;
    std::unique_ptr<Impl> impl_;
};

}  // namespace snowdem::service
