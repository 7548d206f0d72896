#include "test_support.h"

#include "service/store/open_store.h"
#include "service/store/sqlite.h"
#include "service/worker/solver_runner.h"

#include <fcntl.h>
#include <pqxx/pqxx>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace snowdem::test {

TempDir::TempDir() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "snowdem-test-XXXXXX").string();
    if (!mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed");
    path_ = tmpl;
}

TempDir::~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
}

std::string shared_bed_cache() {
    std::filesystem::create_directories(SNOWDEM_TEST_BED_CACHE);
    return SNOWDEM_TEST_BED_CACHE;
}

nlohmann::json tiny_study(int boards, double duration_s) {
    nlohmann::json study = {
        {"name", "tiny"},
        {"bed_count", 1},  // one bed unless a test asks for more: the default is 4, more until resolved
        {"snow", {{"particle_diameter_m", 0.030}, {"normal_stiffness_N_m", 1.0e4}}},
        {"bed", {{"length_m", 0.6}, {"width_m", 0.5}, {"layers", 1}, {"settle_max_time_s", 0.1}}},
        {"run", {{"duration_s", duration_s}, {"start_from_uphill_m", 0.3}}},
        {"boards", nlohmann::json::array()},
    };
    const double radii[] = {5.0, 10.0, 15.0, 20.0, 25.0, 30.0, 35.0, 40.0};
    for (int b = 0; b < boards; ++b) {
        const std::string copy = b >= 8 ? "-" + std::to_string(b / 8) : "";
        study["boards"].push_back({{"name", "R" + std::to_string(static_cast<int>(radii[b % 8])) + copy},
                                   {"sidecut_radius_m", radii[b % 8]}});
    }
    return study;
}

nlohmann::json tiny_run(double duration_s, const std::string& name) {
    nlohmann::json scenario = tiny_study(1, duration_s);
    scenario.erase("boards");
    return {{"board", {{"name", name}, {"sidecut_radius_m", 10.0}}}, {"scenario", scenario}};
}

nlohmann::json long_run() {
    nlohmann::json run = tiny_run(3.0, "long");
    run["scenario"]["bed"]["length_m"] = 1.2;
    run["scenario"]["run"]["initial_speed_m_s"] = 0.2;
    return run;
}

bool wait_for(const std::function<bool()>& done, double timeout_s) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (std::chrono::steady_clock::now() < end) {
        if (done()) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return done();
}

service::ServeOptions test_serve_options(const std::string& db_path, int workers) {
    service::ServeOptions o;
    o.port = 0;
    o.db_path = db_path;
    o.workers = workers;
    o.worker.lease_s = 3.0;
    o.worker.renew_interval_s = 0.1;
    o.worker.poll_interval_s = 0.05;
    o.http_threads = 4;
    return o;
}

Child::Child(const std::vector<std::string>& args, const std::string& stdout_path, const std::string& stderr_path) {
    std::vector<std::string> all = {SNOWDEM_BINARY};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    // The test process may block SIGINT/SIGTERM; the child starts with the default mask.
    posix_spawnattr_t attr;
    posix_spawnattr_init(&attr);
    sigset_t none;
    sigemptyset(&none);
    posix_spawnattr_setsigmask(&attr, &none);
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK);
    posix_spawn_file_actions_t files;
    posix_spawn_file_actions_init(&files);
    if (!stdout_path.empty())
        posix_spawn_file_actions_addopen(&files, 1, stdout_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (!stderr_path.empty())
        posix_spawn_file_actions_addopen(&files, 2, stderr_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int rc = posix_spawn(&pid_, all[0].c_str(), &files, &attr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&files);
    posix_spawnattr_destroy(&attr);
    if (rc != 0) throw std::runtime_error("cannot start " + all[0]);
}

Child::~Child() {
    if (!reaped_) {
        ::kill(pid_, SIGKILL);
        int status = 0;
        waitpid(pid_, &status, 0);
    }
}

void Child::signal(int sig) {
    if (!reaped_) ::kill(pid_, sig);
}

std::optional<int> Child::wait(double timeout_s) {
    std::optional<int> result;
    wait_for(
        [&] {
            if (reaped_) return true;
            int status = 0;
            if (waitpid(pid_, &status, WNOHANG) != pid_) return false;
            reaped_ = true;
            if (WIFEXITED(status)) result = WEXITSTATUS(status);
            return true;
        },
        timeout_s);
    return result;
}

bool Child::running() {
    if (reaped_) return false;
    int status = 0;
    if (waitpid(pid_, &status, WNOHANG) == pid_) {
        reaped_ = true;
        return false;
    }
    return true;
}

Finished run_snowdem(const std::vector<std::string>& args, double timeout_s) {
    const TempDir dir;
    Finished f;
    {
        Child child(args, dir.file("stdout"), dir.file("stderr"));
        f.exit_code = child.wait(timeout_s);
    }
    const auto read = [](const std::string& path) {
        std::ifstream in(path, std::ios::binary);
        return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    };
    f.out = read(dir.file("stdout"));
    f.err = read(dir.file("stderr"));
    return f;
}

long count_rows(const std::string& db_path, const std::string& table, const std::string& where) {
    if (service::is_postgres_url(db_path)) {
        pqxx::connection c(db_path);
        pqxx::work tx(c);
        return tx.exec("SELECT count(*) FROM " + table + " WHERE " + (where == "1" ? "TRUE" : where))[0][0].as<long>();
    }
    service::Db db(db_path);
    auto st = db.prepare("SELECT count(*) FROM " + table + " WHERE " + where);
    st.step();
    return static_cast<long>(st.int64(0));
}

}  // namespace snowdem::test
