#pragma once
// Shared pieces of the service tests: temp dirs, the tiny scenario, a server
// fixture on a free loopback port, child processes, polling.
// httplib.h comes last in every test file (its <resolv.h> `_res` breaks Eigen).
#include "service/app/service_app.h"
#include "service/store/sqlite_store.h"
#include "service/store/store.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace snowdem::test {

/// A fresh directory removed on destruction.
class TempDir {
public:
    TempDir();
    ~TempDir();
    const std::string& path() const { return path_; }
    std::string file(const std::string& name) const { return path_ + "/" + name; }

private:
    std::string path_;
};

/// The bed cache every test shares (content-keyed, so sharing is safe).
std::string shared_bed_cache();

/// A study small enough for a test: 0.6 m x 0.5 m bed, 1 layer of 30 mm, `duration_s` long.
nlohmann::json tiny_study(int boards = 1, double duration_s = 0.05);
/// POST /v1/runs body of one tiny board.
nlohmann::json tiny_run(double duration_s = 0.05, const std::string& name = "tiny");
/// A run that lasts a few seconds of wall time (a longer bed, a slow start), to be
/// caught while running: cancelled, killed, stopped.
nlohmann::json long_run();

/// Polls `done` every 20 ms until true or `timeout_s`; returns its last value.
bool wait_for(const std::function<bool()>& done, double timeout_s);

/// Options for a test server: port 0, short leases, fast polling.
service::ServeOptions test_serve_options(const std::string& db_path, int workers = 1);

/// A `snowdem` child process; killed (SIGKILL) and reaped on destruction if still running.
class Child {
public:
    /// `args` after the binary; stdout and stderr go to the files named, when named.
    explicit Child(const std::vector<std::string>& args, const std::string& stdout_path = "",
                   const std::string& stderr_path = "");
    ~Child();
    Child(const Child&) = delete;
    Child& operator=(const Child&) = delete;
    int pid() const { return pid_; }
    void signal(int sig);
    /// Waits for exit up to timeout_s; returns the exit status, or nothing on timeout / signal death.
    std::optional<int> wait(double timeout_s);
    bool running();

private:
    int pid_ = -1;
    bool reaped_ = false;
};

/// How a `snowdem` process ended and what it printed.
struct Finished {
    std::optional<int> exit_code;  ///< nothing on a timeout or a signal
    std::string out, err;          ///< stdout, stderr
};
/// Runs `snowdem ARGS...` to its end.
Finished run_snowdem(const std::vector<std::string>& args, double timeout_s = 60);

/// Rows in a table of the store at `db_path` (a SQLite file, or a
/// postgresql:// URL as the service tests' PostgreSQL backend gives), on a
/// fresh connection.
long count_rows(const std::string& db_path, const std::string& table, const std::string& where = "1");

}  // namespace snowdem::test
