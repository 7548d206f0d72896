#pragma once
// `snowdem serve` as an object: the store, N in-process workers and the HTTP
// server, started and stopped in the right order. Tests run it in-process.
#include "service/api/http_server.h"
#include "service/api/limits.h"
#include "service/api/service_context.h"
#include "service/app/retention.h"
#include "service/worker/worker.h"

#include <memory>
#include <optional>
#include <string>
#include <thread>

namespace snowdem::service {

struct ServeOptions {
    std::string host = "127.0.0.1";
    int port = 8080;  ///< 0 = any free port
    std::string db_path = "snowdem.db";
    int workers = 1;
    std::optional<std::string> token;  ///< from --token-file
    Limits limits;
    WorkerOptions worker;  ///< db_path and name are filled in
    int http_threads = 64;  ///< a keep-alive connection holds a thread while open
    RetentionOptions retention;  ///< no limit set: studies are kept until deleted
};

/// "host:port", "[v6]:port" or ":port"; throws std::invalid_argument.
void parse_listen(const std::string& text, std::string* host, int* port);

class ServiceApp {
public:
    /// Opens and migrates the store, binds the port; refuses a non-loopback
    /// host without a token (std::invalid_argument).
    ServiceApp(ServeOptions options, JobRunner runner);
    ~ServiceApp();  ///< stop()
    ServiceApp(const ServiceApp&) = delete;
    ServiceApp& operator=(const ServiceApp&) = delete;

    int port() const { return port_; }
    const ServeOptions& options() const { return options_; }
    /// Starts the workers and serves on a background thread.
    void start();
    /// Starts the workers and serves on this thread until stop().
    void serve();
    /// Stops accepting (serve() then returns); safe from any thread.
    void request_stop();
    /// Stops accepting, stops the workers (running jobs go back to the queue), joins. Idempotent.
    void stop();
    bool is_running() const { return http_->is_running(); }
    HttpServer& http() { return *http_; }

private:
    void start_workers();

    ServeOptions options_;
    JobRunner runner_;
    ServiceContext ctx_;
    std::unique_ptr<WorkerPool> workers_;
    std::unique_ptr<RetentionSweeper> retention_;
    std::unique_ptr<HttpServer> http_;
    int port_ = 0;
    std::thread listen_thread_;
    std::atomic<bool> listening_{false}, stopped_{false};
};

}  // namespace snowdem::service
