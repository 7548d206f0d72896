// /v1/studies: several boards on one shared bed, and the side-by-side table.
#include "api_common.h"
#include "api_views.h"
#include "problem.h"
#include "routes.h"

#include <cstdio>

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

}  // namespace

std::vector<Route> study_routes(ServiceContext& ctx) {
    ServiceContext* c = &ctx;
    return {
        {"POST", "/v1/studies", true, [c](const ApiRequest& r) { return submit(*c, r, true); }},
        {"GET", "/v1/studies/{id}", false, [c](const ApiRequest& r) { return get_study(*c, r); }},
    };
}

}  // namespace snowdem::service
