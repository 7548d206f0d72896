// The designers' page: index.html at /, its scripts, styles and the scenario
// schema under /web/, all from the files embedded at build time.
#include "service/api/handler_support.h"
#include "service/api/routes.h"
#include "service/web/web_files.h"

namespace snowdem::service {

namespace {

// Only this origin's scripts, styles and images; nothing from the network.
constexpr const char* kContentSecurityPolicy =
    "default-src 'self'; img-src 'self' blob: data:; media-src 'self' blob:; style-src 'self'; "
    "script-src 'self'; connect-src 'self'; frame-ancestors 'none'; base-uri 'none'";

ApiResponse web_file(const std::string& name) {
    for (const WebFile& f : embedded_web_files()) {
        if (f.name != name) continue;
        ApiResponse r;
        r.content_type = std::string(f.content_type);
        r.body = std::string(f.body);
        r.headers = {{"Content-Security-Policy", kContentSecurityPolicy},
                     {"X-Content-Type-Options", "nosniff"},
                     {"Cache-Control", "no-cache"}};
        return r;
    }
    return not_found("web file '" + name + "'");
}

}  // namespace

std::vector<Route> web_routes() {
    return {
        {"GET", "/", false, [](const ApiRequest&) { return web_file("index.html"); }},
        {"GET", "/web/{file}", false, [](const ApiRequest& r) { return web_file(r.path_params.at(0)); }},
    };
}

}  // namespace snowdem::service
