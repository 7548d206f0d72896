#include "service/api/http_server.h"

#include "service/api/auth.h"
#include "service/api/problem.h"
#include "service/common/log.h"
#include "service/store/sqlite.h"
#include "service/store/store.h"

#include <httplib.h>

#include <atomic>
#include <chrono>

namespace snowdem::service {

struct HttpServer::Impl {
    std::vector<Route> routes;
    HttpOptions options;
    std::shared_ptr<Metrics> metrics;
    httplib::Server server;
    std::atomic<bool> stopping{false};  ///< streamed bodies end when set

    ApiResponse route(ApiRequest& req, std::string* matched) const;
    ApiResponse dispatch(ApiRequest req) const;
    void serve(const httplib::Request& in, httplib::Response& out) const;
};

HttpServer::HttpServer(std::vector<Route> routes, HttpOptions options, std::shared_ptr<Metrics> metrics)
    : impl_(std::make_unique<Impl>()) {
    impl_->routes = std::move(routes);
    impl_->options = std::move(options);
    impl_->metrics = std::move(metrics);
    auto& svr = impl_->server;
    const int threads = impl_->options.threads;
    svr.new_task_queue = [threads] { return new httplib::ThreadPool(static_cast<std::size_t>(threads)); };
    svr.set_payload_max_length(impl_->options.max_body_bytes);
    // Without TCP_NODELAY small responses wait for the peer's delayed ACK (~40 ms each).
    svr.set_tcp_nodelay(true);
    svr.set_keep_alive_max_count(100);
    svr.set_keep_alive_timeout(5);
    svr.set_read_timeout(10, 0);
    svr.set_write_timeout(10, 0);
    const Impl* impl = impl_.get();
    auto handler = [impl](const httplib::Request& in, httplib::Response& out) { impl->serve(in, out); };
    // A POST without a body (curl -X POST .../runs/1:cancel) has no Content-Length;
    // httplib would refuse it as unreadable, so it is answered before the body is read.
    svr.set_pre_routing_handler([impl](const httplib::Request& in, httplib::Response& out) {
        const bool bodiless = !in.has_header("Content-Length") && !in.has_header("Transfer-Encoding");
        if (!bodiless || in.method == "GET" || in.method == "HEAD") return httplib::Server::HandlerResponse::Unhandled;
        impl->serve(in, out);
        return httplib::Server::HandlerResponse::Handled;
    });
    svr.Get(".*", handler);
    svr.Post(".*", handler);
    svr.Put(".*", handler);
    svr.Patch(".*", handler);
    svr.Delete(".*", handler);
    svr.Options(".*", handler);
    // Errors httplib answers itself (413 body too large, 400 bad request line): problem+json too.
    svr.set_error_handler(httplib::Server::HandlerWithResponse([](const httplib::Request&, httplib::Response& res) {
        if (!res.body.empty()) return httplib::Server::HandlerResponse::Unhandled;
        std::string detail = res.status == 413 ? "the request body is above the limit of 1 MiB"
                                               : "the request could not be read";
        const ApiResponse p = problem(res.status, res.status == 413 ? "body-too-large" : "bad-request",
                                      status_title(res.status), detail);
        res.set_content(p.body, p.content_type.c_str());
        return httplib::Server::HandlerResponse::Handled;
    }));
}

HttpServer::~HttpServer() { stop(); }

int HttpServer::bind() {
    auto& o = impl_->options;
    if (o.port == 0) {
        const int port = impl_->server.bind_to_any_port(o.host);
        if (port <= 0) throw std::runtime_error("cannot bind " + o.host + " to any port");
        o.port = port;
    } else if (!impl_->server.bind_to_port(o.host, o.port)) {
        throw std::runtime_error("cannot bind " + o.host + ":" + std::to_string(o.port) +
                                 " (in use, or not an address of this host)");
    }
    return o.port;
}

bool HttpServer::listen() { return impl_->server.listen_after_bind(); }
void HttpServer::stop() {
    impl_->stopping = true;
    if (impl_->server.is_running()) impl_->server.stop();
}
bool HttpServer::is_running() const { return impl_->server.is_running(); }

ApiResponse HttpServer::Impl::route(ApiRequest& req, std::string* matched) const {
    std::string allowed;
    for (const Route& r : routes) {
        std::vector<std::string> params;
        if (!match_route(r.path_template, req.path, &params)) continue;
        if (r.method != req.method) {
            allowed += (allowed.empty() ? "" : ", ") + r.method;
            continue;
        }
        *matched = r.path_template;
        req.path_params = std::move(params);
        if (r.write && options.token && !bearer_matches(req.header("authorization"), *options.token)) {
            ApiResponse res = problem(401, "unauthorized", "Unauthorized",
                                      "this server needs 'Authorization: Bearer <token>' for writes");
            res.headers.emplace_back("WWW-Authenticate", "Bearer");
            return res;
        }
        return r.handler(req);
    }
    if (!allowed.empty()) {
        ApiResponse res = problem(405, "method-not-allowed", "Method Not Allowed",
                                  req.method + " is not allowed on " + req.path + "; allowed: " + allowed);
        res.headers.emplace_back("Allow", allowed);
        return res;
    }
    return problem(404, "no-route", "Not Found", "no route " + req.path + "; see /openapi.json");
}

ApiResponse HttpServer::dispatch(ApiRequest req) const { return impl_->dispatch(std::move(req)); }

ApiResponse HttpServer::Impl::dispatch(ApiRequest req) const {
    const auto start = std::chrono::steady_clock::now();
    std::string matched = "(none)";
    ApiResponse res;
    try {
        res = route(req, &matched);
    } catch (const SqliteError& e) {
        if ((e.code & 0xff) == SQLITE_READONLY) {
            res = problem(503, "store-read-only", "Service Unavailable",
                          std::string("the store is read-only now (its file or file system cannot be written): "
                                      "reads are served, writes are refused until it can be written; retry later (") +
                              e.what() + ")");
            res.headers.emplace_back("Retry-After", std::to_string(options.retry_after_s));
        } else if (e.unavailable()) {
            res = problem(503, "store-unavailable", "Service Unavailable",
                          std::string("the store cannot answer now; retry later (") + e.what() + ")");
            res.headers.emplace_back("Retry-After", std::to_string(options.retry_after_s));
        } else {
            res = problem(500, "store-error", "Internal Server Error", e.what());
        }
        log_line("http", req.method + " " + req.path + ": " + e.what());
    } catch (const StoreUnavailable& e) {
        res = problem(503, "store-unavailable", "Service Unavailable",
                      std::string("the store cannot answer now; retry later (") + e.what() + ")");
        res.headers.emplace_back("Retry-After", std::to_string(options.retry_after_s));
        log_line("http", req.method + " " + req.path + ": " + e.what());
    } catch (const std::exception& e) {
        res = problem(500, "internal", "Internal Server Error", e.what());
        log_line("http", req.method + " " + req.path + ": " + e.what());
    } catch (...) {
        res = problem(500, "internal", "Internal Server Error", "unknown error");
        log_line("http", req.method + " " + req.path + ": unknown error");
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    metrics->count_request(req.method, matched, res.status, seconds);
    return res;
}

void HttpServer::Impl::serve(const httplib::Request& in, httplib::Response& out) const {
    ApiRequest req;
    req.method = in.method;
    req.path = in.path;
    for (const auto& [name, value] : in.headers) {
        std::string lower = name;
        for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        req.headers.emplace(std::move(lower), value);
    }
    for (const auto& [name, value] : in.params) req.query.emplace(name, value);
    req.body = in.body;
    const ApiResponse res = dispatch(std::move(req));
    out.status = res.status;
    for (const auto& [name, value] : res.headers) out.set_header(name, value);
    if (res.stream) {
        // httplib calls the provider on this connection's thread; it writes until the producer returns
        out.set_chunked_content_provider(res.content_type, [stream = res.stream, this](std::size_t, httplib::DataSink& sink) {
            stream([&sink](const std::string& chunk) { return sink.is_writable() && sink.write(chunk.data(), chunk.size()); },
                   [this] { return stopping.load(); });
            sink.done();
            return true;
        });
        return;
    }
    out.set_content(res.body, res.content_type.c_str());
}

}  // namespace snowdem::service
