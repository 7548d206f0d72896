// /v1/studies: several boards on one shared bed, and the side-by-side table;
// the list of studies (sorted by a field or a metric), a study's cancel and delete.
#include "service/api/handler_support.h"
#include "service/api/json_views.h"
#include "service/api/page_token.h"
#include "service/api/problem.h"
#include "service/api/routes.h"
#include "service/api/study_events.h"
#include "service/common/clock.h"
#include "service/store/study_metric.h"

#include "render/charts.h"
#include "schema/scenario_codec.h"
#include "solver/study.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

namespace snowdem::service {

namespace {

ApiResponse get_study(ServiceContext& ctx, const ApiRequest& req) {
    const auto id = parse_id(req.path_params.at(0));
    if (!id) return not_found("study '" + req.path_params.at(0) + "'");
    const auto format = negotiate(req, Format::text);
    if (!format) return not_acceptable("application/json or text/plain (the table)");
    auto store = ctx.stores->acquire();
    const auto study = store->get_study(*id);
    if (!study) return not_found("study " + std::to_string(*id));
    std::string table_text;
    const nlohmann::json view = study_view(*store, *study, &table_text);
    if (*format == Format::text) {
        ApiResponse r;
        r.content_type = "text/plain; charset=utf-8";
        r.body = "study " + std::to_string(*id) + " '" + study->name + "': " + view["status"].get<std::string>() +
                 " (" + std::to_string(view["succeeded"].get<int>()) + " of " +
                 std::to_string(view["runs"].size()) + " runs succeeded)\n";
        for (const auto& run : view["runs"]) {
            char line[200];
            std::snprintf(line, sizeof line, "  run %lld  %-16s bed %d  %-9s %3.0f%%\n",
                          static_cast<long long>(run["id"].get<std::int64_t>()),
                          run["board"].get<std::string>().c_str(), run["bed_index"].get<int>(),
                          run["status"].get<std::string>().c_str(), 100.0 * run["progress"].get<double>());
            r.body += line;
        }
        if (!table_text.empty()) r.body += "\n" + table_text;
        return r;
    }
    return json_response(200, view);
}

// A chart of the study's succeeded runs, drawn by gnuplot on request.
ApiResponse get_chart(ServiceContext& ctx, const ApiRequest& req) {
    const auto id = parse_id(req.path_params.at(0));
    if (!id) return not_found("study '" + req.path_params.at(0) + "'");
    const std::string& name = req.path_params.at(1);
    if (name != "trajectory" && name != "lateral_force" && name != "attack_angle" && name != "pressure_profile" &&
        name != "metrics" && name != "sweep")
        return not_found("chart '" + name +
                         "' (trajectory, lateral_force, attack_angle, pressure_profile, metrics or sweep)");
    std::vector<solver::RunRecord> records;
    std::string scenario_json;
    {
        auto store = ctx.stores->acquire();
        const auto study = store->get_study(*id);
        if (!study) return not_found("study " + std::to_string(*id));
        scenario_json = study->scenario_json;
        for (const RunRow& r : store->study_runs(*id))
            if (auto rec = store->read_record(r.id, /*with_samples=*/true)) records.push_back(std::move(*rec));
    }
    if (records.empty()) return problem(409, "not-ready", "No run of the study has succeeded yet", "charts need results");
    if (name == "pressure_profile" &&
        std::none_of(records.begin(), records.end(), [](const solver::RunRecord& r) { return r.pressure.samples > 0; }))
        return problem(409, "not-ready", "No succeeded run has a pressure profile",
                       "no sample of the runs reached run.steering_end_s");
    const auto dir = std::filesystem::temp_directory_path() /
                     ("snowdem-chart-" + std::to_string(::getpid()) + "-" +
                      std::to_string(std::hash<std::thread::id>{}(std::this_thread::get_id())));
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
    ApiResponse r;
    try {
        if (name == "metrics" || name == "sweep") {
            const auto decoded = schema::decode_study(nlohmann::json::parse(scenario_json));
            if (!decoded.ok()) throw std::runtime_error("the stored study does not decode");
            if (name == "metrics")
                render::write_metrics_chart(solver::study_table(*decoded.value, records), dir);
            else
                render::write_sweep_chart(solver::sweep_responses(*decoded.value, records), decoded.value->sweep, dir);
        } else {
            render::write_study_charts(records, dir);
        }
        std::ifstream in(dir / (name + ".png"), std::ios::binary);
        std::ostringstream bytes;
        bytes << in.rdbuf();
        r.content_type = "image/png";
        r.body = bytes.str();
    } catch (const std::exception& e) {
        r = problem(503, "charts-unavailable", "Charts cannot be drawn here", e.what());
    }
    std::filesystem::remove_all(dir, ec);
    return r;
}

nlohmann::json study_list_item(const StudyListItem& s, const std::optional<std::string>& metric) {
    const std::string self = "/v1/studies/" + std::to_string(s.id);
    nlohmann::json item = {
        {"id", s.id},
        {"name", s.name},
        {"status", s.status},
        {"bed_count", s.bed_count},
        {"created_at", format_rfc3339(s.created_at)},
        {"runs", {{"total", s.runs.total()}, {"queued", s.runs.queued}, {"running", s.runs.running},
                  {"succeeded", s.runs.succeeded}, {"failed", s.runs.failed}, {"cancelled", s.runs.cancelled}}},
        {"links", {{"self", self}, {"runs", "/v1/runs?study_id=" + std::to_string(s.id)}}},
    };
    if (metric) item["metric"] = {{"name", *metric}, {"mean", s.metric ? nlohmann::json(*s.metric) : nlohmann::json(nullptr)}};
    return item;
}

/// The sort parameter: a field of the list, or a metric of the table ('-' for descending).
bool parse_sort(const std::string& text, StudyQuery& q) {
    if (const auto sort = parse_study_sort(text)) {
        q.sort = *sort;
        return true;
    }
    const bool descending = !text.empty() && text[0] == '-';
    const std::string key = descending ? text.substr(1) : text;
    if (!find_study_metric(key)) return false;
    q.sort = descending ? StudySort::metric_desc : StudySort::metric;
    q.metric = key;
    return true;
}

std::string sort_choices() {
    std::string out = "created_at, -created_at, name, -name, status, -status";
    for (const StudyMetric& m : kStudyMetrics) out += ", " + std::string(m.key) + ", -" + std::string(m.key);
    return out;
}

ApiResponse list_studies(ServiceContext& ctx, const ApiRequest& req) {
    if (auto r = reject_unknown_query(req, {"status", "name", "sort", "page_size", "page_token"})) return *r;
    StudyQuery q;
    if (auto s = req.query_param("status"); s && !s->empty()) {
        if (!parse_run_status(*s))
            return bad_parameter("status", "'" + *s + "' is not one of queued, running, succeeded, failed, cancelled");
        q.status = *s;
    }
    if (auto s = req.query_param("name"); s && !s->empty()) q.name_contains = *s;
    std::string sort_text = "-created_at";
    if (auto s = req.query_param("sort"); s && !s->empty()) sort_text = *s;
    if (!parse_sort(sort_text, q)) return bad_parameter("sort", "'" + sort_text + "' is not one of " + sort_choices());
    const auto size = page_size(ctx, req);
    if (const auto* r = std::get_if<ApiResponse>(&size)) return *r;
    q.limit = std::get<int>(size);
    // the token holds the position in this order; a study added or deleted meanwhile shifts it
    const std::string filter = nlohmann::json::array({q.status.value_or(""), q.name_contains.value_or(""), sort_text}).dump();
    if (auto s = req.query_param("page_token"); s && !s->empty()) {
        const auto pos = decode_page_token(*s);
        if (!pos) return bad_parameter("page_token", "not a page token of this service");
        if (pos->filter != filter)
            return bad_parameter("page_token", "the token was made for other filters; repeat the same status, name and sort");
        q.offset = pos->after_id;
    }
    const StudyPage page = ctx.stores->acquire()->list_studies(q);
    nlohmann::json studies = nlohmann::json::array();
    for (const StudyListItem& s : page.studies) studies.push_back(study_list_item(s, q.metric));
    nlohmann::json body = {{"studies", studies}, {"next_page_token", nullptr}};
    if (page.next_offset) body["next_page_token"] = encode_page_token({*page.next_offset, filter});
    return json_response(200, body);
}

ApiResponse cancel_study(ServiceContext& ctx, const ApiRequest& req) {
    const auto id = parse_id(req.path_params.at(0));
    if (!id) return not_found("study '" + req.path_params.at(0) + "'");
    auto store = ctx.stores->acquire();
    const auto running = store->cancel_study(*id);
    if (!running) return not_found("study " + std::to_string(*id));
    const auto study = store->get_study(*id);
    if (!study) return not_found("study " + std::to_string(*id));
    // 200 when every run has ended; 202 while running ones stop at their worker's next check.
    return json_response(*running > 0 ? 202 : 200, study_view(*store, *study, nullptr));
}

ApiResponse delete_study(ServiceContext& ctx, const ApiRequest& req) {
    const auto id = parse_id(req.path_params.at(0));
    if (!id) return not_found("study '" + req.path_params.at(0) + "'");
    if (!ctx.stores->acquire()->delete_study(*id)) return not_found("study " + std::to_string(*id));
    ApiResponse r;
    r.status = 204;
    r.content_type.clear();
    return r;
}

}  // namespace

std::vector<Route> study_routes(ServiceContext& ctx) {
    ServiceContext* c = &ctx;
    return {
        {"POST", "/v1/studies", true, [c](const ApiRequest& r) { return submit(*c, r, true); }},
        {"GET", "/v1/studies", false, [c](const ApiRequest& r) { return list_studies(*c, r); }},
        {"GET", "/v1/studies/{id}", false, [c](const ApiRequest& r) { return get_study(*c, r); }},
        {"DELETE", "/v1/studies/{id}", true, [c](const ApiRequest& r) { return delete_study(*c, r); }},
        {"POST", "/v1/studies/{id}:cancel", true, [c](const ApiRequest& r) { return cancel_study(*c, r); }},
        {"GET", "/v1/studies/{id}/charts/{name}.png", false, [c](const ApiRequest& r) { return get_chart(*c, r); }},
        {"GET", "/v1/studies/{id}/events", false, [c](const ApiRequest& r) { return study_events(*c, r); }},
    };
}

}  // namespace snowdem::service
