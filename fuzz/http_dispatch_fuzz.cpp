// libFuzzer: HTTP requests through the service's own dispatch (routes, auth,
// Accept negotiation, query parameters, page tokens, body validation, the
// store) without sockets, on a SQLite file in a temp dir that holds one
// queued run (id 1) from the start. Also the page-token codec alone.
//
// Input layout (text, one field a line):
//   METHOD\nPATH[?QUERY]\n(Header: value\n)*\nBODY
// Properties: no crash or sanitizer report; every answer has a status from 200
// to 599 and never 500 (an unexpected exception); every 4xx/5xx is
// application/problem+json whose JSON names the same status; a token decoded
// from any text encodes back to a token that decodes to the same position.
#include "service/api/http_server.h"
#include "service/api/page_token.h"
#include "service/api/routes.h"
#include "service/api/service_context.h"
#include "service/store/store_pool.h"

#include <nlohmann/json.hpp>

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

namespace {

using snowdem::service::ApiRequest;
using snowdem::service::ApiResponse;

struct Harness {
    std::string dir;
    snowdem::service::ServiceContext ctx;
    std::unique_ptr<snowdem::service::HttpServer> server;
    Harness() {
        std::string tmpl = (std::filesystem::temp_directory_path() / "snowdem-fuzz-XXXXXX").string();
        if (!mkdtemp(tmpl.data())) std::abort();
        dir = tmpl;
        const std::string db = dir + "/fuzz.db";
        ctx.stores = std::make_shared<snowdem::service::StorePool>(db);
        ctx.limits.max_queued = 50;  // the store stays small however many POSTs succeed
        snowdem::service::HttpOptions http;
        http.port = 0;
        http.token = "fuzz-token";
        server = std::make_unique<snowdem::service::HttpServer>(snowdem::service::all_routes(ctx), http, ctx.metrics);
        ApiRequest seed;
        seed.method = "POST";
        seed.path = "/v1/runs";
        seed.headers = {{"content-type", "application/json"}, {"authorization", "Bearer fuzz-token"}};
        seed.body = R"({"board": {"name": "seed", "sidecut_radius_m": 10}, "scenario": {"run": {"duration_s": 0.1}}})";
        if (server->dispatch(seed).status != 202) std::abort();
    }
    ~Harness() {
        server.reset();
        ctx.stores.reset();
        std::error_code ec;
        std::filesystem::remove_all(dir, ec);
    }
};

Harness& harness() {
    static Harness h;
    return h;
}

std::string next_line(const std::string& s, std::size_t* pos) {
    const std::size_t end = s.find('\n', *pos);
    std::string line = s.substr(*pos, end == std::string::npos ? std::string::npos : end - *pos);
    *pos = end == std::string::npos ? s.size() : end + 1;
    return line;
}

ApiRequest parse_input(const std::string& s) {
    ApiRequest req;
    std::size_t pos = 0;
    req.method = next_line(s, &pos);
    std::string target = next_line(s, &pos);
    const std::size_t q = target.find('?');
    req.path = target.substr(0, q);
    if (q != std::string::npos) {
        std::string query = target.substr(q + 1);
        std::size_t p = 0;
        while (p <= query.size()) {
            std::size_t amp = query.find('&', p);
            if (amp == std::string::npos) amp = query.size();
            const std::string item = query.substr(p, amp - p);
            const std::size_t eq = item.find('=');
            req.query.emplace(item.substr(0, eq), eq == std::string::npos ? "" : item.substr(eq + 1));
            p = amp + 1;
        }
    }
    while (pos < s.size()) {
        const std::string line = next_line(s, &pos);
        if (line.empty()) break;
        const std::size_t colon = line.find(':');
        std::string name = line.substr(0, colon);
        for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        std::string value = colon == std::string::npos ? "" : line.substr(colon + 1);
        value.erase(0, value.find_first_not_of(' '));
        req.headers.emplace(std::move(name), std::move(value));
    }
    req.body = s.substr(std::min(pos, s.size()));
    return req;
}

[[noreturn]] void fail(const std::string& what, const ApiRequest& req, const ApiResponse& res) {
    std::fprintf(stderr, "fuzz property broken: %s\n%s %s -> %d %s\n%s\n", what.c_str(), req.method.c_str(),
                 req.path.c_str(), res.status, res.content_type.c_str(), res.body.substr(0, 2000).c_str());
    std::abort();
}

void check_page_token(const std::string& text) {
    const auto pos = snowdem::service::decode_page_token(text);
    if (!pos) return;
    const auto again = snowdem::service::decode_page_token(snowdem::service::encode_page_token(*pos));
    if (!again || again->after_id != pos->after_id || again->filter != pos->filter) {
        std::fprintf(stderr, "fuzz property broken: page token does not round-trip\n");
        std::abort();
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string input(reinterpret_cast<const char*>(data), size);
    const ApiRequest req = parse_input(input);
    check_page_token(req.body);
    const ApiResponse res = harness().server->dispatch(req);
    if (res.status < 200 || res.status > 599) fail("status out of range", req, res);
    if (res.status == 500) fail("500: an unexpected exception in a handler", req, res);
    if (res.status >= 400) {
        if (res.content_type != "application/problem+json") fail("error not problem+json", req, res);
        const auto body = nlohmann::json::parse(res.body, nullptr, false);
        if (body.is_discarded() || body.value("status", 0) != res.status) fail("problem body broken", req, res);
    }
    return 0;
}
