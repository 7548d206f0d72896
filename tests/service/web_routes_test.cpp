// The web page's routes: the embedded files are the sources, with their types
// and a policy that lets the page load nothing from elsewhere.
#include "service/api/routes.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace snowdem::service {
namespace {

ApiResponse get(const std::string& path) {
    for (const Route& r : web_routes()) {
        ApiRequest req;
        req.method = "GET";
        req.path = path;
        if (r.method == "GET" && match_route(r.path_template, path, &req.path_params)) return r.handler(req);
    }
    ADD_FAILURE() << "no web route for " << path;
    return {};
}

std::string source(const std::string& relative) {
    std::ifstream in(std::string(SNOWDEM_SOURCE_DIR) + "/" + relative, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string header(const ApiResponse& r, const std::string& name) {
    for (const auto& [n, v] : r.headers)
        if (n == name) return v;
    return "";
}

TEST(WebRoutes, RootIsTheEmbeddedIndexWithAPolicyOfThisOriginOnly) {
    const ApiResponse r = get("/");
    EXPECT_EQ(r.status, 200);
    EXPECT_EQ(r.content_type, "text/html; charset=utf-8");
    EXPECT_EQ(r.body, source("service/web/static/index.html"));
    const std::string csp = header(r, "Content-Security-Policy");
    EXPECT_NE(csp.find("default-src 'self'"), std::string::npos) << csp;
    EXPECT_NE(csp.find("script-src 'self'"), std::string::npos) << csp;
    EXPECT_EQ(csp.find("unsafe"), std::string::npos) << csp;
}

TEST(WebRoutes, ScriptsStylesAndTheSchemaComeWithTheirTypes) {
    const ApiResponse js = get("/web/app.js");
    EXPECT_EQ(js.status, 200);
    EXPECT_EQ(js.content_type, "text/javascript; charset=utf-8");
    EXPECT_EQ(js.body, source("service/web/static/app.js"));
    EXPECT_EQ(get("/web/app.css").content_type, "text/css; charset=utf-8");
    const ApiResponse schema = get("/web/scenario.schema.json");
    EXPECT_EQ(schema.status, 200);
    EXPECT_EQ(schema.body, source("schema/scenario.schema.json"));
}

TEST(WebRoutes, AnUnknownFileIs404) {
    EXPECT_EQ(get("/web/missing.js").status, 404);
    EXPECT_EQ(get("/web/..").status, 404);
}

}  // namespace
}  // namespace snowdem::service
