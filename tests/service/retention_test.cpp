// serve's retention limit: a purge at start and then periodically deletes the
// studies whose runs all ended longer ago than the limit.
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

}  // namespace
}  // namespace snowdem::test
