// Real `snowdem` processes on one database: two workers, a killed worker, a
// server stopped with SIGTERM.
#include "server_fixture.h"

#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <set>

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
};

TEST_F(ProcessTest, TwoWorkerProcessesNeverClaimTheSameJob) {
    start_server(0);  // the API only; the work is done by the two processes
    auto res = post_json("/v1/studies", tiny_study(6));
    ASSERT_TRUE(res);
    ASSERT_EQ(res->status, 202);
    const json ids = json::parse(res->body)["run_ids"];
    Child a(worker_args("wa")), b(worker_args("wb"));
    for (const auto& id : ids) ASSERT_TRUE(wait_run(id.get<long>(), "succeeded", 90)) << "run " << id;

    service::Store store(db());
    std::set<std::string> workers;
    for (const auto& id : ids) {
        auto st = store.db().prepare("SELECT worker, outcome FROM attempts WHERE run_id = ?1");
        st.bind(1, id.get<std::int64_t>());
        int n = 0;
        while (st.step()) {
            ++n;
            workers.insert(st.text(0));
            EXPECT_EQ(st.text(1), "succeeded");
        }
        EXPECT_EQ(n, 1) << "run " << id << " was claimed " << n << " times";
        EXPECT_EQ(run(id.get<long>())["attempts"], 1);
    }
    EXPECT_EQ(workers, (std::set<std::string>{"wa", "wb"}));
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
    service::Store store(db());
    const auto row = store.get_run(id);
    ASSERT_TRUE(row);
    EXPECT_EQ(row->status, service::RunStatus::queued);
    EXPECT_EQ(row->attempts, 0);
    EXPECT_EQ(count_rows(db(), "attempts", "outcome = 'released'"), 1);
}

}  // namespace
}  // namespace snowdem::test
