#pragma once
// The study list's query, shared by both backends: each study with its runs
// counted by status and its status derived as study_status() does.
#include "service/store/store_types.h"
#include "service/store/study_metric.h"

#include <optional>
#include <stdexcept>
#include <string>

namespace snowdem::service {

/// Columns: id, name, bed_count, created_at, queued, running, succeeded,
/// failed, cancelled, status. Append WHERE / ORDER BY / LIMIT over them.
inline constexpr const char* kStudyListSelect =
    "SELECT * FROM (SELECT id, name, bed_count, created_at, queued, running, succeeded, failed, cancelled, "
    "CASE WHEN queued + running > 0 THEN "
    "       CASE WHEN running + succeeded + failed + cancelled > 0 THEN 'running' ELSE 'queued' END "
    "     WHEN failed > 0 THEN 'failed' WHEN cancelled > 0 THEN 'cancelled' ELSE 'succeeded' END AS status "
    "FROM (SELECT s.id, s.name, s.bed_count, s.created_at, "
    "count(r.id) FILTER (WHERE r.status = 'queued') AS queued, "
    "count(r.id) FILTER (WHERE r.status = 'running') AS running, "
    "count(r.id) FILTER (WHERE r.status = 'succeeded') AS succeeded, "
    "count(r.id) FILTER (WHERE r.status = 'failed') AS failed, "
    "count(r.id) FILTER (WHERE r.status = 'cancelled') AS cancelled "
    "FROM studies s LEFT JOIN runs r ON r.study_id = s.id "
    "GROUP BY s.id, s.name, s.bed_count, s.created_at) AS counted) AS listed";

/// kStudyListSelect with an 11th column, metric: the mean of `metric` (a key
/// of study_metric.h) over each study's succeeded runs, NULL for none or
/// without a metric. An unknown key throws (it must never reach the SQL).
inline std::string study_list_select(const std::optional<std::string>& metric) {
    if (!metric) return std::string("SELECT base.*, CAST(NULL AS double precision) AS metric FROM (") + kStudyListSelect +
                        ") AS base";
    const auto m = find_study_metric(*metric);
    if (!m) throw std::invalid_argument("no study metric '" + *metric + "'");
    return std::string("SELECT base.*, m.metric FROM (") + kStudyListSelect +
           ") AS base LEFT JOIN (SELECT r.study_id, avg(" + std::string(m->sql) +
           ") AS metric FROM runs r JOIN summaries su ON su.run_id = r.id WHERE r.status = 'succeeded' "
           "GROUP BY r.study_id) AS m ON m.study_id = base.id";
}

/// Ids of the studies none of whose runs is queued or running and whose last
/// run ended before the parameter (a study without runs: created before it),
/// oldest first; `param` is the engine's first placeholder ("?1", "$1").
inline std::string studies_finished_before_sql(const std::string& param) {
    return "SELECT s.id FROM studies s LEFT JOIN runs r ON r.study_id = s.id GROUP BY s.id, s.created_at "
           "HAVING count(r.id) FILTER (WHERE r.status IN ('queued', 'running')) = 0 "
           "AND coalesce(max(r.finished_at), s.created_at) < " + param + " ORDER BY s.id";
}

/// Ids of the studies none of whose runs is queued or running that are not
/// among the newest `param` studies (by created_at, then id), oldest first;
/// `param` is the engine's first placeholder, typed for a LIMIT ("?1", "$1::bigint").
inline std::string studies_beyond_newest_sql(const std::string& param) {
    return "SELECT s.id FROM studies s LEFT JOIN runs r ON r.study_id = s.id "
           "WHERE s.id NOT IN (SELECT id FROM studies ORDER BY created_at DESC, id DESC LIMIT " + param + ") "
           "GROUP BY s.id HAVING count(r.id) FILTER (WHERE r.status IN ('queued', 'running')) = 0 ORDER BY s.id";
}

/// ORDER BY of a sort, ties broken by id in the same direction. Names sort by
/// their lower case in byte order (`byte_order`: the engine's clause for it),
/// the same on every backend whatever the server's locale.
inline std::string study_order_by(StudySort sort, const std::string& byte_order = "") {
    const std::string name = "lower(name)" + byte_order;
    switch (sort) {
        case StudySort::created_at: return "created_at, id";
        case StudySort::created_at_desc: return "created_at DESC, id DESC";
        case StudySort::name: return name + ", id";
        case StudySort::name_desc: return name + " DESC, id DESC";
        case StudySort::status: return "status, id";
        case StudySort::status_desc: return "status DESC, id DESC";
        case StudySort::metric: return "metric IS NULL, metric, id";
        case StudySort::metric_desc: return "metric IS NULL, metric DESC, id DESC";
    }
    return "id";
}

}  // namespace snowdem::service
