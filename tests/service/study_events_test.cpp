// GET /v1/studies/{id}/events: a real stream from a real server while the
// study runs, parsed as a browser's EventSource would.
#include "server_fixture.h"

#include <atomic>
#include <chrono>
#include <map>
#include <thread>

namespace snowdem::test {
namespace {

using nlohmann::json;

class StudyEventsTest : public ServerTest {};

struct Event {
    std::string name;
    json data;
};

/// The events of one stream: "event:" and "data:" lines, each event ended by a blank line.
std::vector<Event> parse_events(const std::string& text) {
    std::vector<Event> events;
    Event e;
    std::size_t pos = 0;
    while (pos < text.size()) {
        std::size_t end = text.find('\n', pos);
        if (end == std::string::npos) break;
        const std::string line = text.substr(pos, end - pos);
        pos = end + 1;
        if (line.rfind("event: ", 0) == 0) e.name = line.substr(7);
        else if (line.rfind("data: ", 0) == 0) e.data = json::parse(line.substr(6));
        else if (line.empty() && !e.name.empty()) events.push_back(e), e = {};
    }
    return events;
}

TEST_F(StudyEventsTest, ProgressStatusChangesAndDoneArriveThenTheStreamEnds) {
    start_server(1);
    auto res = post_json("/v1/studies", tiny_study(2));
    ASSERT_TRUE(res);
    ASSERT_EQ(res->status, 202) << res->body;
    std::string body;
    httplib::Client client("127.0.0.1", app_->port());
    client.set_read_timeout(60, 0);
    auto stream = client.Get("/v1/studies/1/events", [&](const char* data, std::size_t n) {
        body.append(data, n);
        return true;
    });
    ASSERT_TRUE(stream);  // the stream ended by itself: the study finished
    EXPECT_EQ(stream->status, 200);
    EXPECT_EQ(stream->get_header_value("Content-Type"), "text/event-stream");
    const auto events = parse_events(body);
    ASSERT_FALSE(events.empty()) << body;
    EXPECT_EQ(events.back().name, "done");
    EXPECT_EQ(events.back().data["status"], "succeeded");

    // each run's status changes arrive in order, ending succeeded
    std::map<long, std::vector<std::string>> run_statuses;
    double last_progress_run1 = -1;
    int progress_events = 0;
    for (const auto& e : events) {
        if (e.name == "status" && e.data.contains("run_id"))
            run_statuses[e.data["run_id"].get<long>()].push_back(e.data["status"].get<std::string>());
        if (e.name == "progress") {
            ++progress_events;
            ASSERT_EQ(e.data["runs"].size(), 2u);
            const double p = e.data["runs"][0]["progress"].get<double>();
            EXPECT_GE(p, last_progress_run1) << "run 1's progress went back";
            last_progress_run1 = p;
            for (const auto& r : e.data["runs"]) {
                EXPECT_GE(r["bed_index"].get<int>(), 1);
                if (r["status"] == "running" && !r["eta_s"].is_null()) EXPECT_GE(r["eta_s"].get<double>(), 0);
            }
        }
    }
    EXPECT_GE(progress_events, 1);
    ASSERT_EQ(run_statuses.size(), 2u);
    for (const auto& [id, seen] : run_statuses) EXPECT_EQ(seen.back(), "succeeded") << "run " << id;
    EXPECT_DOUBLE_EQ(last_progress_run1, 1.0);
}

TEST_F(StudyEventsTest, AnOpenStreamDoesNotHoldTheServerWhenItStops) {
    start_server(0);  // no worker: the study stays queued and its stream open
    ASSERT_EQ(post_json("/v1/studies", tiny_study(1))->status, 202);
    std::string body;
    std::atomic<bool> got_progress{false};
    std::thread reader([&, port = app_->port()] {
        httplib::Client client("127.0.0.1", port);
        client.set_read_timeout(30, 0);
        client.Get("/v1/studies/1/events", [&](const char* data, std::size_t n) {
            body.append(data, n);
            if (body.find("event: progress") != std::string::npos) got_progress = true;
            return true;
        });
    });
    EXPECT_TRUE(wait_for([&] { return got_progress.load(); }, 10.0));
    const auto start = std::chrono::steady_clock::now();
    stop_server();
    const double stop_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    reader.join();
    // the stream checks for the stop every 50 ms; the bound leaves room for a loaded machine
    EXPECT_LT(stop_s, 5.0);
    EXPECT_EQ(body.find("event: done"), std::string::npos) << body;
}

TEST_F(StudyEventsTest, UnknownStudyIs404AndAQueryParameterIs400) {
    start_server(0);
    auto missing = http().Get("/v1/studies/7/events");
    ASSERT_TRUE(missing);
    EXPECT_EQ(missing->status, 404);
    ASSERT_EQ(post_json("/v1/studies", tiny_study(1))->status, 202);
    auto bad = http().Get("/v1/studies/1/events?since=3");
    ASSERT_TRUE(bad);
    EXPECT_EQ(bad->status, 400);
    EXPECT_NE(bad->body.find("since"), std::string::npos) << bad->body;
}

}  // namespace
}  // namespace snowdem::test
