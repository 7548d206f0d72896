#include "service/store/pg_store.h"

#include "service/common/clock.h"
#include "service/store/migrations.h"
#include "service/store/pg_params.h"
#include "service/store/pg_transact.h"
#include "service/store/row_readers.h"

#include <algorithm>

namespace snowdem::service {
namespace {

/// pg_advisory_xact_lock key that serialises migrations of one database.
constexpr std::int64_t kMigrationLock = 0x736e6f7764656d01;  // "snowdem" 1

}  // namespace

class PgStore::WorkListener final : public pqxx::notification_receiver {
public:
    explicit WorkListener(pqxx::connection& c) : pqxx::notification_receiver(c, "snowdem_runs") {}
    void operator()(const std::string&, int) override { news = true; }
    bool news = false;
};

PgStore::PgStore(std::string url, bool migrate_schema) : url_(std::move(url)) {
    connection();  // fail early on a bad URL
    if (migrate_schema) migrate();
}

PgStore::~PgStore() { drop_connection(); }

void PgStore::drop_connection() {
    listener_.reset();  // unregisters from conn_
    conn_.reset();
}

std::optional<bool> PgStore::await_work(double timeout_s) {
    try {
        if (!listener_) listener_ = std::make_unique<WorkListener>(connection());  // issues LISTEN
        listener_->news = false;
        const long us = static_cast<long>(std::max(0.0, timeout_s) * 1e6);
        conn_->await_notification(us / 1000000, us % 1000000);
        return listener_->news;
    } catch (const pqxx::broken_connection& e) {
        drop_connection();
        throw StoreUnavailable(std::string("PostgreSQL connection lost: ") + e.what());
    }
}

pqxx::connection& PgStore::connection() {
    if (!conn_) {
        try {
            conn_ = std::make_unique<pqxx::connection>(url_);
        } catch (const pqxx::broken_connection& e) {
            throw StoreUnavailable(std::string("cannot connect to PostgreSQL: ") + e.what());
        }
    }
    return *conn_;
}

void PgStore::migrate() {
    transact([&](pqxx::work& tx) {
        tx.exec_params("SELECT pg_advisory_xact_lock($1)", kMigrationLock);
        tx.exec("CREATE TABLE IF NOT EXISTS schema_migrations (version integer PRIMARY KEY, "
                "name text NOT NULL, applied_at double precision NOT NULL)");
        const auto r = tx.exec("SELECT coalesce(max(version), 0) FROM schema_migrations");
        const int version = r[0][0].as<int>();
        const auto& migrations = embedded_pg_migrations();
        const int newest = migrations.empty() ? 0 : migrations.back().version;
        if (version > newest)
            throw std::runtime_error("the PostgreSQL schema has version " + std::to_string(version) +
                                     ", newer than this snowdem knows (" + std::to_string(newest) + ")");
        for (const Migration& m : migrations) {
            if (m.version <= version) continue;
            tx.exec(m.sql);
            tx.exec_params("INSERT INTO schema_migrations (version, name, applied_at) VALUES ($1, $2, $3)", m.version,
                           m.name, unix_now_s());
        }
    });
}

void PgStore::ping() {
    transact([](pqxx::work& tx) { tx.exec("SELECT 1"); });
}

SubmitOutcome PgStore::submit(const Submission& s) {
    return transact([&](pqxx::work& tx) {
        SubmitOutcome out;
        if (s.idempotency_key) {
            // two submissions of one key wait for each other: the second replays
            tx.exec_params("SELECT pg_advisory_xact_lock(hashtext($1))", *s.idempotency_key);
            const auto prior = tx.exec_params(
                "SELECT route, request_json, status, response_json, coalesce(location, '') FROM idempotency_keys "
                "WHERE key = $1",
                *s.idempotency_key);
            if (!prior.empty()) {
                const auto& p = prior[0];
                const bool same = p[0].as<std::string>() == s.route && p[1].as<std::string>() == s.request_json;
                out.kind = same ? SubmitOutcome::Kind::replayed : SubmitOutcome::Kind::key_conflict;
                out.response = {p[2].as<int>(), p[3].as<std::string>(), p[4].as<std::string>()};
                return out;
            }
        }
        if (s.max_queued > 0) {
            out.queued = tx.exec("SELECT count(*) FROM runs WHERE status = 'queued'")[0][0].as<long>();
            if (out.queued + static_cast<long>(s.runs.size()) > s.max_queued) {
                out.kind = SubmitOutcome::Kind::queue_full;
                return out;
            }
        }
        const double now = unix_now_s();
        std::int64_t study_id = 0;
        if (s.study) {
            PgParams p;
            p.add(s.study->name).add(s.study->request_json).add(s.study->scenario_json).add(s.study->bed_count).add(now);
            study_id = p.exec(tx, "INSERT INTO studies (name, request_json, scenario_json, bed_count, created_at) "
                                  "VALUES ($1, $2, $3, $4, $5) RETURNING id")[0][0]
                           .as<std::int64_t>();
        }
        const auto run_ids = pg_insert_runs(tx, s.study ? std::optional<std::int64_t>(study_id) : std::nullopt, s.runs,
                                            s.max_attempts, now);
        out.response = s.respond(study_id, run_ids);
        if (s.idempotency_key) {
            PgParams p;
            p.add(*s.idempotency_key).add(s.route).add(s.request_json).add(out.response.status);
            p.add(out.response.body).add(out.response.location).add(now);
            p.exec(tx, "INSERT INTO idempotency_keys (key, route, request_json, status, response_json, location, "
                       "created_at) VALUES ($1, $2, $3, $4, $5, $6, $7)");
        }
        // idle workers LISTEN on this channel
        tx.exec("NOTIFY snowdem_runs");
        out.kind = SubmitOutcome::Kind::created;
        return out;
    });
}

std::vector<std::int64_t> pg_insert_runs(pqxx::transaction_base& tx, std::optional<std::int64_t> study_id,
                                         const std::vector<NewRun>& runs, int max_attempts, double now) {
    std::vector<std::int64_t> ids;
    for (const NewRun& r : runs) {
        PgParams p;
        p.add(study_id).add(r.board_index).add(r.bed_index).add(r.board_name).add(r.bed_key);
        p.add(r.request_json).add(r.scenario_json).add(max_attempts).add(now);
        ids.push_back(p.exec(tx, "INSERT INTO runs (study_id, board_index, bed_index, board_name, bed_key, "
                                 "request_json, scenario_json, max_attempts, created_at) "
                                 "VALUES ($1, $2, $3, $4, $5, $6, $7, $8, $9) RETURNING id")[0][0]
                          .as<std::int64_t>());
    }
    return ids;
}

std::optional<RunRow> PgStore::get_run(std::int64_t id) {
    return transact([&](pqxx::work& tx) -> std::optional<RunRow> {
        const auto r = tx.exec_params(std::string("SELECT ") + kRunColumns + " FROM runs WHERE id = $1", id);
        if (r.empty()) return std::nullopt;
        return pg_read_run(r[0]);
    });
}

std::optional<StudyRow> PgStore::get_study(std::int64_t id) {
    return transact([&](pqxx::work& tx) -> std::optional<StudyRow> {
        const auto r = tx.exec_params(std::string("SELECT ") + kStudyColumns + " FROM studies WHERE id = $1", id);
        if (r.empty()) return std::nullopt;
        return pg_read_study(r[0]);
    });
}

std::vector<RunRow> PgStore::study_runs(std::int64_t study_id) {
    return transact([&](pqxx::work& tx) {
        std::vector<RunRow> rows;
        for (const auto& row : tx.exec_params(std::string("SELECT ") + kRunColumns +
                                                  " FROM runs WHERE study_id = $1 ORDER BY board_index, bed_index",
                                              study_id))
            rows.push_back(pg_read_run(row));
        return rows;
    });
}

RunPage PgStore::list_runs(const RunQuery& q) {
    return transact([&](pqxx::work& tx) {
        PgParams p;
        p.add(q.after_id);
        p.add(q.status ? std::optional<std::string>(std::string(to_string(*q.status))) : std::nullopt);
        p.add(q.study_id).add(q.limit + 1);
        RunPage page;
        for (const auto& row : p.exec(tx, std::string("SELECT ") + kRunColumns +
                                              " FROM runs WHERE id > $1 AND ($2::text IS NULL OR status = $2) "
                                              "AND ($3::bigint IS NULL OR study_id = $3) ORDER BY id LIMIT $4"))
            page.runs.push_back(pg_read_run(row));
        if (static_cast<int>(page.runs.size()) > q.limit) {
            page.runs.resize(static_cast<std::size_t>(q.limit));
            page.next_after_id = page.runs.back().id;
        }
        return page;
    });
}

StatusCounts PgStore::count_by_status() {
    return transact([&](pqxx::work& tx) {
        StatusCounts c;
        for (const auto& row : tx.exec("SELECT status, count(*) FROM runs GROUP BY status")) {
            const auto s = parse_run_status(row[0].as<std::string>());
            const long n = row[1].as<long>();
            if (s) c.of(*s) = n;
        }
        return c;
    });
}

std::optional<RunRow> PgStore::request_cancel(std::int64_t id) {
    return transact([&](pqxx::work& tx) -> std::optional<RunRow> {
        const auto r = tx.exec_params(
            std::string("UPDATE runs SET "
                        "status = CASE WHEN status = 'queued' THEN 'cancelled' ELSE status END, "
                        "finished_at = CASE WHEN status = 'queued' THEN $2::double precision ELSE finished_at END, "
                        "cancel_requested = CASE WHEN status IN ('queued', 'running') THEN true "
                        "ELSE cancel_requested END WHERE id = $1 RETURNING ") + kRunColumns,
            id, unix_now_s());
        if (r.empty()) return std::nullopt;
        return pg_read_run(r[0]);
    });
}

JobSeconds PgStore::job_seconds(const std::vector<double>& bounds_s) {
    return transact([&](pqxx::work& tx) {
        std::string sql = "SELECT count(*), coalesce(sum(d), 0)";
        PgParams p;
        for (std::size_t i = 0; i < bounds_s.size(); ++i) {
            sql += ", count(*) FILTER (WHERE d <= $" + std::to_string(i + 1) + "::double precision)";
            p.add(bounds_s[i]);
        }
        sql += " FROM (SELECT finished_at - started_at AS d FROM runs WHERE status = 'succeeded' "
               "AND started_at IS NOT NULL) AS done";
        const auto row = p.exec(tx, sql)[0];
        JobSeconds out;
        out.count = row[0].as<long>();
        out.sum_s = row[1].as<double>();
        for (std::size_t i = 0; i < bounds_s.size(); ++i) out.at_most.push_back(row[static_cast<int>(i + 2)].as<long>());
        return out;
    });
}

double PgStore::recent_particle_steps_per_s(int runs) {
    return transact([&](pqxx::work& tx) {
        return tx.exec_params("SELECT coalesce(avg(particle_steps_per_s), 0) FROM (SELECT s.particle_steps_per_s FROM "
                              "summaries s JOIN runs r ON r.id = s.run_id ORDER BY r.finished_at DESC LIMIT $1) AS recent",
                              runs)[0][0]
            .as<double>();
    });
}

long PgStore::workers_seen_since(double unix_s) {
    return transact([&](pqxx::work& tx) {
        PgParams p;
        p.add(unix_s);
        return p.exec(tx, "SELECT count(*) FROM workers WHERE last_seen_at > $1")[0][0].as<long>();
    });
}

}  // namespace snowdem::service
