// Reading back: pagination, results formats, restart, frames, ops routes, OpenAPI.
#include "service/api/routes.h"
#include "server_fixture.h"

#include <regex>
#include <set>

namespace snowdem::test {
namespace {

using nlohmann::json;

class QueryTest : public ServerTest {};

TEST_F(QueryTest, PaginationVisitsEveryRunOnceWithOpaqueTokens) {
    start_server(0);
    for (int i = 0; i < 5; ++i) {
        auto res = post_json("/v1/runs", tiny_run(0.05, "b" + std::to_string(i)));
        ASSERT_TRUE(res);
        ASSERT_EQ(res->status, 202);
    }
    std::vector<long> ids;
    std::string token;
    int pages = 0;
    do {
        std::string path = "/v1/runs?page_size=2";
        if (!token.empty()) path += "&page_token=" + token;
        const json page = get_json(path);
        ASSERT_TRUE(page.contains("runs"));
        EXPECT_LE(page["runs"].size(), 2u);
        for (const auto& r : page["runs"]) ids.push_back(r["id"]);
        token = page["next_page_token"].is_string() ? page["next_page_token"].get<std::string>() : "";
        ++pages;
    } while (!token.empty() && pages < 10);
    EXPECT_EQ(pages, 3);
    EXPECT_EQ(ids, (std::vector<long>{1, 2, 3, 4, 5}));

    const json queued = get_json("/v1/runs?status=queued&page_size=100");
    EXPECT_EQ(queued["runs"].size(), 5u);
    const json none = get_json("/v1/runs?status=succeeded");
    EXPECT_EQ(none["runs"].size(), 0u);
    EXPECT_TRUE(none["next_page_token"].is_null());

    for (const char* bad : {"/v1/runs?page_size=0", "/v1/runs?page_size=101", "/v1/runs?page_size=x",
                            "/v1/runs?page_token=garbage!", "/v1/runs?status=done", "/v1/runs?study_id=-1"}) {
        auto res = http().Get(bad);
        ASSERT_TRUE(res) << bad;
        EXPECT_EQ(res->status, 400) << bad;
        EXPECT_EQ(res->get_header_value("Content-Type"), "application/problem+json") << bad;
    }
    // a token made for one filter is refused with another
    const json first = get_json("/v1/runs?page_size=2");
    auto mixed = http().Get(("/v1/runs?status=queued&page_token=" + first["next_page_token"].get<std::string>()).c_str());
    ASSERT_TRUE(mixed);
    EXPECT_EQ(mixed->status, 400);
}

TEST_F(QueryTest, StudyFilterListsOnlyItsRuns) {
    start_server(0);
    auto a = post_json("/v1/studies", tiny_study(3));
    auto b = post_json("/v1/studies", tiny_study(2));
    ASSERT_TRUE(a && b);
    ASSERT_EQ(a->status, 202);
    ASSERT_EQ(b->status, 202);
    const json runs = get_json("/v1/runs?study_id=2");
    ASSERT_EQ(runs["runs"].size(), 2u);
    for (const auto& r : runs["runs"]) EXPECT_EQ(r["study_id"], 2);
}

TEST_F(QueryTest, UnknownQueryParametersAre400NamingEach) {
    start_server(0);
    auto res = http().Get("/v1/runs?board=R5&status=queued&colour=red");
    ASSERT_TRUE(res);
    EXPECT_EQ(res->status, 400);
    EXPECT_EQ(res->get_header_value("Content-Type"), "application/problem+json");
    const json p = json::parse(res->body);
    EXPECT_EQ(p["type"], "https://snowdem.dev/problems/bad-parameter");
    std::set<std::string> named;
    for (const auto& e : p["errors"]) named.insert(e["parameter"].get<std::string>());
    EXPECT_EQ(named, (std::set<std::string>{"board", "colour"}));
    EXPECT_NE(p["detail"].get<std::string>().find("'board'"), std::string::npos) << p["detail"];
    // every known parameter passes
    EXPECT_EQ(get_json("/v1/runs?status=queued&study_id=1&page_size=5")["runs"].size(), 0u);
}

TEST_F(QueryTest, BedsCountFromOneAsInTheCliOutputs) {
    start_server(0);
    json study = tiny_study(2);
    study["bed_count"] = 2;
    auto res = post_json("/v1/studies", study);
    ASSERT_TRUE(res);
    ASSERT_EQ(res->status, 202) << res->body;
    const json view = get_json("/v1/studies/1");
    ASSERT_EQ(view["runs"].size(), 4u);
    std::multiset<int> beds;
    for (const auto& r : view["runs"]) beds.insert(r["bed_index"].get<int>());
    EXPECT_EQ(beds, (std::multiset<int>{1, 1, 2, 2}));
    const json listed = get_json("/v1/runs?study_id=1");  // held: a loop over a temporary's member dangles
    for (const auto& r : listed["runs"]) {
        EXPECT_GE(r["bed_index"].get<int>(), 1);
        EXPECT_LE(r["bed_index"].get<int>(), 2);
    }
    auto text = http().Get("/v1/studies/1", {{"Accept", "text/plain"}});
    ASSERT_TRUE(text);
    EXPECT_NE(text->body.find("bed 2"), std::string::npos) << text->body;
    EXPECT_EQ(text->body.find("bed 0"), std::string::npos) << text->body;
}

TEST_F(QueryTest, ResultsOfAnUnfinishedRunAre409AndUnknownIdsAre404) {
    start_server(0);
    auto res = post_json("/v1/runs", tiny_run());
    ASSERT_TRUE(res);
    ASSERT_EQ(res->status, 202);
    for (const char* path : {"/v1/runs/1/timeseries", "/v1/runs/1/averages"}) {
        auto r = http().Get(path);
        ASSERT_TRUE(r);
        EXPECT_EQ(r->status, 409) << path;
    }
    for (const char* path : {"/v1/runs/2", "/v1/runs/abc", "/v1/runs/0", "/v1/runs/99999999999999999999",
                             "/v1/runs/2/timeseries", "/v1/studies/7", "/v1/runs/1/frames/0.png",
                             "/v1/runs/1/frames/..%2f..%2fetc.png", "/v1/runs/1/frames/-1.png",
                             "/v1/runs/1/frames/007.png"}) {
        auto r = http().Get(path);
        ASSERT_TRUE(r) << path;
        EXPECT_EQ(r->status, 404) << path;
        EXPECT_EQ(r->get_header_value("Content-Type"), "application/problem+json") << path;
    }
    auto frames = get_json("/v1/runs/1/frames");
    EXPECT_TRUE(frames["frames"].is_array());
    auto wrong_accept = http().Get("/v1/runs/1/timeseries", {{"Accept", "image/png"}});
    ASSERT_TRUE(wrong_accept);
    EXPECT_EQ(wrong_accept->status, 406);
}

TEST_F(QueryTest, EverythingIsStillListedAfterARestart) {
    start_server(1);
    auto study = post_json("/v1/studies", tiny_study(2));
    ASSERT_TRUE(study);
    ASSERT_EQ(study->status, 202);
    const json ids = json::parse(study->body)["run_ids"];
    for (const auto& id : ids) ASSERT_TRUE(wait_run(id.get<long>(), "succeeded"));
    const json before = get_json("/v1/runs/" + std::to_string(ids[0].get<long>()) + "/timeseries");
    stop_server();

    start_server(test_serve_options(db(), 0));
    const json runs = get_json("/v1/runs");
    ASSERT_EQ(runs["runs"].size(), 2u);
    for (const auto& r : runs["runs"]) EXPECT_EQ(r["status"], "succeeded");
    const json view = get_json("/v1/studies/1");
    EXPECT_EQ(view["status"], "succeeded");
    EXPECT_EQ(view["table"].size(), 2u);
    EXPECT_EQ(get_json("/v1/runs/" + std::to_string(ids[0].get<long>()) + "/timeseries"), before);
    EXPECT_TRUE(get_json("/v1/runs/1")["summary"].is_object());
}

TEST_F(QueryTest, HealthReadinessAndMetricsAnswer) {
    start_server(1);
    const json health = get_json("/healthz");
    EXPECT_EQ(health["status"], "ok");
    const json ready = get_json("/readyz");
    EXPECT_EQ(ready["status"], "ready");
    auto metrics = http().Get("/metrics");
    ASSERT_TRUE(metrics);
    ASSERT_EQ(metrics->status, 200);
    for (const char* name : {"snowdem_jobs{status=\"queued\"}", "snowdem_queue_depth", "snowdem_job_seconds_count",
                             "snowdem_particle_steps_per_second", "snowdem_http_requests_total"})
        EXPECT_NE(metrics->body.find(name), std::string::npos) << name;
}

// Every path and method of the OpenAPI document is served: nothing answers 5xx,
// and no 404 says "no route".
TEST_F(QueryTest, EveryOpenApiRouteAnswers) {
    start_server(0);
    auto seed = post_json("/v1/studies", tiny_study(1));
    ASSERT_TRUE(seed);
    ASSERT_EQ(seed->status, 202);
    const json doc = get_json("/openapi.json");
    ASSERT_EQ(doc["openapi"], "3.1.0");
    ASSERT_TRUE(doc["paths"].is_object());
    int checked = 0;
    for (const auto& [path, item] : doc["paths"].items()) {
        const std::string concrete = std::regex_replace(path, std::regex("\\{[a-z_]+\\}"), "1");
        for (const auto& [method, op] : item.items()) {
            // a delete names a missing id: the seeded run must stay for the paths after it
            httplib::Result res = method == "get"      ? http().Get(concrete.c_str())
                                  : method == "delete" ? http().Delete(std::regex_replace(path, std::regex("\\{[a-z_]+\\}"), "999999").c_str())
                                  : method == "put"    ? http().Put(concrete.c_str(), tiny_run().dump(), "application/json")
                                                       : http().Post(concrete.c_str(), tiny_run().dump(), "application/json");
            ASSERT_TRUE(res) << method << " " << concrete;
            EXPECT_LT(res->status, 500) << method << " " << concrete << ": " << res->body;
            if (res->status == 404) {
                EXPECT_EQ(res->body.find("no-route"), std::string::npos) << concrete;
            }
            EXPECT_TRUE(op["responses"].contains(std::to_string(res->status)))
                << method << " " << concrete << " answered " << res->status << ", not documented";
            ++checked;
        }
    }
    // the document lists exactly the served routes
    service::ServiceContext ctx;
    std::set<std::string> served, documented;
    for (const auto& r : service::all_routes(ctx)) served.insert(r.method + " " + r.path_template);
    for (const auto& [path, item] : doc["paths"].items())
        for (const auto& [method, op] : item.items()) {
            std::string upper = method;
            for (char& ch : upper) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
            documented.insert(upper + " " + path);
        }
    EXPECT_EQ(documented, served);
    EXPECT_EQ(checked, static_cast<int>(served.size()));
}

}  // namespace
}  // namespace snowdem::test
