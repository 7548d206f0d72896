// serve's retention limits: a purge at start and then periodically deletes the
// studies whose runs all ended longer ago than the age limit, and the finished
// ones beyond the newest N.
#include "server_fixture.h"

namespace snowdem::test {
namespace {

using nlohmann::json;

class Retention : public ServerTest {
protected:
    int status(const httplib::Result& res) { return res ? res->status : -1; }
};

TEST_F(Retention, DeletesFinishedStudiesOnceOlderThanTheLimitAndKeepsQueuedOnes) {
    auto options = test_serve_options(db(), 0);
    options.retention.max_age_s = 0.3;
    options.retention.check_every_s = 0.05;
    start_server(options);
    auto first = post_json("/v1/studies", tiny_study());
    auto second = post_json("/v1/studies", tiny_study());
    ASSERT_EQ(status(first), 202);
    ASSERT_EQ(status(second), 202);
    const std::string ended = "/v1/studies/" + std::to_string(json::parse(first->body)["id"].get<long>());
    const std::string queued = "/v1/studies/" + std::to_string(json::parse(second->body)["id"].get<long>());
    ASSERT_EQ(status(http().Post((ended + ":cancel").c_str(), "", "application/json")), 200);
    EXPECT_EQ(status(http().Get(ended.c_str())), 200);  // ended just now: younger than the limit
    EXPECT_TRUE(wait_for([&] { return status(http().Get(ended.c_str())) == 404; }, 10.0));
    EXPECT_EQ(count_rows(db(), "runs", "study_id IS NOT NULL"), 1);
    EXPECT_EQ(status(http().Get(queued.c_str())), 200);  // never finished: kept
}

TEST_F(Retention, KeepsTheNewestStudiesByCountAndUnfinishedOlderOnes) {
    auto options = test_serve_options(db(), 0);
    options.retention.max_studies = 1;
    options.retention.check_every_s = 0.05;
    start_server(options);
    std::vector<std::string> studies;
    for (int k = 0; k < 3; ++k) {
        auto res = post_json("/v1/studies", tiny_study());
        ASSERT_EQ(status(res), 202);
        studies.push_back("/v1/studies/" + std::to_string(json::parse(res->body)["id"].get<long>()));
    }
    // no worker: all three stay queued, and a queued study is never deleted
    ASSERT_EQ(status(http().Post((studies[0] + ":cancel").c_str(), "", "application/json")), 200);
    EXPECT_TRUE(wait_for([&] { return status(http().Get(studies[0].c_str())) == 404; }, 10.0));
    EXPECT_EQ(status(http().Get(studies[1].c_str())), 200);  // older than the newest, but queued
    EXPECT_EQ(status(http().Get(studies[2].c_str())), 200);  // the newest
    ASSERT_EQ(status(http().Post((studies[2] + ":cancel").c_str(), "", "application/json")), 200);
    ASSERT_EQ(status(http().Post((studies[1] + ":cancel").c_str(), "", "application/json")), 200);
    EXPECT_TRUE(wait_for([&] { return status(http().Get(studies[1].c_str())) == 404; }, 10.0));
    EXPECT_EQ(status(http().Get(studies[2].c_str())), 200);  // finished, but the newest: kept
    EXPECT_EQ(count_rows(db(), "studies"), 1);
}

}  // namespace
}  // namespace snowdem::test
