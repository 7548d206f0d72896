// Faults inside a run: SIGTERM to a `snowdem worker` mid-run (graceful: exit 0,
// the run goes back to the queue with its attempt given back, another worker
// finishes it), and scenarios that cannot run (dt_s above t_c/10, a speed limit
// breach): the run fails with a clear error and leaves no samples.
#include "harden_support.h"
#include "server_fixture.h"

#include <signal.h>

namespace snowdem::test {
namespace {

using nlohmann::json;

class RunFaultTest : public ServerTest {
protected:
    long submit(const json& body) {
        auto res = post_json("/v1/runs", body);
        if (!res || res->status != 202) {
            ADD_FAILURE() << "submission refused: " << (res ? res->body : "no answer");
            return -1;
        }
        return json::parse(res->body)["id"].get<long>();
    }
    void expect_no_results(long id) {
        const std::string where = "run_id = " + std::to_string(id);
        EXPECT_EQ(count_rows(db(), "samples", where), 0);
        EXPECT_EQ(count_rows(db(), "averages", where), 0);
        EXPECT_EQ(count_rows(db(), "summaries", where), 0);
        auto res = http().Get(("/v1/runs/" + std::to_string(id) + "/timeseries").c_str());
        ASSERT_TRUE(res);
        EXPECT_EQ(res->status, 409);
        EXPECT_EQ(res->get_header_value("Content-Type"), "application/problem+json");
    }
};

TEST_F(RunFaultTest, SigtermToAWorkerMidRunRequeuesItsRunAndAnotherFinishesIt) {
    start_server(0);
    const long id = submit(long_run());
    Child worker(fast_worker_args(db(), "terminated", 3.0));
    ASSERT_TRUE(wait_for([&] { return run_status(id) == "running"; }, 30));
    worker.signal(SIGTERM);
    EXPECT_EQ(worker.wait(20), 0) << "the worker did not exit 0 on SIGTERM";
    EXPECT_EQ(run_status(id), "queued");
    EXPECT_EQ(count_rows(db(), "runs", "id = " + std::to_string(id) + " AND attempts = 0"), 1);
    EXPECT_EQ(count_rows(db(), "attempts", "worker = 'terminated' AND outcome = 'released'"), 1);
    EXPECT_EQ(count_rows(db(), "samples"), 0);

    Child finisher(fast_worker_args(db(), "finisher", 3.0));
    ASSERT_TRUE(wait_run(id, "", 120));
    EXPECT_EQ(run_status(id), "succeeded");
    EXPECT_EQ(count_rows(db(), "runs", "id = " + std::to_string(id) + " AND attempts = 1"), 1);
    for (const auto& p : audit_results(db())) ADD_FAILURE() << p;
    finisher.signal(SIGTERM);
    EXPECT_EQ(finisher.wait(20), 0);
}

TEST_F(RunFaultTest, TimeStepAboveTheStableBoundFailsTheRunNamingDtAndWritesNoSamples) {
    start_server(1);
    json body = tiny_run(0.05, "dt-too-large");
    body["scenario"]["run"]["dt_s"] = 1e-3;  // within the schema's range, far above t_c/10 of stiff tiny snow
    const long id = submit(body);
    ASSERT_TRUE(wait_run(id, "", 60));
    const json run = get_json("/v1/runs/" + std::to_string(id));
    EXPECT_EQ(run["status"], "failed") << run.dump(2);
    const std::string error = run.value("error", json("")).is_string() ? run["error"].get<std::string>() : run.dump();
    EXPECT_NE(error.find("dt_s"), std::string::npos) << error;
    expect_no_results(id);
}

TEST_F(RunFaultTest, SpeedLimitBreachFailsTheRunWithANumericalErrorAndWritesNoSamples) {
    start_server(1);
    json body = tiny_run(0.2, "too-fast");
    body["scenario"]["run"]["initial_speed_m_s"] = 5.0;
    body["scenario"]["run"]["speed_limit_m_s"] = 1.0;  // the board starts above it
    const long id = submit(body);
    ASSERT_TRUE(wait_run(id, "", 60));
    const json run = get_json("/v1/runs/" + std::to_string(id));
    EXPECT_EQ(run["status"], "failed") << run.dump(2);
    const std::string error = run["error"].is_string() ? run["error"].get<std::string>() : run.dump();
    EXPECT_NE(error.find("speed"), std::string::npos) << error;
    expect_no_results(id);
}

}  // namespace
}  // namespace snowdem::test
