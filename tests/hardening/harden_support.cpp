#include "harden_support.h"

#include "service/store/sqlite.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <iostream>
#include <stdexcept>

namespace snowdem::test {

int free_loopback_port() {
    const int fd = socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
        close(fd);
        throw std::runtime_error("cannot bind a loopback port");
    }
    socklen_t len = sizeof addr;
    getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len);
    close(fd);
    return ntohs(addr.sin_port);
}

int fault_trials(int fallback) {
    const char* env = std::getenv("SNOWDEM_FAULT_TRIALS");
    const int n = env ? std::atoi(env) : 0;
    return n > 0 ? n : fallback;
}

std::mt19937 fault_rng() {
    const char* env = std::getenv("SNOWDEM_FAULT_SEED");
    const unsigned seed = env ? static_cast<unsigned>(std::strtoul(env, nullptr, 10))
                              : static_cast<unsigned>(std::chrono::steady_clock::now().time_since_epoch().count());
    std::cout << "[ fault seed ] SNOWDEM_FAULT_SEED=" << seed << "\n";
    return std::mt19937(seed);
}

std::string RawResponse::header(const std::string& lower) const {
    const auto it = headers.find(lower);
    return it == headers.end() ? "" : it->second;
}

namespace {

std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

/// Parses status line, headers and body (Content-Length or to the end).
RawResponse parse_response(const std::string& bytes) {
    RawResponse r;
    const auto head_end = bytes.find("\r\n\r\n");
    if (head_end == std::string::npos || bytes.compare(0, 5, "HTTP/") != 0) return r;
    const auto sp = bytes.find(' ');
    r.status = std::atoi(bytes.c_str() + sp + 1);
    std::size_t pos = bytes.find("\r\n") + 2;
    while (pos < head_end) {
        const auto eol = bytes.find("\r\n", pos);
        const std::string line = bytes.substr(pos, eol - pos);
        const auto colon = line.find(':');
        if (colon != std::string::npos) {
            std::string value = line.substr(colon + 1);
            value.erase(0, value.find_first_not_of(' '));
            r.headers[lower(line.substr(0, colon))] = value;
        }
        pos = eol + 2;
    }
    r.body = bytes.substr(head_end + 4);
    if (auto it = r.headers.find("content-length"); it != r.headers.end()) {
        const auto n = static_cast<std::size_t>(std::atoll(it->second.c_str()));
        if (r.body.size() > n) r.body.resize(n);
    }
    return r;
}

}  // namespace

RawResponse raw_http(int port, const std::string& request, double timeout_s) {
    const int fd = socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(static_cast<std::uint16_t>(port));
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
        close(fd);
        return {};
    }
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    auto ms_left = [&] {
        return static_cast<int>(std::max<long>(0, std::chrono::duration_cast<std::chrono::milliseconds>(
                                                       end - std::chrono::steady_clock::now()).count()));
    };
    // Send what the server takes; it may answer (413, 400) and close before reading it all.
    std::string in;
    std::size_t sent = 0;
    char buf[65536];
    bool peer_closed = false;
    while (!peer_closed && ms_left() > 0) {
        pollfd p{fd, static_cast<short>(POLLIN | (sent < request.size() ? POLLOUT : 0)), 0};
        if (poll(&p, 1, ms_left()) <= 0) break;
        if (p.revents & POLLIN) {
            const ssize_t n = recv(fd, buf, sizeof buf, 0);
            if (n <= 0) peer_closed = true;
            else in.append(buf, static_cast<std::size_t>(n));
        } else if (p.revents & POLLOUT) {
            const ssize_t n = send(fd, request.data() + sent, request.size() - sent, MSG_NOSIGNAL);
            if (n <= 0) sent = request.size();  // peer stopped reading; collect its answer
            else sent += static_cast<std::size_t>(n);
        } else if (p.revents & (POLLERR | POLLHUP)) {
            peer_closed = true;
        }
    }
    close(fd);
    return parse_response(in);
}

ServeProcess::ServeProcess(const std::string& db_path, const std::vector<std::string>& extra_args) {
    port_ = free_loopback_port();
    std::vector<std::string> args = {"serve", "--listen", "127.0.0.1:" + std::to_string(port_), "--db", db_path,
                                     "--bed-cache", shared_bed_cache()};
    args.insert(args.end(), extra_args.begin(), extra_args.end());
    child_ = std::make_unique<Child>(args);
    const std::string probe = "GET /healthz HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n";
    started_ = wait_for([&] { return child_->running() && raw_http(port_, probe, 2).status == 200; }, 20);
}

std::vector<std::string> fast_worker_args(const std::string& db_path, const std::string& id, double lease_s) {
    return {"worker", "--db", db_path, "--bed-cache", shared_bed_cache(), "--id", id,
            "--lease-s", std::to_string(lease_s), "--renew-s", "0.1", "--poll-s", "0.05"};
}

std::string query_text(const std::string& db_path, const std::string& sql) {
    service::Db db(db_path);
    auto st = db.prepare(sql);
    return st.step() ? st.text_opt(0).value_or("NULL") : "";
}

std::string integrity_check(const std::string& db_path) { return query_text(db_path, "PRAGMA integrity_check"); }

std::vector<std::string> audit_results(const std::string& db_path) {
    service::Db db(db_path);
    std::vector<std::string> problems;
    auto each = [&](const std::string& sql, const std::string& what) {
        auto st = db.prepare(sql);
        while (st.step()) problems.push_back("run " + st.text(0) + ": " + what);
    };
    const std::string not_done = "SELECT id FROM runs WHERE status != 'succeeded' AND id IN ";
    each(not_done + "(SELECT run_id FROM samples)", "has samples but has not succeeded");
    each(not_done + "(SELECT run_id FROM averages)", "has averages but has not succeeded");
    each(not_done + "(SELECT run_id FROM summaries)", "has a summary but has not succeeded");
    each(not_done + "(SELECT run_id FROM frames)", "has frames but has not succeeded");
    const std::string done = "SELECT id FROM runs WHERE status = 'succeeded' AND ";
    each(done + "id NOT IN (SELECT run_id FROM summaries)", "succeeded without a summary");
    each(done + "id NOT IN (SELECT run_id FROM samples)", "succeeded without samples");
    each(done + "id NOT IN (SELECT run_id FROM averages)", "succeeded without averages");
    each(done + "(SELECT count(*) FROM attempts a WHERE a.run_id = runs.id AND a.outcome = 'succeeded') != 1",
         "succeeded, but not exactly one attempt says so (ran to completion twice?)");
    each("SELECT id FROM runs WHERE status != 'succeeded' AND "
         "(SELECT count(*) FROM attempts a WHERE a.run_id = runs.id AND a.outcome = 'succeeded') > 0",
         "an attempt succeeded but the run is not succeeded");
    each("SELECT run_id FROM attempts WHERE ended_at IS NULL GROUP BY run_id HAVING count(*) > 1",
         "more than one attempt open at once");
    return problems;
}

}  // namespace snowdem::test
