// GET /v1/studies/{id}/events: a study's progress as server-sent events. The
// stream reads the store every ctx.event_poll_s and sends what changed:
//   event: progress  every run's status, progress, phase and ETA, and the study's
//   event: status    a run or the study changed state
//   event: done      no run is queued or running; the stream ends
// a comment every 15 s keeps proxies from closing a quiet stream.
#include "service/api/study_events.h"

#include "service/api/handler_support.h"
#include "service/api/json_views.h"
#include "service/api/problem.h"
#include "service/common/clock.h"
#include "service/common/log.h"

#include <algorithm>
#include <chrono>
#include <map>
#include <thread>

namespace snowdem::service {

using nlohmann::json;

namespace {

constexpr double kKeepAliveS = 15.0;

std::string event(const std::string& name, const json& data) {
    return "event: " + name + "\ndata: " + data.dump() + "\n\n";
}

/// Seconds a running run still needs: its elapsed time scaled by what is left.
std::optional<double> run_eta_s(const RunRow& r, double now_s) {
    if (r.status != RunStatus::running || !r.started_at || r.progress <= 0.01) return std::nullopt;
    return (now_s - *r.started_at) * (1 - r.progress) / r.progress;
}

/// The study's runs and an ETA: the work left (running runs' ETAs, and each queued
/// run at the mean run time seen so far) shared among the runs running now.
json snapshot(const StudyRow& study, const std::vector<RunRow>& rows, double now_s) {
    json runs = json::array();
    double left_s = 0, seen_s = 0;
    int seen = 0, queued = 0;
    bool known = true;
    for (const RunRow& r : rows) {
        const auto eta = run_eta_s(r, now_s);
        if (r.status == RunStatus::succeeded && r.started_at && r.finished_at) seen_s += *r.finished_at - *r.started_at, ++seen;
        if (r.status == RunStatus::running && eta) seen_s += now_s - *r.started_at + *eta, ++seen;
        if (r.status == RunStatus::running) eta ? void(left_s += *eta) : void(known = false);
        if (r.status == RunStatus::queued) ++queued;
        runs.push_back({{"id", r.id}, {"board", r.board_name}, {"bed_index", r.bed_index + 1},
                        {"status", to_string(r.status)}, {"progress", r.progress},
                        {"phase", r.phase ? json(*r.phase) : json(nullptr)},
                        {"eta_s", eta ? json(*eta) : json(nullptr)}});
    }
    const StatusCounts c = count_runs(rows);
    json eta = nullptr;
    if (c.queued + c.running == 0) eta = 0.0;
    else if (known && (queued == 0 || seen > 0))
        eta = (left_s + queued * (seen ? seen_s / seen : 0.0)) / std::max(1L, c.running);
    return {{"id", study.id}, {"status", std::string(study_status(c))}, {"complete", c.queued + c.running == 0},
            {"succeeded", c.succeeded}, {"eta_s", eta}, {"runs", runs}};
}

/// Sleeps `s` seconds in short steps; false if the server began to stop.
bool pause(double s, const std::function<bool()>& stopping) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(s);
    while (std::chrono::steady_clock::now() < end) {
        if (stopping()) return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return !stopping();
}

/// Holds one of the open streams; gives it back when the stream ends.
struct StreamSlot {
    std::shared_ptr<std::atomic<int>> open;
    explicit StreamSlot(std::shared_ptr<std::atomic<int>> o) : open(std::move(o)) {}
    ~StreamSlot() { --*open; }
    StreamSlot(const StreamSlot&) = delete;
    StreamSlot& operator=(const StreamSlot&) = delete;
};

}  // namespace

ApiResponse study_events(ServiceContext& ctx, const ApiRequest& req) {
    if (auto r = reject_unknown_query(req, {})) return *r;
    const auto id = parse_id(req.path_params.at(0));
    if (!id) return not_found("study '" + req.path_params.at(0) + "'");
    if (!ctx.stores->acquire()->get_study(*id)) return not_found("study " + std::to_string(*id));
    if (++*ctx.event_streams > ctx.limits.max_event_streams) {
        --*ctx.event_streams;
        ApiResponse r = problem(503, "too-many-streams", "Service Unavailable",
                                "the server holds its most event streams (" + std::to_string(ctx.limits.max_event_streams) +
                                    "); poll GET /v1/studies/{id} or retry later");
        r.headers.emplace_back("Retry-After", std::to_string(ctx.limits.retry_after_s));
        return r;
    }
    ApiResponse r;
    r.content_type = "text/event-stream";
    r.headers = {{"Cache-Control", "no-cache"}, {"X-Accel-Buffering", "no"}};
    auto slot = std::make_shared<StreamSlot>(ctx.event_streams);
    r.stream = [stores = ctx.stores, poll_s = ctx.event_poll_s, study_id = *id, slot](const BodyWriter& write,
                                                                                      const std::function<bool()>& stopping) {
        if (!write("retry: 2000\n\n")) return;
        std::string last_progress;
        std::map<std::int64_t, std::string> last_status;
        std::string last_study_status;
        double quiet_s = 0;
        while (!stopping()) {
            json now;
            try {
                auto store = stores->acquire();
                const auto study = store->get_study(study_id);
                if (!study) {
                    write(event("status", {{"id", study_id}, {"status", "deleted"}}));
                    return;
                }
                now = snapshot(*study, store->study_runs(study_id), unix_now_s());
            } catch (const std::exception& e) {
                // outside the dispatcher's handlers: the store away (StoreUnavailable) or failing
                // ends the stream here, and the client reconnects after `retry`
                log_line("http", "events of study " + std::to_string(study_id) + ": " + e.what());
                return;
            }
            std::string out;
            for (const auto& run : now["runs"]) {
                const std::string s = run["status"].get<std::string>();
                auto& before = last_status[run["id"].get<std::int64_t>()];
                if (before != s) out += event("status", {{"run_id", run["id"]}, {"status", s}, {"previous", before.empty() ? json(nullptr) : json(before)}});
                before = s;
            }
            if (now["status"] != last_study_status) {
                out += event("status", {{"id", study_id}, {"status", now["status"]}});
                last_study_status = now["status"].get<std::string>();
            }
            const std::string progress = now.dump();
            if (progress != last_progress) out += event("progress", now), last_progress = progress;
            if (now["complete"].get<bool>()) out += event("done", {{"id", study_id}, {"status", now["status"]}});
            if (out.empty() && quiet_s >= kKeepAliveS) out = ": keep-alive\n\n";
            if (!out.empty()) {
                if (!write(out)) return;
                quiet_s = 0;
            }
            if (now["complete"].get<bool>()) return;
            if (!pause(poll_s, stopping)) return;
            quiet_s += poll_s;
        }
    };
    return r;
}

}  // namespace snowdem::service
