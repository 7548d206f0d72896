// Submitting over HTTP and following a job to its end: end-to-end with the
// real solver, idempotency, cancel queued and running.
#include "service/store/open_store.h"
#include "server_fixture.h"

#include <algorithm>
#include <cmath>

namespace snowdem::test {
namespace {

using nlohmann::json;

class SubmitTest : public ServerTest {};

TEST_F(SubmitTest, RunGoesFromSubmitToResultsEndToEnd) {
    start_server(1);
    auto res = post_json("/v1/runs", tiny_run());
    ASSERT_TRUE(res);
    ASSERT_EQ(res->status, 202) << res->body;
    const json accepted = json::parse(res->body);
    const long id = accepted["id"];
    EXPECT_EQ(res->get_header_value("Location"), "/v1/runs/" + std::to_string(id));
    EXPECT_EQ(accepted["status"], "queued");

    ASSERT_TRUE(wait_run(id, "")) << "run did not finish";
    const json run = get_json("/v1/runs/" + std::to_string(id));
    ASSERT_EQ(run["status"], "succeeded") << run.dump(2);
    EXPECT_DOUBLE_EQ(run["progress"].get<double>(), 1.0);
    EXPECT_EQ(run["attempts"], 1);
    EXPECT_TRUE(run["started_at"].is_string());
    EXPECT_TRUE(run["finished_at"].is_string());
    ASSERT_TRUE(run["summary"].is_object());
    EXPECT_TRUE(run["summary"].contains("final_lateral_m"));
    EXPECT_TRUE(run["scenario"].is_object());

    const json ts = get_json("/v1/runs/" + std::to_string(id) + "/timeseries");
    ASSERT_TRUE(ts.contains("rows"));
    EXPECT_GT(ts["rows"].size(), 0u);
    // one SQL row per output step
    EXPECT_EQ(count_rows(db(), "samples", "run_id = " + std::to_string(id)), static_cast<long>(ts["rows"].size()));

    auto csv = http().Get(("/v1/runs/" + std::to_string(id) + "/timeseries").c_str(), {{"Accept", "text/csv"}});
    ASSERT_TRUE(csv);
    ASSERT_EQ(csv->status, 200);
    EXPECT_EQ(csv->get_header_value("Content-Type").rfind("text/csv", 0), 0u);
    EXPECT_EQ(csv->body.rfind("t_s,", 0), 0u) << csv->body.substr(0, 80);

    const json avg = get_json("/v1/runs/" + std::to_string(id) + "/averages");
    EXPECT_TRUE(avg.contains("rows"));
}

TEST_F(SubmitTest, StudyRunsEveryBoardOnOneBedAndShowsTheTable) {
    start_server(2);
    auto res = post_json("/v1/studies", tiny_study(2));
    ASSERT_TRUE(res);
    ASSERT_EQ(res->status, 202) << res->body;
    const json accepted = json::parse(res->body);
    const long study = accepted["id"];
    ASSERT_EQ(accepted["run_ids"].size(), 2u);
    EXPECT_EQ(res->get_header_value("Location"), "/v1/studies/" + std::to_string(study));
    for (const auto& id : accepted["run_ids"]) ASSERT_TRUE(wait_run(id.get<long>(), "succeeded"));

    const json view = get_json("/v1/studies/" + std::to_string(study));
    EXPECT_EQ(view["status"], "succeeded");
    EXPECT_EQ(view["run_ids"], accepted["run_ids"]);
    ASSERT_TRUE(view["table"].is_array());
    EXPECT_EQ(view["table"].size(), 2u);
    // both runs on the same bed
    const json r1 = get_json("/v1/runs/" + std::to_string(accepted["run_ids"][0].get<long>()));
    const json r2 = get_json("/v1/runs/" + std::to_string(accepted["run_ids"][1].get<long>()));
    EXPECT_EQ(r1["bed_key"], r2["bed_key"]);
    EXPECT_EQ(r1["board"], "R5");
    EXPECT_EQ(r2["board"], "R10");

    auto text = http().Get(("/v1/studies/" + std::to_string(study)).c_str(), {{"Accept", "text/plain"}});
    ASSERT_TRUE(text);
    ASSERT_EQ(text->status, 200);
    EXPECT_NE(text->body.find("R5"), std::string::npos) << text->body;
}

// The speed of a run's first sample, from its timeseries (columns and rows).
double first_speed_m_s(const json& ts) {
    const auto& columns = ts["columns"];
    double sum = 0;
    for (const char* name : {"vx_mps", "vy_mps", "vz_mps"}) {
        const auto it = std::find(columns.begin(), columns.end(), name);
        if (it == columns.end()) ADD_FAILURE() << "no column " << name;
        const double v = it == columns.end() ? 0 : ts["rows"][0][it - columns.begin()].get<double>();
        sum += v * v;
    }
    return std::sqrt(sum);
}

TEST_F(SubmitTest, RunSweepRunsEachValueOnTheWorkersOnTheSameBed) {
    start_server(2);
    json doc = tiny_study(0);
    doc.erase("boards");
    doc["sweep"] = {{"field", "run.initial_speed_m_s"}, {"values", {0.5, 1.5}}, {"board", {{"name", "v"}}}};
    auto res = post_json("/v1/studies", doc);
    ASSERT_TRUE(res);
    ASSERT_EQ(res->status, 202) << res->body;
    const json accepted = json::parse(res->body);
    ASSERT_EQ(accepted["run_ids"].size(), 2u);
    for (const auto& id : accepted["run_ids"]) ASSERT_TRUE(wait_run(id.get<long>(), "succeeded"));
    std::vector<json> runs;
    for (const auto& id : accepted["run_ids"]) runs.push_back(get_json("/v1/runs/" + std::to_string(id.get<long>())));
    EXPECT_EQ(runs[0]["bed_key"], runs[1]["bed_key"]);
    const double speeds[] = {0.5, 1.5};
    for (std::size_t k = 0; k < 2; ++k) {
        EXPECT_EQ(runs[k]["board"], k == 0 ? "v0.5" : "v1.5");
        EXPECT_EQ(runs[k]["scenario"]["run"]["initial_speed_m_s"], speeds[k]);
        const json ts = get_json("/v1/runs/" + std::to_string(runs[k]["id"].get<long>()) + "/timeseries");
        ASSERT_GT(ts["rows"].size(), 0u);
        EXPECT_NEAR(first_speed_m_s(ts), speeds[k], 1e-12) << runs[k]["board"];  // stored as doubles
    }
    const json view = get_json("/v1/studies/" + std::to_string(accepted["id"].get<long>()));
    ASSERT_TRUE(view["sweep"].is_object()) << view.dump(2);
    EXPECT_EQ(view["sweep"]["field"], "run.initial_speed_m_s");
    EXPECT_EQ(view["sweep"]["metrics"]["final_lateral_m"]["value"], json::parse("[0.5, 1.5]"));
}

TEST_F(SubmitTest, IdempotencyKeyReturnsTheSameRunAndRefusesAnotherBody) {
    start_server(0);
    const httplib::Headers key = {{"Idempotency-Key", "design-42"}};
    auto first = post_json("/v1/runs", tiny_run(), key);
    ASSERT_TRUE(first);
    ASSERT_EQ(first->status, 202);
    auto again = post_json("/v1/runs", tiny_run(), key);
    ASSERT_TRUE(again);
    EXPECT_EQ(again->status, 202);
    EXPECT_EQ(json::parse(again->body)["id"], json::parse(first->body)["id"]);
    EXPECT_EQ(again->get_header_value("Idempotent-Replayed"), "true");
    EXPECT_EQ(again->get_header_value("Location"), first->get_header_value("Location"));

    auto other = post_json("/v1/runs", tiny_run(0.06), key);
    ASSERT_TRUE(other);
    EXPECT_EQ(other->status, 422);
    EXPECT_EQ(other->get_header_value("Content-Type"), "application/problem+json");
    EXPECT_EQ(count_rows(db(), "runs"), 1);

    auto fresh = post_json("/v1/runs", tiny_run(), {{"Idempotency-Key", "design-43"}});
    ASSERT_TRUE(fresh);
    EXPECT_EQ(fresh->status, 202);
    EXPECT_EQ(count_rows(db(), "runs"), 2);
}

TEST_F(SubmitTest, CancelQueuedRunIsImmediate) {
    start_server(0);  // no workers: the run stays queued
    auto res = post_json("/v1/runs", tiny_run());
    ASSERT_TRUE(res);
    ASSERT_EQ(res->status, 202);
    const long id = json::parse(res->body)["id"];
    auto cancel = http().Post(("/v1/runs/" + std::to_string(id) + ":cancel").c_str());
    ASSERT_TRUE(cancel);
    EXPECT_EQ(cancel->status, 200) << cancel->body;
    EXPECT_EQ(json::parse(cancel->body)["status"], "cancelled");
    EXPECT_EQ(run_status(id), "cancelled");
    // cancelling again is harmless
    auto again = http().Post(("/v1/runs/" + std::to_string(id) + ":cancel").c_str());
    ASSERT_TRUE(again);
    EXPECT_EQ(again->status, 200);
    auto missing = http().Post("/v1/runs/999:cancel");
    ASSERT_TRUE(missing);
    EXPECT_EQ(missing->status, 404);
}

TEST_F(SubmitTest, CancelRunningRunStopsAtTheNextCheck) {
    start_server(1);
    auto res = post_json("/v1/runs", long_run());
    ASSERT_TRUE(res);
    ASSERT_EQ(res->status, 202);
    const long id = json::parse(res->body)["id"];
    ASSERT_TRUE(wait_run(id, "running", 30));
    auto cancel = http().Post(("/v1/runs/" + std::to_string(id) + ":cancel").c_str());
    ASSERT_TRUE(cancel);
    EXPECT_EQ(cancel->status, 202) << cancel->body;
    EXPECT_TRUE(json::parse(cancel->body)["cancel_requested"].get<bool>());
    ASSERT_TRUE(wait_run(id, "cancelled", 30));
    EXPECT_EQ(count_rows(db(), "samples", "run_id = " + std::to_string(id)), 0);
    EXPECT_EQ(count_rows(db(), "attempts", "run_id = " + std::to_string(id) + " AND outcome = 'cancelled'"), 1);
}

TEST_F(SubmitTest, StopPutsARunningJobBackInTheQueue) {
    start_server(1);
    auto res = post_json("/v1/runs", long_run());
    ASSERT_TRUE(res);
    ASSERT_EQ(res->status, 202);
    const long id = json::parse(res->body)["id"];
    ASSERT_TRUE(wait_run(id, "running", 30));
    stop_server();
    const auto opened = service::open_store(db());  // either backend
    service::Store& store = *opened;
    const auto row = store.get_run(id);
    ASSERT_TRUE(row);
    EXPECT_EQ(row->status, service::RunStatus::queued);
    EXPECT_EQ(row->attempts, 0);
}

}  // namespace
}  // namespace snowdem::test
