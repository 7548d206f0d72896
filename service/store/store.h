#pragma once
// The store of studies, runs and their results, and the job queue over the
// runs: every query the service makes, behind one interface with a backend
// per engine (SqliteStore, PgStore). Nothing outside service/store speaks SQL.
// One Store is one connection and is not thread-safe: give each thread its
// own (see StorePool, open_store).
#include "service/store/board_types.h"
#include "service/store/run_results.h"
#include "service/store/store_types.h"

#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace snowdem::service {

/// The store cannot answer now (connection lost, server restarting): the API
/// answers 503 and a worker retries with a new connection.
struct StoreUnavailable : std::runtime_error {
    using std::runtime_error::runtime_error;
};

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
    virtual ~Store() = default;

    /// True for a connection that refuses writes (a SQLite file that cannot be written).
    virtual bool read_only() const = 0;
    /// A cheap read that proves the store answers.
    virtual void ping() = 0;

    // --- submissions and reads of the API ---

    /// Enqueues atomically: the idempotency check, the queue bound, every row.
    virtual SubmitOutcome submit(const Submission& s) = 0;
    virtual std::optional<RunRow> get_run(std::int64_t id) = 0;
    virtual std::optional<StudyRow> get_study(std::int64_t id) = 0;
    /// Runs of a study in board-major order.
    virtual std::vector<RunRow> study_runs(std::int64_t study_id) = 0;
    virtual RunPage list_runs(const RunQuery& q) = 0;
    virtual StudyPage list_studies(const StudyQuery& q) = 0;
    virtual StatusCounts count_by_status() = 0;

    // --- a succeeded run's results ---

    /// The record (samples when asked, averages, summary); nothing when the run has no summary.
    virtual std::optional<solver::RunRecord> read_record(std::int64_t run_id, bool with_samples) = 0;
    virtual std::optional<solver::RunSummary> read_summary(std::int64_t run_id) = 0;
    virtual std::vector<FrameInfo> list_frames(std::int64_t run_id) = 0;
    virtual std::optional<std::string> read_frame(std::int64_t run_id, std::int64_t n) = 0;
    virtual std::optional<RunFile> read_run_file(std::int64_t run_id, const std::string& name) = 0;

    // --- changes asked through the API ---

    /// queued -> cancelled now; running -> cancel_requested (the worker stops it).
    /// Returns the row after the change, or nothing when there is no such run.
    virtual std::optional<RunRow> request_cancel(std::int64_t id) = 0;
    /// request_cancel of every run of the study in one transaction; returns the
    /// runs still running (to stop at their worker's next renewal), nothing when
    /// there is no such study.
    virtual std::optional<long> cancel_study(std::int64_t id) = 0;
    /// Removes the run with its results, frames, files and attempts; a worker
    /// running it loses its lease at the next renewal and cannot commit. False
    /// when there is no such run.
    virtual bool delete_run(std::int64_t id) = 0;
    /// Removes the study and every run of it (as delete_run).
    virtual bool delete_study(std::int64_t id) = 0;
    /// Deletes (as delete_study) every study none of whose runs is queued or
    /// running and whose last run ended before `unix_s` (a study without runs:
    /// created before it). Returns the ids deleted, oldest first.
    virtual std::vector<std::int64_t> delete_studies_finished_before(double unix_s) = 0;
    /// Deletes (as delete_study) every study none of whose runs is queued or
    /// running that is not among the newest `keep` (by created_at, then id).
    /// Returns the ids deleted, oldest first.
    virtual std::vector<std::int64_t> delete_studies_beyond_newest(long keep) = 0;

    // --- saved boards ---

    /// Saves a named board; nothing when a board of that name is saved already.
    virtual std::optional<BoardRow> save_board(const NewBoard& board) = 0;
    virtual std::optional<BoardRow> get_board(std::int64_t id) = 0;
    /// Saved boards by name (lower case, byte order), then id.
    virtual BoardPage list_boards(const BoardQuery& q) = 0;
    /// Gives saved board `id` this name and board in one step (its id and
    /// created_at stay); refused when another saved board has the name.
    virtual BoardReplaced replace_board(std::int64_t id, const NewBoard& board) = 0;
    /// False when there is no such board.
    virtual bool delete_board(std::int64_t id) = 0;

    // --- the job queue ---

    /// Claims the oldest queued job with a lease of `lease_s`; the attempt it
    /// returns fences every later write of the job.
    virtual std::optional<ClaimedJob> claim(const std::string& owner, double lease_s) = 0;
    /// Extends the lease and records progress (0..1) and phase.
    virtual LeaseState renew(const ClaimedJob& job, const std::string& owner, double lease_s, double progress,
                             const std::string& phase) = 0;
    /// Jobs whose lease expired: back to queued, or failed once attempts reached
    /// max_attempts, or cancelled when a cancel was asked. Returns the count.
    virtual int reap_expired() = 0;
    /// Writes the results and marks succeeded in one transaction; a study run
    /// until resolved gets its next look's runs there too. False (nothing
    /// written) unless `owner` still holds the job at `job.attempt`.
    virtual bool succeed(const ClaimedJob& job, const std::string& owner, const RunResults& results) = 0;
    virtual bool fail(const ClaimedJob& job, const std::string& owner, const std::string& error) = 0;
    virtual bool cancel(const ClaimedJob& job, const std::string& owner) = 0;
    /// Shutdown: back to queued, the attempt not counted.
    virtual bool release(const ClaimedJob& job, const std::string& owner) = 0;
    /// Records that worker `name` is alive.
    virtual void heartbeat(const std::string& name, long pid, double started_at) = 0;
    /// Waits up to `timeout_s` for news that a run was queued or put back:
    /// true on news, false when the time ran out, nothing at once when this
    /// backend cannot wait so (the caller polls instead).
    virtual std::optional<bool> await_work(double timeout_s) {
        (void)timeout_s;
        return std::nullopt;
    }

    // --- settled beds shared by every worker of the store ---
    // (a backend without them keeps these defaults: each host's --bed-cache)

    /// True where the store keeps settled beds for all its workers (PostgreSQL).
    virtual bool shares_beds() const { return false; }
    /// A stored bed's checkpoint (solver::save_bed's bytes); nothing when none.
    virtual std::optional<std::string> read_bed(const std::string& key) {
        (void)key;
        return std::nullopt;
    }
    /// Stores a checkpoint by key; a key stored already keeps its first.
    virtual void write_bed(const std::string& key, const std::string& checkpoint, const std::string& builder) {
        (void)key, (void)checkpoint, (void)builder;
    }
    /// Takes the store-wide lock of building bed `key` without waiting: true
    /// when this connection now holds it (until unlock_bed or the connection ends).
    virtual bool try_lock_bed(const std::string& key) {
        (void)key;
        return true;
    }
    /// Clears the builder's mark and releases the lock.
    virtual void unlock_bed(const std::string& key) { (void)key; }
    /// The builder's sign of life (bed_builder_silent_s reads it).
    virtual void touch_bed_build(const std::string& key, const std::string& builder) { (void)key, (void)builder; }
    /// Seconds since the builder of `key` last touched it; nothing when no builder is marked.
    virtual std::optional<double> bed_builder_silent_s(const std::string& key) {
        (void)key;
        return std::nullopt;
    }

    // --- figures for /metrics ---

    /// Succeeded runs' wall time against the bucket bounds (s).
    virtual JobSeconds job_seconds(const std::vector<double>& bounds_s) = 0;
    /// Mean particle steps per second of the last `runs` succeeded runs (0: none).
    virtual double recent_particle_steps_per_s(int runs) = 0;
    /// Workers whose heartbeat is later than `unix_s`.
    virtual long workers_seen_since(double unix_s) = 0;

protected:
    /// Deletes each study of `ids` in turn (delete_study: one transaction a
    /// study, so a long purge never holds the writers off for long); returns
    /// the ids it deleted, in order. The retention purges' common tail.
    std::vector<std::int64_t> delete_each_study(const std::vector<std::int64_t>& ids) {
        std::vector<std::int64_t> deleted;
        for (std::int64_t id : ids)
            if (delete_study(id)) deleted.push_back(id);
        return deleted;
    }
};

}  // namespace snowdem::service
