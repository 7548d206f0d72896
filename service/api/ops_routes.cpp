// Operations: liveness, readiness, metrics, the OpenAPI document.
#include "service/api/handler_support.h"
#include "service/api/openapi.h"
#include "service/api/problem.h"
#include "service/api/routes.h"
#include "solver/version.h"

namespace snowdem::service {

using nlohmann::json;

namespace {

ApiResponse readyz(ServiceContext& ctx) {
    json checks = json::object();
    bool ready = true;
    try {
        ctx.stores->acquire()->ping();
        // read-only: reads are served, but no run can be accepted
        checks["store"] = ctx.stores->read_only() ? "read-only" : "ok";
        if (ctx.stores->read_only()) ready = false;
    } catch (const std::exception& e) {
        checks["store"] = std::string("unreachable: ") + e.what();
        ready = false;
    }
    const int total = ctx.workers_total(), alive = ctx.workers_alive();
    checks["workers"] = {{"configured", total}, {"alive", alive}};
    if (alive < total) ready = false;
    if (ready) return json_response(200, {{"status", "ready"}, {"checks", checks}});
    return problem(503, "not-ready", "Service Unavailable", "not ready: " + checks.dump());
}

}  // namespace

std::vector<Route> ops_routes(ServiceContext& ctx) {
    ServiceContext* c = &ctx;
    return {
        {"GET", "/healthz", false,
         [](const ApiRequest&) { return json_response(200, {{"status", "ok"}, {"version", kVersion}}); }},
        {"GET", "/readyz", false, [c](const ApiRequest&) { return readyz(*c); }},
        {"GET", "/metrics", false,
         [c](const ApiRequest&) {
             ApiResponse r;
             r.content_type = "text/plain; version=0.0.4; charset=utf-8";
             r.body = c->metrics->render(*c->stores->acquire(), {c->workers_total(), c->workers_alive()});
             return r;
         }},
        {"GET", "/openapi.json", false,
         [c](const ApiRequest&) { return json_response(200, openapi_document(c->auth_enabled)); }},
    };
}

std::vector<Route> all_routes(ServiceContext& ctx) {
    std::vector<Route> routes;
    for (auto part : {run_routes(ctx), study_routes(ctx), board_routes(ctx), ops_routes(ctx), web_routes()})
        for (Route& r : part) routes.push_back(std::move(r));
    return routes;
}

}  // namespace snowdem::service
