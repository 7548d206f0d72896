// RunRow and StudyRow from PostgreSQL rows over kRunColumns / kStudyColumns.
#include "service/store/pg_params.h"
#include "service/store/pg_store.h"

#include <stdexcept>

namespace snowdem::service {

RunRow pg_read_run(const pqxx::row& row) {
    RunRow r;
    r.id = row[0].as<std::int64_t>();
    if (!row[1].is_null()) r.study_id = row[1].as<std::int64_t>();
    r.board_index = row[2].as<int>();
    r.bed_index = row[3].as<int>();
    r.board_name = row[4].as<std::string>();
    r.bed_key = row[5].as<std::string>();
    r.request_json = row[6].as<std::string>();
    r.scenario_json = row[7].as<std::string>();
    const std::string status = row[8].as<std::string>();
    const auto parsed = parse_run_status(status);
    if (!parsed) throw std::runtime_error("run " + std::to_string(r.id) + " has unknown status " + status);
    r.status = *parsed;
    r.progress = row[9].as<double>();
    r.phase = pg_text_opt(row, 10);
    r.attempts = row[11].as<int>();
    r.max_attempts = row[12].as<int>();
    r.cancel_requested = row[13].as<bool>();
    r.lease_owner = pg_text_opt(row, 14);
    r.lease_expires_at = pg_real_opt(row, 15);
    r.created_at = row[16].as<double>();
    r.started_at = pg_real_opt(row, 17);
    r.finished_at = pg_real_opt(row, 18);
    r.error = pg_text_opt(row, 19);
    return r;
}

StudyRow pg_read_study(const pqxx::row& row) {
    StudyRow s;
    s.id = row[0].as<std::int64_t>();
    s.name = row[1].as<std::string>();
    s.request_json = row[2].as<std::string>();
    s.scenario_json = row[3].as<std::string>();
    s.bed_count = row[4].as<int>();
    s.created_at = row[5].as<double>();
    return s;
}

}  // namespace snowdem::service
