// /v1/studies: several boards on one shared bed, and the side-by-side table.
#include "service/api/handler_support.h"
#include "service/api/json_views.h"
#include "service/api/problem.h"
#include "service/api/routes.h"
#include "service/api/study_events.h"
#include "service/store/run_result_rows.h"

#include "render/charts.h"
#include "schema/scenario_codec.h"
#include "solver/study.h"

#include <unistd.h>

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
    if (name != "trajectory" && name != "lateral_force" && name != "attack_angle" && name != "metrics")
        return not_found("chart '" + name + "' (trajectory, lateral_force, attack_angle or metrics)");
    std::vector<solver::RunRecord> records;
    std::string scenario_json;
    {
        auto store = ctx.stores->acquire();
        const auto study = store->get_study(*id);
        if (!study) return not_found("study " + std::to_string(*id));
        scenario_json = study->scenario_json;
        for (const RunRow& r : store->study_runs(*id))
            if (auto rec = read_record(store->db(), r.id, /*with_samples=*/true)) records.push_back(std::move(*rec));
    }
    if (records.empty()) return problem(409, "not-ready", "No run of the study has succeeded yet", "charts need results");
    const auto dir = std::filesystem::temp_directory_path() /
                     ("snowdem-chart-" + std::to_string(::getpid()) + "-" +
                      std::to_string(std::hash<std::thread::id>{}(std::this_thread::get_id())));
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
    ApiResponse r;
    try {
        if (name == "metrics") {
            const auto decoded = schema::decode_study(nlohmann::json::parse(scenario_json));
            if (!decoded.ok()) throw std::runtime_error("the stored study does not decode");
            render::write_metrics_chart(solver::study_table(*decoded.value, records), dir);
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

}  // namespace

std::vector<Route> study_routes(ServiceContext& ctx) {
    ServiceContext* c = &ctx;
    return {
        {"POST", "/v1/studies", true, [c](const ApiRequest& r) { return submit(*c, r, true); }},
        {"GET", "/v1/studies/{id}", false, [c](const ApiRequest& r) { return get_study(*c, r); }},
        {"GET", "/v1/studies/{id}/charts/{name}.png", false, [c](const ApiRequest& r) { return get_chart(*c, r); }},
        {"GET", "/v1/studies/{id}/events", false, [c](const ApiRequest& r) { return study_events(*c, r); }},
    };
}

}  // namespace snowdem::service
