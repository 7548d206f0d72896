// The study list, a study's cancel, the delete of runs and studies (the
// retention limits' among them), and a study's next look, on PostgreSQL.
#include "service/common/clock.h"
#include "service/store/pg_params.h"
#include "service/store/pg_transact.h"
#include "service/store/study_list_sql.h"
#include "service/store/study_looks.h"

namespace snowdem::service {
namespace {

/// Deletes the runs `where` selects ($1 bound to `id`); results, frames,
/// files and attempts go by ON DELETE CASCADE, the runs' idempotency keys too.
void delete_runs_where(pqxx::transaction_base& tx, const std::string& where, std::int64_t id) {
    tx.exec_params("DELETE FROM idempotency_keys WHERE location IN (SELECT '/v1/runs/' || id FROM runs WHERE " + where +
                       ")",
                   id);
    tx.exec_params("DELETE FROM runs WHERE " + where, id);
}

}  // namespace

StudyPage PgStore::list_studies(const StudyQuery& q) {
    return transact([&](pqxx::work& tx) {
        PgParams p;
        p.add(q.status).add(q.name_contains).add(q.limit + 1).add(q.offset);
        const std::string sql = study_list_select(q.metric) +
                                " WHERE ($1::text IS NULL OR status = $1) AND "
                                "($2::text IS NULL OR strpos(lower(name), lower($2)) > 0) ORDER BY " +
                                study_order_by(q.sort, " COLLATE \"C\"") + " LIMIT $3 OFFSET $4";
        StudyPage page;
        for (const auto& row : p.exec(tx, sql)) {
            StudyListItem s;
            s.id = row[0].as<std::int64_t>();
            s.name = row[1].as<std::string>();
            s.bed_count = row[2].as<int>();
            s.created_at = row[3].as<double>();
            s.runs.queued = row[4].as<long>();
            s.runs.running = row[5].as<long>();
            s.runs.succeeded = row[6].as<long>();
            s.runs.failed = row[7].as<long>();
            s.runs.cancelled = row[8].as<long>();
            s.status = row[9].as<std::string>();
            s.metric = pg_real_opt(row, 10);
            page.studies.push_back(std::move(s));
        }
        if (static_cast<int>(page.studies.size()) > q.limit) {
            page.studies.resize(static_cast<std::size_t>(q.limit));
            page.next_offset = q.offset + q.limit;
        }
        return page;
    });
}

std::optional<long> PgStore::cancel_study(std::int64_t id) {
    return transact([&](pqxx::work& tx) -> std::optional<long> {
        if (tx.exec_params("SELECT 1 FROM studies WHERE id = $1 FOR UPDATE", id).empty()) return std::nullopt;
        PgParams p;
        p.add(id).add(unix_now_s());
        p.exec(tx, "UPDATE runs SET status = 'cancelled', finished_at = $2, cancel_requested = true "
                   "WHERE study_id = $1 AND status = 'queued'");
        const auto running =
            tx.exec_params("UPDATE runs SET cancel_requested = true WHERE study_id = $1 AND status = 'running'", id);
        return static_cast<long>(running.affected_rows());
    });
}

bool PgStore::delete_run(std::int64_t id) {
    return transact([&](pqxx::work& tx) {
        if (tx.exec_params("SELECT 1 FROM runs WHERE id = $1 FOR UPDATE", id).empty()) return false;
        delete_runs_where(tx, "id = $1", id);
        return true;
    });
}

bool PgStore::delete_study(std::int64_t id) {
    return transact([&](pqxx::work& tx) {
        // the study's row lock keeps a next look from adding runs meanwhile
        if (tx.exec_params("SELECT 1 FROM studies WHERE id = $1 FOR UPDATE", id).empty()) return false;
        delete_runs_where(tx, "study_id = $1", id);
        tx.exec_params("DELETE FROM idempotency_keys WHERE location = '/v1/studies/' || $1::bigint", id);
        tx.exec_params("DELETE FROM studies WHERE id = $1", id);
        return true;
    });
}

std::vector<std::int64_t> PgStore::delete_studies_finished_before(double unix_s) {
    const auto ids = transact([&](pqxx::work& tx) {
        std::vector<std::int64_t> out;
        PgParams p;
        p.add(unix_s);
        for (const auto& row : p.exec(tx, studies_finished_before_sql("$1::double precision")))
            out.push_back(row[0].as<std::int64_t>());
        return out;
    });
    return delete_each_study(ids);  // each under the study's row lock (delete_study)
}

std::vector<std::int64_t> PgStore::delete_studies_beyond_newest(long keep) {
    const auto ids = transact([&](pqxx::work& tx) {
        std::vector<std::int64_t> out;
        PgParams p;
        p.add(static_cast<std::int64_t>(keep));
        for (const auto& row : p.exec(tx, studies_beyond_newest_sql("$1::bigint")))
            out.push_back(row[0].as<std::int64_t>());
        return out;
    });
    return delete_each_study(ids);
}

int pg_add_next_look(pqxx::transaction_base& tx, std::int64_t study_id, int max_attempts) {
    // the row lock serialises the look's last runs committing on two machines
    const auto study = tx.exec_params("SELECT scenario_json, bed_count FROM studies WHERE id = $1 FOR UPDATE", study_id);
    if (study.empty()) return 0;
    std::vector<solver::RunRecord> records;
    for (const auto& row : tx.exec_params("SELECT id, status FROM runs WHERE study_id = $1", study_id)) {
        if (row[1].as<std::string>() != "succeeded") return 0;  // the look is not over (or a run failed: stop adding)
        if (auto r = pg_read_record(tx, row[0].as<std::int64_t>(), /*with_samples=*/false)) records.push_back(std::move(*r));
    }
    const auto look = plan_next_look(study[0][0].as<std::string>(), study[0][1].as<int>(), records);
    if (!look) return 0;
    pg_insert_runs(tx, study_id, look->runs, max_attempts, unix_now_s());
    tx.exec_params("UPDATE studies SET bed_count = $2 WHERE id = $1", study_id, look->bed_count);
    return static_cast<int>(look->runs.size());
}

}  // namespace snowdem::service
