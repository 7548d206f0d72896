#pragma once
// Reading RunRow / StudyRow from a statement over the columns kRunColumns / kStudyColumns.
#include "service/store/sqlite.h"
#include "service/store/store_types.h"

namespace snowdem::service {

inline constexpr const char* kRunColumns =
    "id, study_id, board_index, bed_index, board_name, bed_key, request_json, scenario_json, status, "
    "progress, phase, attempts, max_attempts, cancel_requested, lease_owner, lease_expires_at, "
    "created_at, started_at, finished_at, error";
inline constexpr const char* kStudyColumns = "id, name, request_json, scenario_json, bed_count, created_at";

RunRow read_run(const Statement& st);
StudyRow read_study(const Statement& st);

}  // namespace snowdem::service
