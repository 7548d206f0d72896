#pragma once
// The queue over the runs table: claim with a lease, renew it, reap expired
// leases, and end a job (succeeded with its results, failed, cancelled, or
// released back to the queue on shutdown). Every end checks that the caller
// still holds the lease, so a worker that lost its job cannot overwrite it.
#include "service/store/run_result_rows.h"
#include "service/store/sqlite.h"

#include <cstdint>
#include <optional>
#include <string>

namespace snowdem::service {

/// A job a worker now holds.
struct ClaimedJob {
    std::int64_t run_id = 0;
    std::string scenario_json;  ///< resolved study holding exactly this run's board
    std::string board_name;
    int bed_index = 0;
    int attempt = 0;  ///< 1 for the first claim
    double started_at = 0;
};

/// What a lease renewal found.
struct LeaseState {
    bool held = false;              ///< false: the job was taken away (expired and reaped)
    bool cancel_requested = false;
};

class JobQueue {
public:
    explicit JobQueue(Db& db) : db_(db) {}

    /// Claims the oldest queued job in one UPDATE ... RETURNING.
    std::optional<ClaimedJob> claim(const std::string& owner, double lease_s);
    /// Extends the lease and records progress (0..1) and phase.
    LeaseState renew(std::int64_t run_id, const std::string& owner, double lease_s, double progress,
                     const std::string& phase);
    /// Jobs whose lease expired: back to queued, or failed once attempts reached
    /// max_attempts, or cancelled when a cancel was asked. Returns the count.
    int reap_expired();

    /// Writes the results and marks succeeded, in one transaction. False when the lease was lost.
    bool succeed(const ClaimedJob& job, const std::string& owner, const RunResults& results);
    bool fail(const ClaimedJob& job, const std::string& owner, const std::string& error);
    bool cancel(const ClaimedJob& job, const std::string& owner);
    /// Shutdown: back to queued, the attempt not counted.
    bool release(const ClaimedJob& job, const std::string& owner);

    /// Records that worker `name` is alive.
    void heartbeat(const std::string& name, long pid, double started_at);

private:
    bool end(const ClaimedJob& job, const std::string& owner, const char* status, const std::string* error,
             const char* outcome);
    void end_attempt(const ClaimedJob& job, const char* outcome, double now);

    Db& db_;
};

}  // namespace snowdem::service
