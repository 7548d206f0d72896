#pragma once
// Rows of the store as plain structs (no SQLite, no solver types).
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace snowdem::service {

enum class RunStatus { queued, running, succeeded, failed, cancelled };
std::string_view to_string(RunStatus s);
std::optional<RunStatus> parse_run_status(std::string_view s);
inline bool is_terminal(RunStatus s) {
    return s == RunStatus::succeeded || s == RunStatus::failed || s == RunStatus::cancelled;
}

/// One run: one board on one bed; also the job in the queue.
struct RunRow {
    std::int64_t id = 0;
    std::optional<std::int64_t> study_id;
    int board_index = 0, bed_index = 0;
    std::string board_name, bed_key;
    std::string request_json, scenario_json;
    RunStatus status = RunStatus::queued;
    double progress = 0;  ///< 0..1
    std::optional<std::string> phase;
    int attempts = 0, max_attempts = 0;
    bool cancel_requested = false;
    std::optional<std::string> lease_owner;
    std::optional<double> lease_expires_at;  ///< unix s
    double created_at = 0;                   ///< unix s
    std::optional<double> started_at, finished_at;
    std::optional<std::string> error;
};

struct StudyRow {
    std::int64_t id = 0;
    std::string name;
    std::string request_json, scenario_json;
    int bed_count = 1;
    double created_at = 0;
};

/// A run to enqueue.
struct NewRun {
    int board_index = 0, bed_index = 0;
    std::string board_name, bed_key;
    std::string request_json, scenario_json;
};

/// A study to enqueue with its runs (board-major: board b, bed k at b * bed_count + k).
struct NewStudy {
    std::string name, request_json, scenario_json;
    int bed_count = 1;
};

/// Filter and position of one page of GET /v1/runs.
struct RunQuery {
    std::optional<RunStatus> status;
    std::optional<std::int64_t> study_id;
    std::int64_t after_id = 0;  ///< runs with id > after_id
    int limit = 20;
};

struct RunPage {
    std::vector<RunRow> runs;
    std::optional<std::int64_t> next_after_id;  ///< set when more rows follow
};

/// Count of runs per status.
struct StatusCounts {
    long queued = 0, running = 0, succeeded = 0, failed = 0, cancelled = 0;
    long total() const { return queued + running + succeeded + failed + cancelled; }
    /// The count of one status.
    long& of(RunStatus s);
};

/// A study's status from its runs' counts: queued while none has started,
/// running while any is queued or running, then failed, cancelled or succeeded.
std::string_view study_status(const StatusCounts& c);
/// The runs counted by status (a study's runs, for its view and its events).
StatusCounts count_runs(const std::vector<RunRow>& rows);

/// Orders of GET /v1/studies; ties are broken by id. `metric` orders by
/// StudyQuery::metric, studies without a value last in either direction.
enum class StudySort { created_at, created_at_desc, name, name_desc, status, status_desc, metric, metric_desc };
/// "created_at", "-created_at", "name", "-name", "status", "-status".
std::optional<StudySort> parse_study_sort(std::string_view s);

/// Filter, order and position of one page of GET /v1/studies.
struct StudyQuery {
    std::optional<std::string> status;         ///< a study status (see study_status)
    std::optional<std::string> name_contains;  ///< case-insensitive substring of the name
    StudySort sort = StudySort::created_at_desc;
    std::optional<std::string> metric;         ///< a key of study_metrics(): its mean is listed (and sorted by)
    std::int64_t offset = 0;                   ///< studies skipped in this order
    int limit = 20;
};

/// One study of the list, without its bodies.
struct StudyListItem {
    std::int64_t id = 0;
    std::string name;
    std::string status;  ///< study_status of `runs`
    int bed_count = 1;
    double created_at = 0;  ///< unix s
    StatusCounts runs;
    std::optional<double> metric;  ///< StudyQuery::metric's mean over the succeeded runs; none without one
};

struct StudyPage {
    std::vector<StudyListItem> studies;
    std::optional<std::int64_t> next_offset;  ///< set when more rows follow
};

/// A job a worker now holds.
struct ClaimedJob {
    std::int64_t run_id = 0;
    std::string scenario_json;  ///< resolved study holding exactly this run's board
    std::string board_name;
    int bed_index = 0;
    int attempt = 0;  ///< 1 for the first claim; the fencing token every later write of the job must match
    double started_at = 0;
};

/// What a lease renewal found.
struct LeaseState {
    bool held = false;              ///< false: the job was taken away (expired and reaped, or deleted)
    bool cancel_requested = false;
};

/// Wall time of succeeded runs, claim to results: a cumulative histogram.
struct JobSeconds {
    long count = 0;
    double sum_s = 0;
    std::vector<long> at_most;  ///< runs with duration <= each bucket bound
};

}  // namespace snowdem::service
