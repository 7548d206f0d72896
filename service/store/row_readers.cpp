#include "service/store/row_readers.h"

#include <stdexcept>

namespace snowdem::service {

std::string_view to_string(RunStatus s) {
    switch (s) {
        case RunStatus::queued: return "queued";
        case RunStatus::running: return "running";
        case RunStatus::succeeded: return "succeeded";
        case RunStatus::failed: return "failed";
        case RunStatus::cancelled: return "cancelled";
    }
    return "unknown";
}

std::optional<RunStatus> parse_run_status(std::string_view s) {
    for (RunStatus v : {RunStatus::queued, RunStatus::running, RunStatus::succeeded, RunStatus::failed,
                        RunStatus::cancelled})
        if (to_string(v) == s) return v;
    return std::nullopt;
}

std::string_view study_status(const StatusCounts& c) {
    if (c.queued + c.running > 0) return c.running + c.succeeded + c.failed + c.cancelled > 0 ? "running" : "queued";
    if (c.failed > 0) return "failed";
    if (c.cancelled > 0) return "cancelled";
    return "succeeded";
}

long& StatusCounts::of(RunStatus s) {
    switch (s) {
        case RunStatus::queued: return queued;
        case RunStatus::running: return running;
        case RunStatus::succeeded: return succeeded;
        case RunStatus::failed: return failed;
        case RunStatus::cancelled: return cancelled;
    }
    throw std::logic_error("StatusCounts::of: no such status");
}

StatusCounts count_runs(const std::vector<RunRow>& rows) {
    StatusCounts c;
    for (const RunRow& r : rows) ++c.of(r.status);
    return c;
}

std::optional<StudySort> parse_study_sort(std::string_view s) {
    static constexpr std::pair<std::string_view, StudySort> kSorts[] = {
        {"created_at", StudySort::created_at}, {"-created_at", StudySort::created_at_desc},
        {"name", StudySort::name},             {"-name", StudySort::name_desc},
        {"status", StudySort::status},         {"-status", StudySort::status_desc},
    };
    for (const auto& [text, sort] : kSorts)
        if (text == s) return sort;
    return std::nullopt;
}

RunRow read_run(const Statement& st) {
    RunRow r;
    r.id = st.int64(0);
    if (!st.is_null(1)) r.study_id = st.int64(1);
    r.board_index = static_cast<int>(st.int64(2));
    r.bed_index = static_cast<int>(st.int64(3));
    r.board_name = st.text(4);
    r.bed_key = st.text(5);
    r.request_json = st.text(6);
    r.scenario_json = st.text(7);
    const auto status = parse_run_status(st.text(8));
    if (!status) throw std::runtime_error("run " + std::to_string(r.id) + " has unknown status " + st.text(8));
    r.status = *status;
    r.progress = st.real(9);
    r.phase = st.text_opt(10);
    r.attempts = static_cast<int>(st.int64(11));
    r.max_attempts = static_cast<int>(st.int64(12));
    r.cancel_requested = st.int64(13) != 0;
    r.lease_owner = st.text_opt(14);
    r.lease_expires_at = st.real_opt(15);
    r.created_at = st.real(16);
    r.started_at = st.real_opt(17);
    r.finished_at = st.real_opt(18);
    r.error = st.text_opt(19);
    return r;
}

StudyRow read_study(const Statement& st) {
    StudyRow s;
    s.id = st.int64(0);
    s.name = st.text(1);
    s.request_json = st.text(2);
    s.scenario_json = st.text(3);
    s.bed_count = static_cast<int>(st.int64(4));
    s.created_at = st.real(5);
    return s;
}

}  // namespace snowdem::service
