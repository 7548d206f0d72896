#pragma once
// The HTTP transport: cpp-httplib serving the routes. The only place that
// includes httplib.h (its <resolv.h> `_res` macro breaks Eigen included after it).
#include "service/api/api_types.h"
#include "service/api/metrics.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace snowdem::service {

struct HttpOptions {
    std::string host = "127.0.0.1";
    int port = 8080;                       ///< 0 = any free port
    std::optional<std::string> token;      ///< writes need "Authorization: Bearer <token>"
    std::size_t max_body_bytes = 1 << 20;  ///< above: 413
    int threads = 64;
    int retry_after_s = 30;                ///< Retry-After of a 503
};

class HttpServer {
public:
    HttpServer(std::vector<Route> routes, HttpOptions options, std::shared_ptr<Metrics> metrics);
    ~HttpServer();
    HttpServer(const HttpServer&) = delete;
    HttpServer& operator=(const HttpServer&) = delete;

    /// Binds the socket; returns the port (the chosen one when options.port is 0). Throws on failure.
    int bind();
    /// Serves until stop(); returns false if it could not listen.
    bool listen();
    void stop();
    bool is_running() const;

    /// Answers one request through the routes as the server would (auth, errors, metrics).
    ApiResponse dispatch(ApiRequest req) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace snowdem::service
