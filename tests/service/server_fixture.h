#pragma once
// A real server on a free loopback port, started in a thread for each test and
// stopped + joined in TearDown. Include after every header that pulls Eigen.
#include "service/worker/solver_runner.h"
#include "store/pg_test_schema.h"
#include "test_support.h"

#include <gtest/gtest.h>
#include <httplib.h>

#include <cstdlib>
#include <memory>

namespace snowdem::test {

/// True when SNOWDEM_TEST_SERVICE_BACKEND is "postgresql".
inline bool service_backend_is_postgresql() {
    const char* env = std::getenv("SNOWDEM_TEST_SERVICE_BACKEND");
    return env && std::string(env) == "postgresql";
}

class ServerTest : public ::testing::Test {
protected:
    /// Starts a server on db `db_name` in this test's temp dir.
    void start_server(service::ServeOptions options) {
        app_ = std::make_unique<service::ServiceApp>(std::move(options),
                                                      service::make_solver_runner(shared_bed_cache()));
        app_->start();
        ASSERT_TRUE(wait_for([&] { return app_->is_running(); }, 5.0)) << "server did not start";
        client_ = std::make_unique<httplib::Client>("127.0.0.1", app_->port());
        client_->set_read_timeout(30, 0);
    }
    void start_server(int workers = 1) { start_server(test_serve_options(db(), workers)); }
    void stop_server() {
        client_.reset();
        if (app_) app_->stop();
        app_.reset();
    }
    void TearDown() override { stop_server(); }

    /// This test's store: a SQLite file in its temp dir or, with
    /// SNOWDEM_TEST_SERVICE_BACKEND=postgresql, a schema of its own on the
    /// PostgreSQL test server (ctest's service_tests_postgresql).
    std::string db() {
        if (!service_backend_is_postgresql()) return dir_.file("snowdem.db");
        if (!backend_pg_) {
            const std::string url = postgres_test_url();
            if (url.empty()) {
                ADD_FAILURE() << "SNOWDEM_TEST_SERVICE_BACKEND=postgresql without a test server";
                return dir_.file("snowdem.db");
            }
            backend_pg_ = std::make_unique<PgTestSchema>(url);
        }
        return backend_pg_->spec();
    }
    httplib::Client& http() { return *client_; }

    httplib::Result post_json(const std::string& path, const nlohmann::json& body, const httplib::Headers& h = {}) {
        return client_->Post(path.c_str(), h, body.dump(), "application/json");
    }
    /// GET that must answer 200 with JSON.
    nlohmann::json get_json(const std::string& path) {
        auto res = client_->Get(path.c_str());
        if (!res) ADD_FAILURE() << "no response to GET " << path;
        else if (res->status != 200) ADD_FAILURE() << "GET " << path << " answered " << res->status << ": " << res->body;
        return res && res->status == 200 ? nlohmann::json::parse(res->body) : nlohmann::json();
    }
    std::string run_status(long id) {
        auto res = client_->Get(("/v1/runs/" + std::to_string(id)).c_str());
        return res && res->status == 200 ? nlohmann::json::parse(res->body)["status"].get<std::string>() : "?";
    }
    /// Waits until run `id` reaches `status` (or any terminal state when status is "").
    bool wait_run(long id, const std::string& status, double timeout_s = 60) {
        return wait_for(
            [&] {
                const std::string s = run_status(id);
                return status.empty() ? (s == "succeeded" || s == "failed" || s == "cancelled") : s == status;
            },
            timeout_s);
    }

    TempDir dir_;
    std::unique_ptr<PgTestSchema> backend_pg_;  ///< the PostgreSQL backend's schema; dropped after the server stops
    std::unique_ptr<service::ServiceApp> app_;
    std::unique_ptr<httplib::Client> client_;
};

}  // namespace snowdem::test
