#include "service/app/service_app.h"

#include "service/api/auth.h"
#include "service/api/routes.h"
#include "service/common/log.h"

#include <unistd.h>

#include <chrono>
#include <stdexcept>

namespace snowdem::service {

void parse_listen(const std::string& text, std::string* host, int* port) {
    const auto colon = text.rfind(':');
    if (colon == std::string::npos) throw std::invalid_argument("--listen wants HOST:PORT, got '" + text + "'");
    std::string h = text.substr(0, colon);
    if (h.size() >= 2 && h.front() == '[' && h.back() == ']') h = h.substr(1, h.size() - 2);
    const std::string p = text.substr(colon + 1);
    int v = -1;
    try {
        std::size_t used = 0;
        v = std::stoi(p, &used);
        if (used != p.size()) v = -1;
    } catch (...) {
    }
    if (v < 0 || v > 65535) throw std::invalid_argument("--listen: '" + p + "' is not a port (0 to 65535)");
    *host = h.empty() ? "127.0.0.1" : h;
    *port = v;
}

ServiceApp::ServiceApp(ServeOptions options, JobRunner runner)
    : options_(std::move(options)), runner_(std::move(runner)) {
    if (!is_loopback_host(options_.host) && !options_.token)
        throw std::invalid_argument("refusing to listen on " + options_.host +
                                    " (not loopback) without a token: pass --token-file");
    ctx_.stores = std::make_shared<StorePool>(options_.db_path, options_.worker.busy_timeout_ms);
    ctx_.limits = options_.limits;
    ctx_.auth_enabled = options_.token.has_value();
    ctx_.on_enqueued = [this] {
        if (workers_) workers_->wake();
    };
    ctx_.workers_total = [this] { return workers_ ? workers_->size() : 0; };
    ctx_.workers_alive = [this] {
        // a loop turns at least every poll interval; a running job renews every renew interval
        const double within = 3.0 * std::max(options_.worker.poll_interval_s, options_.worker.renew_interval_s) + 5.0;
        return workers_ ? workers_->alive(within) : 0;
    };
    HttpOptions http;
    http.host = options_.host;
    http.port = options_.port;
    http.token = options_.token;
    http.max_body_bytes = options_.limits.max_body_bytes;
    http.threads = options_.http_threads;
    http.retry_after_s = options_.limits.retry_after_s;
    http_ = std::make_unique<HttpServer>(all_routes(ctx_), http, ctx_.metrics);
    port_ = http_->bind();
}

ServiceApp::~ServiceApp() { stop(); }

void ServiceApp::start_workers() {
    if (!retention_ && options_.retention.any())
        retention_ = std::make_unique<RetentionSweeper>(ctx_.stores, options_.retention);
    if (workers_ || options_.workers <= 0) return;
    WorkerOptions w = options_.worker;
    w.db_path = options_.db_path;
    if (w.name.empty() || w.name == "worker") w.name = "serve-" + std::to_string(getpid());
    workers_ = std::make_unique<WorkerPool>(w, options_.workers, runner_);
}

void ServiceApp::start() {
    start_workers();
    listening_ = true;
    listen_thread_ = std::thread([this] {
        if (!http_->listen() && !stopped_) log_line("serve", "the HTTP server stopped with an error");
        listening_ = false;
    });
}

void ServiceApp::serve() {
    start_workers();
    listening_ = true;
    http_->listen();
    listening_ = false;
}

void ServiceApp::request_stop() {
    // listen() may not have begun yet: httplib's stop() only stops a running server.
    for (int i = 0; i < 500 && listening_ && !http_->is_running(); ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    http_->stop();
}

void ServiceApp::stop() {
    if (stopped_.exchange(true)) return;
    request_stop();
    if (listen_thread_.joinable()) listen_thread_.join();
    if (workers_) workers_->stop();  // running jobs are released to the queue
    retention_.reset();
}

}  // namespace snowdem::service
