// What the service refuses: bad bodies, limits, a full queue, missing tokens.
// Each refusal is a 4xx problem+json and writes nothing.
#include "service/api/auth.h"
#include "server_fixture.h"

#include <fstream>

namespace snowdem::test {
namespace {

using nlohmann::json;

class GuardTest : public ServerTest {
protected:
    /// POSTs raw text and expects `status` with problem+json and no row written.
    void expect_refused(const std::string& path, const std::string& body, int status, const std::string& pointer = "",
                        const std::string& content_type = "application/json") {
        SCOPED_TRACE(path + " " + body.substr(0, 120));
        const long runs = count_rows(db(), "runs"), studies = count_rows(db(), "studies");
        auto res = http().Post(path.c_str(), body, content_type.c_str());
        ASSERT_TRUE(res);
        EXPECT_EQ(res->status, status) << res->body;
        EXPECT_EQ(res->get_header_value("Content-Type"), "application/problem+json");
        const json p = json::parse(res->body, nullptr, false);
        ASSERT_FALSE(p.is_discarded()) << res->body;
        EXPECT_EQ(p["status"], status);
        EXPECT_TRUE(p["type"].is_string());
        EXPECT_TRUE(p["title"].is_string());
        if (!pointer.empty()) {
            bool named = false;
            for (const auto& e : p["errors"]) named = named || e["pointer"].get<std::string>().rfind(pointer, 0) == 0;
            EXPECT_TRUE(named) << "no error names " << pointer << ": " << res->body;
        }
        EXPECT_EQ(count_rows(db(), "runs"), runs);
        EXPECT_EQ(count_rows(db(), "studies"), studies);
    }
};

TEST_F(GuardTest, MalformedWrongTypedUnknownAndOutOfRangeBodiesAreRefused) {
    start_server(0);
    expect_refused("/v1/studies", "{\"boards\": [", 400);
    expect_refused("/v1/studies", "", 400);
    expect_refused("/v1/runs", "not json", 400);
    expect_refused("/v1/studies", "[1, 2]", 422);

    json wrong_type = tiny_study();
    wrong_type["run"]["duration_s"] = "long";
    expect_refused("/v1/studies", wrong_type.dump(), 422, "/run/duration_s");

    json unknown = tiny_study();
    unknown["colour"] = "red";
    expect_refused("/v1/studies", unknown.dump(), 422, "/colour");

    json negative = tiny_study();
    negative["run"]["duration_s"] = -1.0;
    expect_refused("/v1/studies", negative.dump(), 422, "/run/duration_s");

    json unsweepable = tiny_study(0);
    unsweepable.erase("boards");
    unsweepable["sweep"] = {{"field", "run.skin_m"}, {"values", {0.001, 0.002}}, {"board", json::object()}};
    expect_refused("/v1/studies", unsweepable.dump(), 422, "/sweep/field");

    json run_unknown = tiny_run();
    run_unknown["extra"] = 1;
    expect_refused("/v1/runs", run_unknown.dump(), 422, "/extra");
    expect_refused("/v1/runs", json{{"scenario", json::object()}}.dump(), 422, "/board");
}

TEST_F(GuardTest, ServiceLimitsNameTheField) {
    auto options = test_serve_options(db(), 0);
    options.limits.max_duration_s = 1.0;
    options.limits.max_particles = 50'000;
    start_server(options);
    json long_run = tiny_study();
    long_run["run"]["duration_s"] = 2.0;
    expect_refused("/v1/studies", long_run.dump(), 422, "/run/duration_s");
    json long_value = tiny_study(0);  // a sweep's duration above the limit: named at its value
    long_value.erase("boards");
    long_value["sweep"] = {{"field", "run.duration_s"}, {"values", {0.1, 2.0}}, {"board", json::object()}};
    expect_refused("/v1/studies", long_value.dump(), 422, "/sweep/values/1");

    json huge_bed = tiny_study();
    huge_bed["bed"]["length_m"] = 10.0;
    huge_bed["bed"]["width_m"] = 5.0;
    huge_bed["bed"]["layers"] = 5;
    expect_refused("/v1/studies", huge_bed.dump(), 422, "/bed");

    expect_refused("/v1/studies", tiny_study(17).dump(), 422, "/boards");
    expect_refused("/v1/runs", json{{"board", tiny_study()["boards"][0]}, {"scenario", {{"bed_count", 2}}}}.dump(), 422,
                   "/scenario/bed_count");
    expect_refused("/v1/runs", tiny_run(2.0).dump(), 422, "/scenario/run/duration_s");
    json until_resolved = tiny_study();
    until_resolved["bed_count"] = 2;
    until_resolved["compare"] = {{"max_bed_count", options.limits.max_bed_count + 1}};
    expect_refused("/v1/studies", until_resolved.dump(), 422, "/compare/max_bed_count");
}

TEST_F(GuardTest, OversizedBodyIs413AndWrongContentTypeIs415) {
    start_server(0);
    json big = tiny_study();
    big["name"] = std::string(1100 * 1024, 'x');
    expect_refused("/v1/studies", big.dump(), 413);
    expect_refused("/v1/studies", tiny_study().dump(), 415, "", "text/plain");
    expect_refused("/v1/runs", tiny_run().dump(), 415, "", "application/x-www-form-urlencoded");
    auto res = http().Post("/v1/runs", {{"Idempotency-Key", std::string(300, 'k')}}, tiny_run().dump(), "application/json");
    ASSERT_TRUE(res);
    EXPECT_EQ(res->status, 400);
}

TEST_F(GuardTest, FullQueueAnswers429WithRetryAfter) {
    auto options = test_serve_options(db(), 0);
    options.limits.max_queued = 3;
    start_server(options);
    auto ok = post_json("/v1/studies", tiny_study(3));
    ASSERT_TRUE(ok);
    ASSERT_EQ(ok->status, 202);
    auto full = post_json("/v1/runs", tiny_run());
    ASSERT_TRUE(full);
    EXPECT_EQ(full->status, 429);
    EXPECT_FALSE(full->get_header_value("Retry-After").empty());
    EXPECT_EQ(full->get_header_value("Content-Type"), "application/problem+json");
    EXPECT_EQ(count_rows(db(), "runs"), 3);
}

TEST_F(GuardTest, WithATokenWritesNeedTheBearerAndReadsDoNot) {
    auto options = test_serve_options(db(), 0);
    options.token = "s3cret-token";
    start_server(options);
    expect_refused("/v1/runs", tiny_run().dump(), 401);
    auto wrong = post_json("/v1/runs", tiny_run(), {{"Authorization", "Bearer s3cret-tokeX"}});
    ASSERT_TRUE(wrong);
    EXPECT_EQ(wrong->status, 401);
    EXPECT_EQ(wrong->get_header_value("WWW-Authenticate"), "Bearer");
    auto basic = post_json("/v1/runs", tiny_run(), {{"Authorization", "Basic s3cret-token"}});
    ASSERT_TRUE(basic);
    EXPECT_EQ(basic->status, 401);
    auto good = post_json("/v1/runs", tiny_run(), {{"Authorization", "Bearer s3cret-token"}});
    ASSERT_TRUE(good);
    EXPECT_EQ(good->status, 202);
    auto cancel = http().Post("/v1/runs/1:cancel");
    ASSERT_TRUE(cancel);
    EXPECT_EQ(cancel->status, 401);
    auto read = http().Get("/v1/runs/1");
    ASSERT_TRUE(read);
    EXPECT_EQ(read->status, 200);
}

TEST_F(GuardTest, WithoutATokenWritesAreOpen) {
    start_server(0);
    auto res = post_json("/v1/runs", tiny_run());
    ASSERT_TRUE(res);
    EXPECT_EQ(res->status, 202);
}

TEST(Auth, NonLoopbackBindWithoutATokenIsRefused) {
    TempDir dir;
    auto options = test_serve_options(dir.file("a.db"), 0);
    options.host = "0.0.0.0";
    EXPECT_THROW(service::ServiceApp(options, service::JobRunner{}), std::invalid_argument);
    options.token = "t";
    EXPECT_NO_THROW(service::ServiceApp(options, service::JobRunner{}));
}

TEST(Auth, ServeCommandRefusesNonLoopbackWithoutToken) {
    TempDir dir;
    Child serve({"serve", "--listen", "0.0.0.0:0", "--db", dir.file("a.db"), "--workers", "0"});
    const auto rc = serve.wait(10);
    ASSERT_TRUE(rc);
    EXPECT_EQ(*rc, 2);
}

TEST(Auth, ConstantTimeCompareAndBearerParsing) {
    EXPECT_TRUE(service::constant_time_equal("abc", "abc"));
    EXPECT_FALSE(service::constant_time_equal("abc", "abd"));
    EXPECT_FALSE(service::constant_time_equal("abc", "abcd"));
    EXPECT_FALSE(service::constant_time_equal("", ""));
    EXPECT_TRUE(service::bearer_matches(std::string("bearer abc"), "abc"));
    EXPECT_FALSE(service::bearer_matches(std::nullopt, "abc"));
    EXPECT_TRUE(service::is_loopback_host("127.0.0.1"));
    EXPECT_TRUE(service::is_loopback_host("::1"));
    EXPECT_FALSE(service::is_loopback_host("0.0.0.0"));
    EXPECT_FALSE(service::is_loopback_host("127.0.0.1.evil.com"));
}

TEST(Auth, TokenFileIsTrimmedAndEmptyIsRefused) {
    TempDir dir;
    std::ofstream(dir.file("t")) << "  tok-1\n";
    EXPECT_EQ(service::read_token_file(dir.file("t")), "tok-1");
    std::ofstream(dir.file("e")) << "\n";
    EXPECT_THROW(service::read_token_file(dir.file("e")), std::runtime_error);
    EXPECT_THROW(service::read_token_file(dir.file("missing")), std::runtime_error);
}

}  // namespace
}  // namespace snowdem::test
