// The job queue over the runs table on PostgreSQL. A claim locks the oldest
// queued row with FOR UPDATE SKIP LOCKED, so workers on many machines never
// wait for each other nor take the same run; every later write of the job
// checks its owner and its attempt (the fencing token), so a worker whose
// lease expired (paused, partitioned) can never commit.
#include "service/common/clock.h"
#include "service/store/pg_params.h"
#include "service/store/pg_transact.h"

namespace snowdem::service {
namespace {

void end_attempt(pqxx::transaction_base& tx, const ClaimedJob& job, const char* outcome, double now) {
    PgParams p;
    p.add(job.run_id).add(job.attempt).add(job.started_at).add(now).add(outcome);
    p.exec(tx, "UPDATE attempts SET ended_at = $4, outcome = $5 WHERE run_id = $1 AND attempt = $2 AND started_at = $3");
}

}  // namespace

std::optional<ClaimedJob> PgStore::claim(const std::string& owner, double lease_s) {
    return transact([&](pqxx::work& tx) -> std::optional<ClaimedJob> {
        const double now = unix_now_s();
        PgParams p;
        p.add(owner).add(now + lease_s).add(now);
        const auto r = p.exec(tx,
            "WITH next AS (SELECT id FROM runs WHERE status = 'queued' ORDER BY id LIMIT 1 FOR UPDATE SKIP LOCKED) "
            "UPDATE runs SET status = 'running', attempts = attempts + 1, lease_owner = $1, lease_expires_at = $2, "
            "started_at = $3, progress = 0, phase = NULL, error = NULL FROM next WHERE runs.id = next.id "
            "RETURNING runs.id, runs.scenario_json, runs.board_name, runs.bed_index, runs.attempts");
        if (r.empty()) return std::nullopt;
        ClaimedJob job;
        job.run_id = r[0][0].as<std::int64_t>();
        job.scenario_json = r[0][1].as<std::string>();
        job.board_name = r[0][2].as<std::string>();
        job.bed_index = r[0][3].as<int>();
        job.attempt = r[0][4].as<int>();
        job.started_at = now;
        PgParams audit;
        audit.add(job.run_id).add(job.attempt).add(owner).add(now);
        audit.exec(tx, "INSERT INTO attempts (run_id, attempt, worker, started_at) VALUES ($1, $2, $3, $4)");
        return job;
    });
}

LeaseState PgStore::renew(const ClaimedJob& job, const std::string& owner, double lease_s, double progress,
                          const std::string& phase) {
    return transact([&](pqxx::work& tx) {
        PgParams p;
        p.add(job.run_id).add(owner).add(unix_now_s() + lease_s).add(progress).add(phase).add(job.attempt);
        const auto r = p.exec(tx,
            "UPDATE runs SET lease_expires_at = $3, "
            "progress = greatest(progress, least(1.0, greatest(0.0, coalesce($4::double precision, 0)))), phase = $5 "
            "WHERE id = $1 AND lease_owner = $2 AND attempts = $6 AND status = 'running' RETURNING cancel_requested");
        LeaseState s;
        if (!r.empty()) {
            s.held = true;
            s.cancel_requested = r[0][0].as<bool>();
        }
        return s;
    });
}

int PgStore::reap_expired() {
    return transact([&](pqxx::work& tx) {
        PgParams now;
        now.add(unix_now_s());
        now.exec(tx, "UPDATE attempts SET ended_at = $1, outcome = 'lease_expired' WHERE ended_at IS NULL AND run_id IN "
                     "(SELECT id FROM runs WHERE status = 'running' AND lease_expires_at < $1)");
        const auto r = now.exec(tx,
            "UPDATE runs SET "
            "status = CASE WHEN cancel_requested THEN 'cancelled' "
            "              WHEN attempts >= max_attempts THEN 'failed' ELSE 'queued' END, "
            "error = CASE WHEN cancel_requested THEN NULL WHEN attempts >= max_attempts THEN "
            "  'gave up after ' || attempts || ' attempts: the lease of worker ' || lease_owner || "
            "  ' expired (worker lost)' ELSE NULL END, "
            "finished_at = CASE WHEN cancel_requested OR attempts >= max_attempts THEN $1::double precision ELSE NULL END, "
            "progress = CASE WHEN cancel_requested OR attempts >= max_attempts THEN progress ELSE 0 END, "
            "lease_owner = NULL, lease_expires_at = NULL "
            "WHERE status = 'running' AND lease_expires_at < $1");
        const int n = static_cast<int>(r.affected_rows());
        if (n > 0) tx.exec("NOTIFY snowdem_runs");
        return n;
    });
}

bool PgStore::end(const ClaimedJob& job, const std::string& owner, const char* status,
                  const std::optional<std::string>& error, const char* outcome) {
    return transact([&](pqxx::work& tx) {
        const double now = unix_now_s();
        PgParams p;
        p.add(job.run_id).add(owner).add(status).add(error).add(now).add(job.attempt);
        const auto r = p.exec(tx,
            "UPDATE runs SET status = $3, error = $4, finished_at = $5, lease_expires_at = NULL, "
            "progress = CASE WHEN $3 = 'succeeded' THEN 1.0 ELSE progress END "
            "WHERE id = $1 AND lease_owner = $2 AND attempts = $6 AND status = 'running'");
        if (r.affected_rows() != 1) return false;
        end_attempt(tx, job, outcome, now);
        return true;
    });
}

bool PgStore::succeed(const ClaimedJob& job, const std::string& owner, const RunResults& results) {
    return transact([&](pqxx::work& tx) {
        const double now = unix_now_s();
        PgParams p;
        p.add(job.run_id).add(owner).add(now).add(job.attempt);
        // Results and the status change commit together: no partial result looks complete.
        const auto r = p.exec(tx,
            "UPDATE runs SET status = 'succeeded', progress = 1.0, error = NULL, finished_at = $3, "
            "lease_expires_at = NULL WHERE id = $1 AND lease_owner = $2 AND attempts = $4 AND status = 'running' "
            "RETURNING study_id, max_attempts");
        if (r.empty()) return false;
        pg_write_results(tx, job.run_id, results);
        end_attempt(tx, job, "succeeded", now);
        // the look's last run decides whether a study run until resolved goes on
        if (!r[0][0].is_null() && pg_add_next_look(tx, r[0][0].as<std::int64_t>(), r[0][1].as<int>()) > 0)
            tx.exec("NOTIFY snowdem_runs");
        return true;
    });
}

bool PgStore::fail(const ClaimedJob& job, const std::string& owner, const std::string& error) {
    return end(job, owner, "failed", error, "failed");
}

bool PgStore::cancel(const ClaimedJob& job, const std::string& owner) {
    return end(job, owner, "cancelled", std::nullopt, "cancelled");
}

bool PgStore::release(const ClaimedJob& job, const std::string& owner) {
    return transact([&](pqxx::work& tx) {
        const double now = unix_now_s();
        PgParams p;
        p.add(job.run_id).add(owner).add(now).add(job.attempt);
        const auto r = p.exec(tx,
            "UPDATE runs SET status = CASE WHEN cancel_requested THEN 'cancelled' ELSE 'queued' END, "
            "finished_at = CASE WHEN cancel_requested THEN $3::double precision ELSE NULL END, "
            "attempts = greatest(0, attempts - 1), lease_owner = NULL, lease_expires_at = NULL, progress = 0, "
            "phase = NULL WHERE id = $1 AND lease_owner = $2 AND attempts = $4 AND status = 'running'");
        if (r.affected_rows() != 1) return false;
        end_attempt(tx, job, "released", now);
        tx.exec("NOTIFY snowdem_runs");
        return true;
    });
}

void PgStore::heartbeat(const std::string& name, long pid, double started_at) {
    transact([&](pqxx::work& tx) {
        PgParams p;
        p.add(name).add(pid).add(started_at).add(unix_now_s());
        p.exec(tx, "INSERT INTO workers (name, pid, started_at, last_seen_at) VALUES ($1, $2, $3, $4) "
                   "ON CONFLICT (name) DO UPDATE SET pid = excluded.pid, last_seen_at = excluded.last_seen_at");
    });
}

}  // namespace snowdem::service
