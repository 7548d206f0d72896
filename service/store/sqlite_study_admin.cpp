// The study list, a study's cancel, the delete of a run or a study, and the
// retention limits' delete of old finished studies, on SQLite.
#include "service/common/clock.h"
#include "service/store/sqlite_store.h"
#include "service/store/study_list_sql.h"

namespace snowdem::service {

StudyPage SqliteStore::list_studies(const StudyQuery& q) {
    // ?1/?2 NULL means "any": one statement for every filter combination.
    const std::string sql = study_list_select(q.metric) +
                            " WHERE (?1 IS NULL OR status = ?1) AND (?2 IS NULL OR instr(lower(name), lower(?2)) > 0)"
                            " ORDER BY " + study_order_by(q.sort) + " LIMIT ?3 OFFSET ?4";
    auto st = db_.prepare(sql);
    st.bind(1, q.status).bind(2, q.name_contains).bind(3, q.limit + 1).bind(4, q.offset);
    StudyPage page;
    while (st.step()) {
        StudyListItem s;
        s.id = st.int64(0);
        s.name = st.text(1);
        s.bed_count = static_cast<int>(st.int64(2));
        s.created_at = st.real(3);
        s.runs.queued = static_cast<long>(st.int64(4));
        s.runs.running = static_cast<long>(st.int64(5));
        s.runs.succeeded = static_cast<long>(st.int64(6));
        s.runs.failed = static_cast<long>(st.int64(7));
        s.runs.cancelled = static_cast<long>(st.int64(8));
        s.status = st.text(9);
        s.metric = st.real_opt(10);
        page.studies.push_back(std::move(s));
    }
    if (static_cast<int>(page.studies.size()) > q.limit) {
        page.studies.resize(static_cast<std::size_t>(q.limit));
        page.next_offset = q.offset + q.limit;
    }
    return page;
}

std::optional<long> SqliteStore::cancel_study(std::int64_t id) {
    Transaction tx(db_);
    {
        auto st = db_.prepare("SELECT 1 FROM studies WHERE id = ?1");
        st.bind(1, id);
        if (!st.step()) return std::nullopt;
    }
    auto queued = db_.prepare(
        "UPDATE runs SET status = 'cancelled', finished_at = ?2, cancel_requested = 1 "
        "WHERE study_id = ?1 AND status = 'queued'");
    queued.bind(1, id).bind(2, unix_now_s());
    queued.run();
    auto running = db_.prepare("UPDATE runs SET cancel_requested = 1 WHERE study_id = ?1 AND status = 'running'");
    running.bind(1, id);
    running.run();
    const long still_running = db_.changes();
    tx.commit();
    return still_running;
}

void SqliteStore::delete_runs_where(const char* where, std::int64_t id) {
    // Replays of the submission that made them would point at nothing: their keys go too.
    auto keys = db_.prepare(std::string("DELETE FROM idempotency_keys WHERE location IN "
                                        "(SELECT '/v1/runs/' || id FROM runs WHERE ") + where + ")");
    keys.bind(1, id);
    keys.run();
    // samples, averages, summaries, pressure profiles, frames, run_files and attempts go by ON DELETE CASCADE
    auto runs = db_.prepare(std::string("DELETE FROM runs WHERE ") + where);
    runs.bind(1, id);
    runs.run();
}

bool SqliteStore::delete_run(std::int64_t id) {
    Transaction tx(db_);
    delete_runs_where("id = ?1", id);
    const bool found = db_.changes() > 0;
    tx.commit();
    return found;
}

bool SqliteStore::delete_study(std::int64_t id) {
    Transaction tx(db_);
    delete_runs_where("study_id = ?1", id);
    auto keys = db_.prepare("DELETE FROM idempotency_keys WHERE location = '/v1/studies/' || ?1");
    keys.bind(1, id);
    keys.run();
    auto st = db_.prepare("DELETE FROM studies WHERE id = ?1");
    st.bind(1, id);
    st.run();
    const bool found = db_.changes() > 0;
    tx.commit();
    return found;
}

std::vector<std::int64_t> SqliteStore::delete_studies_finished_before(double unix_s) {
    std::vector<std::int64_t> ids;
    {
        auto st = db_.prepare(studies_finished_before_sql("?1"));
        st.bind(1, unix_s);
        while (st.step()) ids.push_back(st.int64(0));
    }
    return delete_each_study(ids);
}

std::vector<std::int64_t> SqliteStore::delete_studies_beyond_newest(long keep) {
    std::vector<std::int64_t> ids;
    {
        auto st = db_.prepare(studies_beyond_newest_sql("?1"));
        st.bind(1, static_cast<std::int64_t>(keep));
        while (st.step()) ids.push_back(st.int64(0));
    }
    return delete_each_study(ids);
}

}  // namespace snowdem::service
