#pragma once
// The Store on one SQLite file (the embedded default): one connection,
// migrated on open. Its queries live in sqlite_store.cpp (submissions,
// reads), sqlite_queue.cpp (the job queue), sqlite_study_admin.cpp
// (the study list, cancel, delete and retention) and sqlite_boards.cpp (saved boards).
#include "service/store/sqlite.h"
#include "service/store/store.h"

#include <string>

namespace snowdem::service {

class SqliteStore final : public Store {
public:
    /// Opens the file (creating it) and applies the migrations unless `migrate_schema`
    /// is false (a further connection to a file already migrated).
    explicit SqliteStore(const std::string& path, int busy_timeout_ms = 5000, bool migrate_schema = true);

    /// Tag of the read-only constructor.
    struct ReadOnly {};
    /// Opens an existing file read-only (its file system cannot be written): reads
    /// work, every write throws SqliteError SQLITE_READONLY. Throws when the file
    /// is missing or its schema is not this snowdem's newest (it cannot migrate).
    SqliteStore(ReadOnly, const std::string& path, int busy_timeout_ms = 5000);

    /// The connection, for the store's own SQL and for tests.
    Db& db() { return db_; }

    bool read_only() const override { return db_.read_only(); }
    void ping() override;

    SubmitOutcome submit(const Submission& s) override;
    std::optional<RunRow> get_run(std::int64_t id) override;
    std::optional<StudyRow> get_study(std::int64_t id) override;
    std::vector<RunRow> study_runs(std::int64_t study_id) override;
    RunPage list_runs(const RunQuery& q) override;
    StudyPage list_studies(const StudyQuery& q) override;
    StatusCounts count_by_status() override;

    std::optional<solver::RunRecord> read_record(std::int64_t run_id, bool with_samples) override;
    std::optional<solver::RunSummary> read_summary(std::int64_t run_id) override;
    std::vector<FrameInfo> list_frames(std::int64_t run_id) override;
    std::optional<std::string> read_frame(std::int64_t run_id, std::int64_t n) override;
    std::optional<RunFile> read_run_file(std::int64_t run_id, const std::string& name) override;

    std::optional<RunRow> request_cancel(std::int64_t id) override;
    std::optional<long> cancel_study(std::int64_t id) override;
    bool delete_run(std::int64_t id) override;
    bool delete_study(std::int64_t id) override;
    std::vector<std::int64_t> delete_studies_finished_before(double unix_s) override;
    std::vector<std::int64_t> delete_studies_beyond_newest(long keep) override;

    std::optional<BoardRow> save_board(const NewBoard& board) override;
    std::optional<BoardRow> get_board(std::int64_t id) override;
    BoardPage list_boards(const BoardQuery& q) override;
    BoardReplaced replace_board(std::int64_t id, const NewBoard& board) override;
    bool delete_board(std::int64_t id) override;

    std::optional<ClaimedJob> claim(const std::string& owner, double lease_s) override;
    LeaseState renew(const ClaimedJob& job, const std::string& owner, double lease_s, double progress,
                     const std::string& phase) override;
    int reap_expired() override;
    bool succeed(const ClaimedJob& job, const std::string& owner, const RunResults& results) override;
    bool fail(const ClaimedJob& job, const std::string& owner, const std::string& error) override;
    bool cancel(const ClaimedJob& job, const std::string& owner) override;
    bool release(const ClaimedJob& job, const std::string& owner) override;
    void heartbeat(const std::string& name, long pid, double started_at) override;

    JobSeconds job_seconds(const std::vector<double>& bounds_s) override;
    double recent_particle_steps_per_s(int runs) override;
    long workers_seen_since(double unix_s) override;

private:
    bool end(const ClaimedJob& job, const std::string& owner, const char* status, const std::string* error,
             const char* outcome);
    void end_attempt(const ClaimedJob& job, const char* outcome, double now);
    /// Deletes the runs `where` selects (with ?1 bound to `id`) and what hangs on them.
    void delete_runs_where(const char* where, std::int64_t id);

    Db db_;
};

}  // namespace snowdem::service
