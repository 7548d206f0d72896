#pragma once
// Helpers of the hardening suite on top of the service suite's test_support:
// a `snowdem serve` child on a free loopback port, raw HTTP over a socket (for
// requests no well-behaved client would send), and audits of the store.
#include "test_support.h"

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace snowdem::test {

/// A free TCP port on 127.0.0.1 (free when asked; good enough for tests).
int free_loopback_port();

/// Trials of a fault test: $SNOWDEM_FAULT_TRIALS, else `fallback`.
int fault_trials(int fallback);
/// A random generator seeded from $SNOWDEM_FAULT_SEED or the clock; prints the seed.
std::mt19937 fault_rng();

/// A response read off a raw socket; status 0 when the server closed without answering.
struct RawResponse {
    int status = 0;
    std::map<std::string, std::string> headers;  ///< names lower-case
    std::string body;
    std::string header(const std::string& lower) const;
};

/// Sends `request` (bytes as they are) to 127.0.0.1:port and reads until the
/// server closes or `timeout_s` passes. The request should ask Connection: close.
RawResponse raw_http(int port, const std::string& request, double timeout_s = 15);

/// `snowdem serve` as a child process on a free port; waits for /healthz.
class ServeProcess {
public:
    ServeProcess(const std::string& db_path, const std::vector<std::string>& extra_args);
    int port() const { return port_; }
    Child& child() { return *child_; }
    bool started() const { return started_; }

private:
    int port_ = 0;
    bool started_ = false;
    std::unique_ptr<Child> child_;
};

/// Arguments of a `snowdem worker` child with short leases and fast polling.
std::vector<std::string> fast_worker_args(const std::string& db_path, const std::string& id, double lease_s);

/// `PRAGMA integrity_check` of a database file ("ok" when sound).
std::string integrity_check(const std::string& db_path);

/// What the store says about results: problems found, one line each; empty when consistent.
/// Checked: no run that has not succeeded shows samples, averages, summary or frames;
/// every succeeded run has its summary, samples and averages, and exactly one
/// 'succeeded' attempt; no run has more than one attempt open.
std::vector<std::string> audit_results(const std::string& db_path);

/// One value of the first row of `sql` as text ("" when no row).
std::string query_text(const std::string& db_path, const std::string& sql);

}  // namespace snowdem::test
