// The job queue over the runs table on SQLite. Every write of a claimed job
// checks its owner and its attempt (the fencing token).
#include "service/store/run_result_rows.h"
#include "service/store/sqlite_store.h"

#include "service/common/clock.h"
#include "service/store/study_looks.h"

namespace snowdem::service {

std::optional<ClaimedJob> SqliteStore::claim(const std::string& owner, double lease_s) {
    const double now = unix_now_s();
    Transaction tx(db_);
    // The claim itself is this one statement; the attempts row only audits it.
    auto st = db_.prepare(
        "UPDATE runs SET status = 'running', attempts = attempts + 1, lease_owner = ?1, "
        "lease_expires_at = ?2, started_at = ?3, progress = 0, phase = NULL, error = NULL "
        "WHERE id = (SELECT id FROM runs WHERE status = 'queued' ORDER BY id LIMIT 1) "
        "RETURNING id, scenario_json, board_name, bed_index, attempts");
    st.bind(1, owner).bind(2, now + lease_s).bind(3, now);
    if (!st.step()) return std::nullopt;
    ClaimedJob job;
    job.run_id = st.int64(0);
    job.scenario_json = st.text(1);
    job.board_name = st.text(2);
    job.bed_index = static_cast<int>(st.int64(3));
    job.attempt = static_cast<int>(st.int64(4));
    job.started_at = now;
    st.run();
    auto audit = db_.prepare("INSERT INTO attempts (run_id, attempt, worker, started_at) VALUES (?1, ?2, ?3, ?4)");
    audit.bind(1, job.run_id).bind(2, job.attempt).bind(3, owner).bind(4, now);
    audit.run();
    tx.commit();
    return job;
}

LeaseState SqliteStore::renew(const ClaimedJob& job, const std::string& owner, double lease_s, double progress,
                              const std::string& phase) {
    auto st = db_.prepare(
        "UPDATE runs SET lease_expires_at = ?3, progress = max(progress, min(1.0, max(0.0, ?4))), phase = ?5 "
        "WHERE id = ?1 AND lease_owner = ?2 AND attempts = ?6 AND status = 'running' RETURNING cancel_requested");
    st.bind(1, job.run_id).bind(6, job.attempt).bind(2, owner).bind(3, unix_now_s() + lease_s).bind_finite(4, progress).bind(5, phase);
    LeaseState s;
    if (st.step()) {
        s.held = true;
        s.cancel_requested = st.int64(0) != 0;
    }
    st.run();
    return s;
}

int SqliteStore::reap_expired() {
    const double now = unix_now_s();
    Transaction tx(db_);
    auto audit = db_.prepare(
        "UPDATE attempts SET ended_at = ?1, outcome = 'lease_expired' WHERE ended_at IS NULL AND run_id IN "
        "(SELECT id FROM runs WHERE status = 'running' AND lease_expires_at < ?1)");
    audit.bind(1, now);
    audit.run();
    auto st = db_.prepare(
        "UPDATE runs SET "
        "status = CASE WHEN cancel_requested THEN 'cancelled' "
        "              WHEN attempts >= max_attempts THEN 'failed' ELSE 'queued' END, "
        "error = CASE WHEN cancel_requested THEN NULL WHEN attempts >= max_attempts THEN "
        "  'gave up after ' || attempts || ' attempts: the lease of worker ' || lease_owner || "
        "  ' expired (worker lost)' ELSE NULL END, "
        "finished_at = CASE WHEN cancel_requested OR attempts >= max_attempts THEN ?1 ELSE NULL END, "
        "progress = CASE WHEN cancel_requested OR attempts >= max_attempts THEN progress ELSE 0 END, "
        "lease_owner = NULL, lease_expires_at = NULL "
        "WHERE status = 'running' AND lease_expires_at < ?1");
    st.bind(1, now);
    st.run();
    const int n = db_.changes();
    tx.commit();
    return n;
}

void SqliteStore::end_attempt(const ClaimedJob& job, const char* outcome, double now) {
    auto st = db_.prepare(
        "UPDATE attempts SET ended_at = ?4, outcome = ?5 WHERE run_id = ?1 AND attempt = ?2 AND started_at = ?3");
    st.bind(1, job.run_id).bind(2, job.attempt).bind(3, job.started_at).bind(4, now).bind(5, outcome);
    st.run();
}

bool SqliteStore::end(const ClaimedJob& job, const std::string& owner, const char* status, const std::string* error,
                   const char* outcome) {
    const double now = unix_now_s();
    Transaction tx(db_);
    auto st = db_.prepare(
        "UPDATE runs SET status = ?3, error = ?4, finished_at = ?5, lease_expires_at = NULL, "
        "progress = CASE WHEN ?3 = 'succeeded' THEN 1.0 ELSE progress END "
        "WHERE id = ?1 AND lease_owner = ?2 AND attempts = ?6 AND status = 'running'");
    st.bind(1, job.run_id).bind(2, owner).bind(3, status).bind(6, job.attempt);
    if (error) st.bind(4, *error); else st.bind_null(4);
    st.bind(5, now);
    st.run();
    if (db_.changes() != 1) return false;  // lease lost: roll back
    end_attempt(job, outcome, now);
    tx.commit();
    return true;
}

bool SqliteStore::succeed(const ClaimedJob& job, const std::string& owner, const RunResults& results) {
    const double now = unix_now_s();
    Transaction tx(db_);
    // Results and the status change commit together: no partial result looks complete.
    auto st = db_.prepare(
        "UPDATE runs SET status = 'succeeded', progress = 1.0, error = NULL, finished_at = ?3, "
        "lease_expires_at = NULL WHERE id = ?1 AND lease_owner = ?2 AND attempts = ?4 AND status = 'running'");
    st.bind(1, job.run_id).bind(2, owner).bind(3, now).bind(4, job.attempt);
    st.run();
    if (db_.changes() != 1) return false;
    write_results(db_, job.run_id, results);
    end_attempt(job, "succeeded", now);
    // the look's last run decides whether a study run until resolved goes on
    auto st_study = db_.prepare("SELECT study_id, max_attempts FROM runs WHERE id = ?1 AND study_id IS NOT NULL");
    st_study.bind(1, job.run_id);
    if (st_study.step()) add_next_look(db_, st_study.int64(0), static_cast<int>(st_study.int64(1)));
    tx.commit();
    return true;
}

bool SqliteStore::fail(const ClaimedJob& job, const std::string& owner, const std::string& error) {
    return end(job, owner, "failed", &error, "failed");
}

bool SqliteStore::cancel(const ClaimedJob& job, const std::string& owner) {
    return end(job, owner, "cancelled", nullptr, "cancelled");
}

bool SqliteStore::release(const ClaimedJob& job, const std::string& owner) {
    const double now = unix_now_s();
    Transaction tx(db_);
    auto st = db_.prepare(
        "UPDATE runs SET status = CASE WHEN cancel_requested THEN 'cancelled' ELSE 'queued' END, "
        "finished_at = CASE WHEN cancel_requested THEN ?3 ELSE NULL END, "
        "attempts = max(0, attempts - 1), lease_owner = NULL, lease_expires_at = NULL, progress = 0, phase = NULL "
        "WHERE id = ?1 AND lease_owner = ?2 AND attempts = ?4 AND status = 'running'");
    st.bind(1, job.run_id).bind(2, owner).bind(3, now).bind(4, job.attempt);
    st.run();
    if (db_.changes() != 1) return false;
    end_attempt(job, "released", now);
    tx.commit();
    return true;
}

void SqliteStore::heartbeat(const std::string& name, long pid, double started_at) {
    auto st = db_.prepare(
        "INSERT INTO workers (name, pid, started_at, last_seen_at) VALUES (?1, ?2, ?3, ?4) "
        "ON CONFLICT(name) DO UPDATE SET pid = excluded.pid, last_seen_at = excluded.last_seen_at");
    st.bind(1, name).bind(2, static_cast<std::int64_t>(pid)).bind(3, started_at).bind(4, unix_now_s());
    st.run();
}

}  // namespace snowdem::service
