#pragma once
// The HTTP API as plain data, apart from the HTTP library: a handler turns an
// ApiRequest into an ApiResponse. http_server.cpp adapts cpp-httplib to it,
// and tests or fuzzers may call handlers directly.
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace snowdem::service {

struct ApiRequest {
    std::string method;                          ///< "GET", "POST"
    std::string path;                            ///< without the query
    std::vector<std::string> path_params;        ///< the route's {placeholders}, in order
    std::map<std::string, std::string> headers;  ///< names lower-case
    std::multimap<std::string, std::string> query;
    std::string body;

    std::optional<std::string> header(const std::string& lower_name) const;
    /// The single value of a query parameter (the first when repeated).
    std::optional<std::string> query_param(const std::string& name) const;
};

/// Sends one chunk of a streamed body; answers false once the client is gone.
using BodyWriter = std::function<bool(const std::string& chunk)>;
/// Writes a streamed body (server-sent events) until it has no more to say, the
/// writer fails, or `stopping` answers true (the server shuts down).
using BodyProducer = std::function<void(const BodyWriter& write, const std::function<bool()>& stopping)>;

struct ApiResponse {
    int status = 200;
    std::string content_type = "application/json";
    std::string body;
    std::vector<std::pair<std::string, std::string>> headers;
    BodyProducer stream;  ///< set: the body is streamed by it, chunked, and `body` is unused
};

using ApiHandler = std::function<ApiResponse(const ApiRequest&)>;

/// One route: OpenAPI path template ("/v1/runs/{id}:cancel") and its handler.
struct Route {
    std::string method;
    std::string path_template;
    bool write = false;  ///< needs the bearer token when one is configured
    ApiHandler handler;
};

/// Matches `path` against a template such as "/v1/runs/{id}:cancel" or
/// "/v1/runs/{id}/frames/{n}.png": literal text must match exactly, and each
/// {placeholder} matches one or more characters of one segment (no '/'), up to
/// the literal text that follows it in the template. The captured values are
/// appended to `params`. Linear in the path length (no regex backtracking).
bool match_route(const std::string& path_template, const std::string& path, std::vector<std::string>* params);

}  // namespace snowdem::service
