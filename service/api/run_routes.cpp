// /v1/runs: submit one board, list, read, cancel, results and frames.
#include "service/api/handler_support.h"
#include "service/api/json_views.h"
#include "service/api/page_token.h"
#include "service/api/problem.h"
#include "service/api/routes.h"
#include "schema/results_codec.h"

#include <variant>

namespace snowdem::service {

using nlohmann::json;

namespace {

std::string run_name(const ApiRequest& req) { return "run '" + req.path_params.at(0) + "'"; }

ApiResponse list_runs(ServiceContext& ctx, const ApiRequest& req) {
    if (auto r = reject_unknown_query(req, {"status", "study_id", "page_size", "page_token"})) return *r;
    RunQuery q;
    if (auto s = req.query_param("status"); s && !s->empty()) {
        q.status = parse_run_status(*s);
        if (!q.status)
            return bad_parameter("status", "'" + *s + "' is not one of queued, running, succeeded, failed, cancelled");
    }
    if (auto s = req.query_param("study_id"); s && !s->empty()) {
        q.study_id = parse_id(*s);
        if (!q.study_id) return bad_parameter("study_id", "'" + *s + "' is not a study id (a positive integer)");
    }
    const auto size = page_size(ctx, req);
    if (const auto* r = std::get_if<ApiResponse>(&size)) return *r;
    q.limit = std::get<int>(size);
    const std::string filter = std::string(q.status ? to_string(*q.status) : "") + "/" +
                               (q.study_id ? std::to_string(*q.study_id) : "");
    if (auto s = req.query_param("page_token"); s && !s->empty()) {
        const auto pos = decode_page_token(*s);
        if (!pos) return bad_parameter("page_token", "not a page token of this service");
        if (pos->filter != filter)
            return bad_parameter("page_token", "the token was made for other filters; repeat the same status and study_id");
        q.after_id = pos->after_id;
    }
    auto store = ctx.stores->acquire();
    const RunPage page = store->list_runs(q);
    json runs = json::array();
    for (const RunRow& r : page.runs) runs.push_back(run_view(*store, r, false));
    json body = {{"runs", runs}, {"next_page_token", nullptr}};
    if (page.next_after_id) body["next_page_token"] = encode_page_token({*page.next_after_id, filter});
    return json_response(200, body);
}

ApiResponse get_run(ServiceContext& ctx, const ApiRequest& req) {
    const auto id = parse_id(req.path_params.at(0));
    if (!id) return not_found(run_name(req));
    auto store = ctx.stores->acquire();
    const auto row = store->get_run(*id);
    if (!row) return not_found(run_name(req));
    return json_response(200, run_view(*store, *row, true));
}

ApiResponse cancel_run(ServiceContext& ctx, const ApiRequest& req) {
    const auto id = parse_id(req.path_params.at(0));
    if (!id) return not_found(run_name(req));
    auto store = ctx.stores->acquire();
    const auto before = store->get_run(*id);
    if (!before) return not_found(run_name(req));
    if (before->status == RunStatus::succeeded || before->status == RunStatus::failed)
        return problem(409, "run-finished", "Conflict",
                       "run " + std::to_string(*id) + " has already " + std::string(to_string(before->status)));
    const auto after = store->request_cancel(*id);
    if (!after) return not_found(run_name(req));
    // 200 when cancelled now; 202 when the worker will stop it at its next check.
    return json_response(after->status == RunStatus::cancelled ? 200 : 202, run_view(*store, *after, false));
}

ApiResponse delete_run(ServiceContext& ctx, const ApiRequest& req) {
    const auto id = parse_id(req.path_params.at(0));
    if (!id) return not_found(run_name(req));
    // a running run's worker finds its lease gone at its next renewal and stops
    if (!ctx.stores->acquire()->delete_run(*id)) return not_found(run_name(req));
    ApiResponse r;
    r.status = 204;
    r.content_type.clear();
    return r;
}

/// The run's record when it has succeeded; otherwise the response to give.
std::variant<solver::RunRecord, ApiResponse> finished_record(ServiceContext& ctx, const ApiRequest& req,
                                                             bool with_samples) {
    const auto id = parse_id(req.path_params.at(0));
    if (!id) return not_found(run_name(req));
    auto store = ctx.stores->acquire();
    const auto row = store->get_run(*id);
    if (!row) return not_found(run_name(req));
    if (row->status != RunStatus::succeeded)
        return problem(409, "run-not-succeeded", "Conflict",
                       "run " + std::to_string(*id) + " is " + std::string(to_string(row->status)) +
                           "; results exist once it has succeeded");
    auto rec = store->read_record(*id, with_samples);
    if (!rec) return problem(500, "missing-results", "Internal Server Error", "the run's results are missing");
    return std::move(*rec);
}

ApiResponse results(ServiceContext& ctx, const ApiRequest& req, bool timeseries) {
    const auto format = negotiate(req, Format::csv);
    if (!format) return not_acceptable("application/json or text/csv");
    auto rec = finished_record(ctx, req, timeseries);
    if (auto* r = std::get_if<ApiResponse>(&rec)) return *r;
    const auto& record = std::get<solver::RunRecord>(rec);
    if (*format == Format::csv) {
        ApiResponse r;
        r.content_type = "text/csv; charset=utf-8";
        r.body = timeseries ? schema::timeseries_csv(record) : schema::averages_csv(record);
        return r;
    }
    return json_response(200, timeseries ? schema::timeseries_json(record) : schema::averages_json(record),
                         /*compact=*/true);
}

// The contacts' normal force along the board's length over the summary's
// window as JSON, or the CLI's pressure_profile.csv with Accept: text/csv.
ApiResponse pressure_profile(ServiceContext& ctx, const ApiRequest& req) {
    const auto format = negotiate(req, Format::csv);
    if (!format) return not_acceptable("application/json or text/csv");
    auto rec = finished_record(ctx, req, /*with_samples=*/false);
    if (auto* r = std::get_if<ApiResponse>(&rec)) return *r;
    const auto& record = std::get<solver::RunRecord>(rec);
    if (*format == Format::csv) {
        ApiResponse r;
        r.content_type = "text/csv; charset=utf-8";
        r.body = schema::pressure_profile_csv(record);
        return r;
    }
    return json_response(200, schema::encode_pressure_profile(record.pressure));
}

ApiResponse list_frames_route(ServiceContext& ctx, const ApiRequest& req) {
    const auto id = parse_id(req.path_params.at(0));
    if (!id) return not_found(run_name(req));
    auto store = ctx.stores->acquire();
    const auto row = store->get_run(*id);
    if (!row) return not_found(run_name(req));
    json frames = json::array();
    for (const FrameInfo& f : store->list_frames(*id))
        frames.push_back({{"n", f.n}, {"t_s", f.t_s}, {"bytes", f.bytes},
                          {"href", "/v1/runs/" + std::to_string(*id) + "/frames/" + std::to_string(f.n) + ".png"}});
    return json_response(200, {{"run_id", *id}, {"status", to_string(row->status)}, {"frames", frames}});
}

ApiResponse get_frame(ServiceContext& ctx, const ApiRequest& req) {
    const auto id = parse_id(req.path_params.at(0));
    if (!id) return not_found(run_name(req));
    const std::string& n_text = req.path_params.at(1);
    // n counts from 0: "0" or a decimal without leading zeros
    const auto n = n_text == "0" ? std::optional<std::int64_t>(0) : parse_id(n_text);
    if (!n) return not_found("frame '" + n_text + "' of run " + std::to_string(*id));
    auto store = ctx.stores->acquire();
    auto png = store->read_frame(*id, *n);
    if (!png) return not_found("frame " + std::to_string(*n) + " of run " + std::to_string(*id));
    ApiResponse r;
    r.content_type = "image/png";
    r.body = std::move(*png);
    return r;
}

ApiResponse get_file(ServiceContext& ctx, const ApiRequest& req, const std::string& name) {
    const auto id = parse_id(req.path_params.at(0));
    if (!id) return not_found(run_name(req));
    auto store = ctx.stores->acquire();
    auto file = store->read_run_file(*id, name);
    if (!file) return not_found(name + " of run " + std::to_string(*id));
    ApiResponse r;
    r.content_type = file->content_type;
    r.body = std::move(file->data);
    return r;
}

}  // namespace

std::vector<Route> run_routes(ServiceContext& ctx) {
    ServiceContext* c = &ctx;
    return {
        {"POST", "/v1/runs", true, [c](const ApiRequest& r) { return submit(*c, r, false); }},
        {"GET", "/v1/runs", false, [c](const ApiRequest& r) { return list_runs(*c, r); }},
        {"GET", "/v1/runs/{id}", false, [c](const ApiRequest& r) { return get_run(*c, r); }},
        {"DELETE", "/v1/runs/{id}", true, [c](const ApiRequest& r) { return delete_run(*c, r); }},
        {"POST", "/v1/runs/{id}:cancel", true, [c](const ApiRequest& r) { return cancel_run(*c, r); }},
        {"GET", "/v1/runs/{id}/timeseries", false, [c](const ApiRequest& r) { return results(*c, r, true); }},
        {"GET", "/v1/runs/{id}/averages", false, [c](const ApiRequest& r) { return results(*c, r, false); }},
        {"GET", "/v1/runs/{id}/pressure_profile", false, [c](const ApiRequest& r) { return pressure_profile(*c, r); }},
        {"GET", "/v1/runs/{id}/frames", false, [c](const ApiRequest& r) { return list_frames_route(*c, r); }},
        {"GET", "/v1/runs/{id}/frames/{n}.png", false, [c](const ApiRequest& r) { return get_frame(*c, r); }},
        {"GET", "/v1/runs/{id}/board.stl", false, [c](const ApiRequest& r) { return get_file(*c, r, "board.stl"); }},
        {"GET", "/v1/runs/{id}/board_bent.stl", false,
         [c](const ApiRequest& r) { return get_file(*c, r, "board_bent.stl"); }},
        {"GET", "/v1/runs/{id}/animation", false,
         [c](const ApiRequest& r) { return get_file(*c, r, "animation.mp4"); }},
    };
}

}  // namespace snowdem::service
