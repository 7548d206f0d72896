// GET /v1/studies, POST /v1/studies/{id}:cancel, DELETE of studies and runs, over HTTP.
#include "server_fixture.h"

namespace snowdem::test {
namespace {

using nlohmann::json;

class StudyAdminApi : public ServerTest {
protected:
    long submit_study(const std::string& name, int boards = 1) {
        json body = tiny_study(boards);
        body["name"] = name;
        auto res = post_json("/v1/studies", body);
        if (!res || res->status != 202) {
            ADD_FAILURE() << "POST /v1/studies: " << (res ? res->body : "no response");
            return 0;
        }
        return json::parse(res->body)["id"].get<long>();
    }
    int status_of(httplib::Result res) { return res ? res->status : -1; }
};

TEST_F(StudyAdminApi, ListPagesWithTokensAndCountsRuns) {
    start_server(0);
    const long a = submit_study("Alpha", 2), b = submit_study("beta"), c = submit_study("alphabet");
    json page = get_json("/v1/studies?page_size=2");
    ASSERT_EQ(page["studies"].size(), 2u);
    EXPECT_EQ(page["studies"][0]["id"], c);  // newest first
    EXPECT_EQ(page["studies"][1]["id"], b);
    ASSERT_TRUE(page["next_page_token"].is_string());
    json rest = get_json("/v1/studies?page_size=2&page_token=" + page["next_page_token"].get<std::string>());
    ASSERT_EQ(rest["studies"].size(), 1u);
    const json& alpha = rest["studies"][0];
    EXPECT_EQ(alpha["id"], a);
    EXPECT_EQ(alpha["name"], "Alpha");
    EXPECT_EQ(alpha["status"], "queued");
    EXPECT_EQ(alpha["runs"]["total"], 2);
    EXPECT_EQ(alpha["runs"]["queued"], 2);
    EXPECT_EQ(alpha["links"]["self"], "/v1/studies/" + std::to_string(a));
    EXPECT_TRUE(alpha["created_at"].is_string());
    EXPECT_TRUE(rest["next_page_token"].is_null());
    // a token is bound to the filters it was made for
    EXPECT_EQ(status_of(http().Get(("/v1/studies?page_size=2&sort=name&page_token=" +
                                    page["next_page_token"].get<std::string>()).c_str())), 400);
}

TEST_F(StudyAdminApi, ListFiltersByNameAndStatusAndRefusesBadValues) {
    start_server(0);
    submit_study("Alpha");
    const long b = submit_study("beta");
    submit_study("alphabet");
    const json named = get_json("/v1/studies?name=ALPHA&sort=name");
    ASSERT_EQ(named["studies"].size(), 2u);
    EXPECT_EQ(named["studies"][0]["name"], "Alpha");
    EXPECT_EQ(named["studies"][1]["name"], "alphabet");
    ASSERT_EQ(status_of(http().Post(("/v1/studies/" + std::to_string(b) + ":cancel").c_str(), "", "application/json")), 200);
    const json cancelled = get_json("/v1/studies?status=cancelled");
    ASSERT_EQ(cancelled["studies"].size(), 1u);
    EXPECT_EQ(cancelled["studies"][0]["id"], b);
    auto bad_sort = http().Get("/v1/studies?sort=size");
    ASSERT_TRUE(bad_sort);
    EXPECT_EQ(bad_sort->status, 400);
    EXPECT_NE(bad_sort->body.find("\"sort\""), std::string::npos) << bad_sort->body;
    EXPECT_EQ(status_of(http().Get("/v1/studies?status=done")), 400);
}

TEST_F(StudyAdminApi, CancelAnswersTheStudyViewWithEveryQueuedRunCancelled) {
    start_server(0);
    const long id = submit_study("s", 3);
    auto res = http().Post(("/v1/studies/" + std::to_string(id) + ":cancel").c_str(), "", "application/json");
    ASSERT_TRUE(res);
    ASSERT_EQ(res->status, 200) << res->body;
    const json view = json::parse(res->body);
    EXPECT_EQ(view["id"], id);
    EXPECT_EQ(view["status"], "cancelled");
    ASSERT_EQ(view["runs"].size(), 3u);
    for (const auto& r : view["runs"]) EXPECT_EQ(r["status"], "cancelled");
    EXPECT_EQ(status_of(http().Post("/v1/studies/999:cancel", "", "application/json")), 404);
}

TEST_F(StudyAdminApi, DeleteAnswers204ThenTheStudyAndItsRunsAre404) {
    start_server(0);
    const long id = submit_study("s", 2);
    const long other = submit_study("kept");
    const json view = get_json("/v1/studies/" + std::to_string(id));
    const long run = view["run_ids"][0].get<long>();
    EXPECT_EQ(status_of(http().Delete(("/v1/studies/" + std::to_string(id)).c_str())), 204);
    EXPECT_EQ(status_of(http().Get(("/v1/studies/" + std::to_string(id)).c_str())), 404);
    EXPECT_EQ(status_of(http().Get(("/v1/runs/" + std::to_string(run)).c_str())), 404);
    EXPECT_EQ(status_of(http().Delete(("/v1/studies/" + std::to_string(id)).c_str())), 404);
    EXPECT_EQ(count_rows(db(), "runs"), 1);
    EXPECT_EQ(get_json("/v1/studies")["studies"][0]["id"], other);
}

TEST_F(StudyAdminApi, DeletingARunningRunStopsItAndLeavesNothing) {
    start_server(1);
    auto res = post_json("/v1/runs", long_run());
    ASSERT_TRUE(res);
    ASSERT_EQ(res->status, 202);
    const long id = json::parse(res->body)["id"];
    ASSERT_TRUE(wait_run(id, "running", 30));
    EXPECT_EQ(status_of(http().Delete(("/v1/runs/" + std::to_string(id)).c_str())), 204);
    EXPECT_EQ(status_of(http().Get(("/v1/runs/" + std::to_string(id)).c_str())), 404);
    // the worker finds its lease gone, drops the run and takes the next one
    auto next = post_json("/v1/runs", tiny_run());
    ASSERT_TRUE(next);
    ASSERT_EQ(next->status, 202);
    const long next_id = json::parse(next->body)["id"];
    ASSERT_TRUE(wait_run(next_id, "succeeded", 60));
    for (const char* table : {"samples", "summaries", "frames", "attempts"})
        EXPECT_EQ(count_rows(db(), table, "run_id = " + std::to_string(id)), 0) << table;
    EXPECT_EQ(count_rows(db(), "runs"), 1);
}

TEST_F(StudyAdminApi, CancelAndDeleteNeedTheToken) {
    auto options = test_serve_options(db(), 0);
    options.token = "tok";
    start_server(options);
    const httplib::Headers auth = {{"Authorization", "Bearer tok"}};
    json body = tiny_study(1);
    auto made = post_json("/v1/studies", body, auth);
    ASSERT_TRUE(made);
    ASSERT_EQ(made->status, 202);
    const std::string path = "/v1/studies/" + std::to_string(json::parse(made->body)["id"].get<long>());
    EXPECT_EQ(status_of(http().Post((path + ":cancel").c_str(), "", "application/json")), 401);
    EXPECT_EQ(status_of(http().Delete(path.c_str())), 401);
    EXPECT_EQ(status_of(http().Delete(path.c_str(), auth)), 204);
}

}  // namespace
}  // namespace snowdem::test
