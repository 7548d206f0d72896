// Real `snowdem` processes on one database: two workers, a killed worker, a
// server stopped with SIGTERM.
#include "service/store/open_store.h"
#include "server_fixture.h"

#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>

namespace snowdem::test {
namespace {

using nlohmann::json;

class ProcessTest : public ServerTest {
protected:
    std::vector<std::string> worker_args(const std::string& id, double lease_s = 3.0) {
        return {"worker", "--db", db(), "--bed-cache", shared_bed_cache(), "--id", id,
                "--lease-s", std::to_string(lease_s), "--renew-s", "0.1", "--poll-s", "0.05"};
    }
    json run(long id) { return get_json("/v1/runs/" + std::to_string(id)); }
    /// Submits a tiny run and waits until it ends; its id.
    long run_to_the_end(const std::string& name) {
        auto res = post_json("/v1/runs", tiny_run(0.1, name));
        if (!res || res->status != 202) {
            ADD_FAILURE() << "POST /v1/runs: " << (res ? res->body : "no response");
            return -1;
        }
        const long id = json::parse(res->body)["id"];
        EXPECT_TRUE(wait_run(id, "", 90)) << "run " << id;
        return id;
    }
};

/// What process `pid` has mapped, one mapping a line (/proc/PID/maps).
std::string maps_of(int pid) {
    std::ifstream in("/proc/" + std::to_string(pid) + "/maps");
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// summary.json's runs without the timings (which differ from run to run).
json results_of(const std::string& dir) {
    std::ifstream in(dir + "/summary.json");
    json runs = json::parse(in)["runs"];
    for (auto& r : runs) {
        r.erase("wall_s");
        r.erase("particle_steps_per_s");
    }
    return runs;
}

// `snowdem run STUDY --out DIR/OUT ARGS... --bed-cache (shared)` on a tiny
// study of `boards` boards written to DIR/study.json; its exit code (none on a timeout).
std::optional<int> run_tiny_study(const TempDir& dir, int boards, const std::string& out,
                                  const std::vector<std::string>& args, int timeout_s = 120) {
    {
        std::ofstream file(dir.file("study.json"));
        file << tiny_study(boards, 0.05).dump();
    }
    std::vector<std::string> argv = {"run", dir.file("study.json"), "--out", dir.file(out), "--bed-cache",
                                     shared_bed_cache()};
    argv.insert(argv.end(), args.begin(), args.end());
    return Child(argv).wait(timeout_s);
}

// `snowdem run --jobs 2` runs two boards at a time, one thread each: the same
// results as one board at a time on one thread, bit for bit, in study order.
TEST(RunCommand, TwoJobsAtATimeGiveTheResultsOfOneAtATime) {
    TempDir dir;
    ASSERT_EQ(run_tiny_study(dir, 3, "one", {"--threads", "1"}), 0);
    ASSERT_EQ(run_tiny_study(dir, 3, "two", {"--threads", "2", "--jobs", "2"}), 0);
    const json a = results_of(dir.file("one")), b = results_of(dir.file("two"));
    ASSERT_EQ(a.size(), 3u);
    EXPECT_EQ(a, b);
    EXPECT_EQ(b[0]["board"], "R5");
    EXPECT_EQ(b[2]["board"], "R15");
    EXPECT_TRUE(std::filesystem::exists(dir.file("two") + "/R15/timeseries.csv"));
}

// The first data row of a run's timeseries.csv, by column name.
std::map<std::string, double> first_row(const std::string& csv_path) {
    std::ifstream in(csv_path);
    std::string header, row;
    std::getline(in, header);
    std::getline(in, row);
    std::map<std::string, double> out;
    std::istringstream names(header), cells(row);
    for (std::string name, cell; std::getline(names, name, ',') && std::getline(cells, cell, ',');)
        out[name] = std::stod(cell);
    return out;
}

// `snowdem run` of a sweep of the initial speed: one run a value, each
// starting at its value, on the same bed; summary.json's sweep names the field.
TEST(RunCommand, ARunSweepStartsEachBoardAtItsValue) {
    TempDir dir;
    json study = tiny_study(0, 0.02);
    study.erase("boards");
    study["sweep"] = {{"field", "run.initial_speed_m_s"}, {"values", {0.5, 1.5}}, {"board", {{"name", "v"}}}};
    {
        std::ofstream file(dir.file("study.json"));
        file << study.dump();
    }
    ASSERT_EQ(Child({"run", dir.file("study.json"), "--out", dir.file("out"), "--bed-cache", shared_bed_cache(),
                     "--threads", "1"}).wait(120), 0);
    for (const auto& [board, speed_m_s] : {std::pair{"v0.5", 0.5}, std::pair{"v1.5", 1.5}}) {
        const auto row = first_row(dir.file("out") + "/" + board + "/timeseries.csv");
        ASSERT_EQ(row.count("vx_mps") + row.count("vz_mps"), 2u) << board;
        const double speed = std::hypot(row.at("vx_mps"), row.at("vy_mps"), row.at("vz_mps"));
        EXPECT_NEAR(speed, speed_m_s, 1e-8) << board;  // the CSV's 9 digits
    }
    std::ifstream in(dir.file("out") + "/summary.json");
    const json summary = json::parse(in);
    EXPECT_EQ(summary["sweep"]["field"], "run.initial_speed_m_s") << summary.dump(2).substr(0, 2000);
    ASSERT_EQ(summary["runs"].size(), 2u);
}

// With --frames, two runs at a time each render their own frames (a GL
// context per thread), and the frames change no result.
TEST(RunCommand, TwoJobsAtATimeRenderEveryRunsFrames) {
    TempDir dir;
    ASSERT_EQ(run_tiny_study(dir, 2, "plain", {"--threads", "1"}), 0);
    const std::vector<std::string> framed = {"--threads", "2", "--jobs", "2", "--frames", "--frame-interval", "0.01"};
    ASSERT_EQ(run_tiny_study(dir, 2, "framed", framed, 180), 0);
    EXPECT_EQ(results_of(dir.file("plain")), results_of(dir.file("framed")));
    std::map<std::string, std::pair<std::filesystem::file_time_type, std::filesystem::file_time_type>> written;
    for (const std::string board : {"R5", "R10"}) {
        const std::string run_dir = dir.file("framed") + "/" + board;
        long pngs = 0;
        auto& [first, last] = written[board];
        first = std::filesystem::file_time_type::max(), last = std::filesystem::file_time_type::min();
        for (const auto& e : std::filesystem::directory_iterator(run_dir + "/frames")) {
            if (e.path().extension() != ".png") continue;
            ++pngs;
            first = std::min(first, e.last_write_time()), last = std::max(last, e.last_write_time());
        }
        EXPECT_GE(pngs, 5) << board;  // t = 0, 0.01, ..., 0.05 s
        EXPECT_TRUE(std::filesystem::exists(run_dir + "/board.stl")) << board;
    }
    // at the same time: the second run's first frame before the first run's last
    EXPECT_LT(written["R10"].first, written["R5"].second);
}

TEST_F(ProcessTest, TwoWorkerProcessesNeverClaimTheSameJob) {
    start_server(0);  // the API only; the work is done by the two processes
    auto res = post_json("/v1/studies", tiny_study(6));
    ASSERT_TRUE(res);
    ASSERT_EQ(res->status, 202);
    const json ids = json::parse(res->body)["run_ids"];
    Child a(worker_args("wa")), b(worker_args("wb"));
    for (const auto& id : ids) ASSERT_TRUE(wait_run(id.get<long>(), "succeeded", 90)) << "run " << id;

    for (const auto& id : ids) {
        const std::string run_id = "run_id = " + std::to_string(id.get<long>());
        EXPECT_EQ(count_rows(db(), "attempts", run_id), 1) << "run " << id << " was claimed more than once";
        EXPECT_EQ(count_rows(db(), "attempts", run_id + " AND outcome = 'succeeded'"), 1) << "run " << id;
        EXPECT_EQ(run(id.get<long>())["attempts"], 1);
    }
    EXPECT_GT(count_rows(db(), "attempts", "worker = 'wa'"), 0);
    EXPECT_GT(count_rows(db(), "attempts", "worker = 'wb'"), 0);
    EXPECT_EQ(count_rows(db(), "attempts", "worker NOT IN ('wa', 'wb')"), 0);
    a.signal(SIGTERM);
    b.signal(SIGTERM);
    EXPECT_EQ(a.wait(10), 0);
    EXPECT_EQ(b.wait(10), 0);
}

TEST_F(ProcessTest, JobOfAKilledWorkerIsRerunByAnotherAndSucceeds) {
    start_server(0);
    auto res = post_json("/v1/runs", long_run());
    ASSERT_TRUE(res);
    ASSERT_EQ(res->status, 202);
    const long id = json::parse(res->body)["id"];
    {
        Child doomed(worker_args("doomed", 1.0));
        ASSERT_TRUE(wait_for([&] { return run(id)["worker"] == "doomed" && run(id)["status"] == "running"; }, 30));
        doomed.signal(SIGKILL);
        doomed.wait(5);
    }
    EXPECT_EQ(run(id)["status"], "running");  // until the lease expires
    Child rescuer(worker_args("rescuer"));
    ASSERT_TRUE(wait_run(id, "", 90));
    const json done = run(id);
    EXPECT_EQ(done["status"], "succeeded") << done.dump(2);
    EXPECT_EQ(done["attempts"], 2);
    EXPECT_EQ(count_rows(db(), "attempts", "run_id = " + std::to_string(id) + " AND worker = 'doomed' AND outcome = 'lease_expired'"), 1);
    EXPECT_EQ(count_rows(db(), "attempts", "run_id = " + std::to_string(id) + " AND worker = 'rescuer' AND outcome = 'succeeded'"), 1);
    EXPECT_GT(count_rows(db(), "samples", "run_id = " + std::to_string(id)), 0);
    rescuer.signal(SIGTERM);
    EXPECT_EQ(rescuer.wait(10), 0);
}

TEST_F(ProcessTest, WorkerMapsOsmesaOnlyOnceItRendersFrames) {
    // OSMesa maps libLLVM (~43 MiB resident): a process loads it (through
    // libsnowdem_gl.so, beside the binary) on its first frame, not before.
    start_server(0);
    {
        std::vector<std::string> args = worker_args("plain");
        args.insert(args.end(), {"--frame-interval-s", "0"});
        Child plain(args);
        const long id = run_to_the_end("plain");
        EXPECT_EQ(run(id)["status"], "succeeded");
        const std::string maps = maps_of(plain.pid());
        ASSERT_NE(maps.find(std::filesystem::canonical(SNOWDEM_BINARY).string()), std::string::npos) << maps;
        EXPECT_EQ(maps.find("libOSMesa"), std::string::npos) << maps;
        EXPECT_EQ(maps.find("libsnowdem_gl"), std::string::npos) << maps;
        plain.signal(SIGTERM);
        EXPECT_EQ(plain.wait(10), 0);
    }
    Child rendering(worker_args("rendering"));  // frames every 0.05 s by default
    const long id = run_to_the_end("rendering");
    EXPECT_EQ(run(id)["status"], "succeeded") << run(id).dump(2);
    EXPECT_EQ(get_json("/v1/runs/" + std::to_string(id) + "/frames")["frames"].size(), 3u);
    const std::string maps = maps_of(rendering.pid());
    EXPECT_NE(maps.find("libOSMesa"), std::string::npos) << maps;
    EXPECT_NE(maps.find("libsnowdem_gl.so"), std::string::npos) << maps;
    rendering.signal(SIGTERM);
    EXPECT_EQ(rendering.wait(10), 0);
}

TEST_F(ProcessTest, WorkerWithoutTheGlModuleFailsTheRunNamingThePath) {
    start_server(0);
    const char* old = std::getenv("SNOWDEM_GL_MODULE");
    const std::string saved = old ? old : "";
    setenv("SNOWDEM_GL_MODULE", "/nonexistent/libsnowdem_gl.so", 1);  // inherited by the child
    Child worker(worker_args("no-gl"));
    if (old) setenv("SNOWDEM_GL_MODULE", saved.c_str(), 1);
    else unsetenv("SNOWDEM_GL_MODULE");
    const long id = run_to_the_end("no-gl");
    const json failed = run(id);
    EXPECT_EQ(failed["status"], "failed") << failed.dump(2);
    const std::string error = failed["error"].is_string() ? failed["error"].get<std::string>() : failed.dump();
    EXPECT_NE(error.find("/nonexistent/libsnowdem_gl.so"), std::string::npos) << error;
    EXPECT_NE(error.find("No such file"), std::string::npos) << error;
    EXPECT_TRUE(worker.running()) << "the worker must survive a run that cannot render";
    worker.signal(SIGTERM);
    EXPECT_EQ(worker.wait(10), 0);
}

int free_port() {
    const int fd = socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr);
    socklen_t len = sizeof addr;
    getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len);
    close(fd);
    return ntohs(addr.sin_port);
}

TEST_F(ProcessTest, SigtermStopsTheServerAndRequeuesItsRunningJob) {
    const int port = free_port();
    Child serve({"serve", "--listen", "127.0.0.1:" + std::to_string(port), "--db", db(), "--bed-cache",
                 shared_bed_cache(), "--lease-s", "3", "--renew-s", "0.1", "--poll-s", "0.05"});
    httplib::Client c("127.0.0.1", port);
    ASSERT_TRUE(wait_for([&] { return static_cast<bool>(c.Get("/healthz")); }, 10)) << "serve did not start";
    auto res = c.Post("/v1/runs", long_run().dump(), "application/json");
    ASSERT_TRUE(res);
    ASSERT_EQ(res->status, 202);
    const long id = json::parse(res->body)["id"];
    ASSERT_TRUE(wait_for([&] {
        auto r = c.Get(("/v1/runs/" + std::to_string(id)).c_str());
        return r && json::parse(r->body)["status"] == "running";
    }, 30));
    serve.signal(SIGTERM);
    EXPECT_EQ(serve.wait(20), 0);
    const auto opened = service::open_store(db());  // either backend
    service::Store& store = *opened;
    const auto row = store.get_run(id);
    ASSERT_TRUE(row);
    EXPECT_EQ(row->status, service::RunStatus::queued);
    EXPECT_EQ(row->attempts, 0);
    EXPECT_EQ(count_rows(db(), "attempts", "outcome = 'released'"), 1);
}

}  // namespace
}  // namespace snowdem::test
