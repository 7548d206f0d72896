#include "service/api/json_views.h"

#include "service/common/clock.h"
#include "schema/results_codec.h"
#include "schema/scenario_codec.h"
#include "solver/study.h"

namespace snowdem::service {

using nlohmann::json;

namespace {

json time_or_null(const std::optional<double>& t) { return t ? json(format_rfc3339(*t)) : json(nullptr); }

json parse_or_null(const std::string& text) {
    json j = json::parse(text, nullptr, false);
    return j.is_discarded() ? json(nullptr) : j;
}

}  // namespace

json run_view(Store& store, const RunRow& r, bool with_details) {
    const std::string self = "/v1/runs/" + std::to_string(r.id);
    json j = {
        {"id", r.id},
        {"study_id", r.study_id ? json(*r.study_id) : json(nullptr)},
        {"board", r.board_name},
        {"board_index", r.board_index},
        {"bed_index", r.bed_index + 1},  // from 1, as the CLI's outputs count beds
        {"bed_key", r.bed_key},
        {"status", to_string(r.status)},
        {"progress", r.progress},
        {"phase", r.phase ? json(*r.phase) : json(nullptr)},
        {"attempts", r.attempts},
        {"max_attempts", r.max_attempts},
        {"cancel_requested", r.cancel_requested},
        {"worker", r.lease_owner ? json(*r.lease_owner) : json(nullptr)},
        {"created_at", format_rfc3339(r.created_at)},
        {"started_at", time_or_null(r.started_at)},
        {"finished_at", time_or_null(r.finished_at)},
        {"elapsed_s", r.started_at ? json(r.finished_at.value_or(unix_now_s()) - *r.started_at) : json(nullptr)},
        {"error", r.error ? json(*r.error) : json(nullptr)},
        {"links", {{"self", self}, {"cancel", self + ":cancel"}, {"timeseries", self + "/timeseries"},
                   {"averages", self + "/averages"}, {"pressure_profile", self + "/pressure_profile"},
                   {"frames", self + "/frames"}}},
    };
    if (r.study_id) j["links"]["study"] = "/v1/studies/" + std::to_string(*r.study_id);
    if (with_details) {
        const auto summary = r.status == RunStatus::succeeded ? store.read_summary(r.id) : std::nullopt;
        j["summary"] = summary ? schema::encode_summary(*summary) : json(nullptr);
        j["scenario"] = parse_or_null(r.scenario_json);
    }
    return j;
}

json study_view(Store& store, const StudyRow& s, std::string* table_text) {
    const std::vector<RunRow> rows = store.study_runs(s.id);
    json runs = json::array();
    json run_ids = json::array();
    for (const RunRow& r : rows) {
        run_ids.push_back(r.id);
        runs.push_back({{"id", r.id}, {"board", r.board_name}, {"bed_index", r.bed_index + 1},
                        {"status", to_string(r.status)}, {"progress", r.progress},
                        {"href", "/v1/runs/" + std::to_string(r.id)}});
    }
    const StatusCounts counts = count_runs(rows);
    const long succeeded = counts.succeeded, active = counts.queued + counts.running;
    const std::string status(study_status(counts));
    // The table over the succeeded runs, in board-major order.
    json table = nullptr, comparisons = nullptr, sweep = nullptr;
    if (succeeded > 0) {
        const auto decoded = schema::decode_study(json::parse(s.scenario_json));
        std::vector<solver::RunRecord> records;
        for (const RunRow& r : rows)
            if (r.status == RunStatus::succeeded)
                if (auto rec = store.read_record(r.id, /*with_samples=*/false)) records.push_back(*rec);
        if (decoded.ok()) {
            const auto stats = solver::study_table(*decoded.value, records);
            table = schema::encode_table(stats);
            const auto compared = solver::compare_boards(*decoded.value, records);
            comparisons = schema::encode_comparisons(compared);
            sweep = schema::encode_sweep(*decoded.value, solver::sweep_responses(*decoded.value, records));
            if (table_text) *table_text = schema::format_table(stats) + "\n" + schema::format_comparisons(compared);
        }
    }
    const std::string self = "/v1/studies/" + std::to_string(s.id);
    return {
        {"id", s.id},
        {"name", s.name},
        {"status", status},
        {"bed_count", s.bed_count},
        {"created_at", format_rfc3339(s.created_at)},
        {"run_ids", run_ids},
        {"runs", runs},
        {"complete", active == 0},
        {"succeeded", succeeded},
        {"table", table},
        {"comparisons", comparisons},
        {"sweep", sweep},
        {"scenario", parse_or_null(s.scenario_json)},
        {"links", {{"self", self}, {"runs", "/v1/runs?study_id=" + std::to_string(s.id)}}},
    };
}

}  // namespace snowdem::service
