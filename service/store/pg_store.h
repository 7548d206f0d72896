#pragma once
// The Store on PostgreSQL (libpqxx), for workers on many machines: one
// connection, migrated on open under an advisory lock. Its queries live in
// pg_store.cpp (submissions, reads), pg_queue.cpp (the job queue: claims
// with FOR UPDATE SKIP LOCKED, the attempt as fencing token),
// pg_results.cpp (a run's results), pg_study_admin.cpp (the study list,
// cancel, delete and retention), pg_boards.cpp (saved boards) and pg_beds.cpp
// (settled beds shared by key). Idle workers wait on LISTEN/NOTIFY. A lost
// connection throws StoreUnavailable and is opened again by the next call.
#include "service/store/store.h"

#include <pqxx/pqxx>

#include <memory>
#include <string>

namespace snowdem::service {

class PgStore final : public Store {
public:
    /// Connects to `url` (libpq's URI or key=value form; PG* environment
    /// variables fill what it leaves out) and migrates unless `migrate_schema` is false.
    explicit PgStore(std::string url, bool migrate_schema = true);
    ~PgStore() override;

    bool read_only() const override { return false; }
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
    /// LISTEN snowdem_runs: submissions, put-back and reaped runs NOTIFY it.
    std::optional<bool> await_work(double timeout_s) override;

    /// Beds in the table `beds`; the build lock is pg_try_advisory_lock on the key.
    bool shares_beds() const override { return true; }
    std::optional<std::string> read_bed(const std::string& key) override;
    void write_bed(const std::string& key, const std::string& checkpoint, const std::string& builder) override;
    bool try_lock_bed(const std::string& key) override;
    void unlock_bed(const std::string& key) override;
    void touch_bed_build(const std::string& key, const std::string& builder) override;
    std::optional<double> bed_builder_silent_s(const std::string& key) override;

    JobSeconds job_seconds(const std::vector<double>& bounds_s) override;
    double recent_particle_steps_per_s(int runs) override;
    long workers_seen_since(double unix_s) override;

private:
    /// Runs `body(tx)` in one transaction, committed when it returns true (or
    /// returns a value). A broken connection becomes StoreUnavailable and is dropped.
    template <class F>
    auto transact(F&& body);
    pqxx::connection& connection();
    void migrate();
    bool end(const ClaimedJob& job, const std::string& owner, const char* status,
             const std::optional<std::string>& error, const char* outcome);

    /// Drops the connection (after it broke); the next call connects again.
    void drop_connection();

    class WorkListener;
    std::string url_;
    std::unique_ptr<pqxx::connection> conn_;
    std::unique_ptr<WorkListener> listener_;  ///< on conn_, dropped before it
};

// Shared by the pg_*.cpp files: rows to structs, results to rows.
RunRow pg_read_run(const pqxx::row& row);
StudyRow pg_read_study(const pqxx::row& row);
std::optional<solver::RunSummary> pg_read_summary(pqxx::transaction_base& tx, std::int64_t run_id);
std::optional<solver::RunRecord> pg_read_record(pqxx::transaction_base& tx, std::int64_t run_id, bool with_samples);
void pg_write_results(pqxx::transaction_base& tx, std::int64_t run_id, const RunResults& results);
/// Inserts queued runs; returns their ids.
std::vector<std::int64_t> pg_insert_runs(pqxx::transaction_base& tx, std::optional<std::int64_t> study_id,
                                         const std::vector<NewRun>& runs, int max_attempts, double now);
/// As add_next_look on SQLite: in the transaction that marked a run of the study succeeded.
int pg_add_next_look(pqxx::transaction_base& tx, std::int64_t study_id, int max_attempts);

}  // namespace snowdem::service
