#include "service/api/handler_support.h"

#include "service/api/problem.h"
#include "service/api/submission.h"

#include <charconv>

namespace snowdem::service {

using nlohmann::json;

std::optional<std::int64_t> parse_id(const std::string& text) {
    if (text.empty() || text.size() > 18 || text[0] < '1' || text[0] > '9') return std::nullopt;
    std::int64_t v = 0;
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || ptr != text.data() + text.size()) return std::nullopt;
    return v;
}

ApiResponse not_found(const std::string& what) {
    return problem(404, "not-found", "Not Found", what + " does not exist");
}

ApiResponse bad_parameter(const std::string& name, const std::string& message) {
    return problem(400, "bad-parameter", "Bad Request", name + ": " + message,
                   json::array({{{"parameter", name}, {"message", message}}}));
}

std::variant<int, ApiResponse> page_size(const ServiceContext& ctx, const ApiRequest& req) {
    const auto s = req.query_param("page_size");
    if (!s || s->empty()) return ctx.limits.default_page_size;
    const auto n = parse_id(*s);
    if (!n || *n > ctx.limits.max_page_size)
        return bad_parameter("page_size", "'" + *s + "' must be an integer from 1 to " + std::to_string(ctx.limits.max_page_size));
    return static_cast<int>(*n);
}

std::optional<ApiResponse> reject_unknown_query(const ApiRequest& req, std::initializer_list<std::string_view> known) {
    std::string names, allowed;
    json errors = json::array();
    for (std::string_view k : known) allowed += (allowed.empty() ? "" : ", ") + std::string(k);
    for (auto it = req.query.begin(); it != req.query.end(); it = req.query.upper_bound(it->first)) {
        bool ok = false;
        for (std::string_view k : known) ok = ok || it->first == k;
        if (ok) continue;
        names += (names.empty() ? "'" : ", '") + it->first + "'";
        errors.push_back({{"parameter", it->first},
                          {"message", "not a parameter of this route" + (allowed.empty() ? "" : " (" + allowed + ")")}});
    }
    if (errors.empty()) return std::nullopt;
    return problem(400, "bad-parameter", "Bad Request",
                   "unknown query parameter(s) " + names + "; this route takes " + (allowed.empty() ? "none" : allowed),
                   errors);
}

std::optional<ApiResponse> require_json_body(const ApiRequest& req) {
    const std::string type = req.header("content-type").value_or("");
    const std::string media = type.substr(0, type.find(';'));
    std::string lower;
    for (char c : media)
        if (c != ' ' && c != '\t') lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (lower == "application/json") return std::nullopt;
    return problem(415, "unsupported-media-type", "Unsupported Media Type",
                   "the body must be sent with Content-Type: application/json (got '" + type + "')");
}

std::optional<Format> negotiate(const ApiRequest& req, Format alternative) {
    const auto accept = req.header("accept");
    if (!accept || accept->empty()) return Format::json;
    const std::string alt = alternative == Format::csv ? "text/csv" : "text/plain";
    // First listed acceptable type wins (q-values are not weighed).
    std::size_t pos = 0;
    while (pos <= accept->size()) {
        std::size_t end = accept->find(',', pos);
        if (end == std::string::npos) end = accept->size();
        std::string item = accept->substr(pos, end - pos);
        item = item.substr(0, item.find(';'));
        item.erase(0, item.find_first_not_of(" \t"));
        item.erase(item.find_last_not_of(" \t") + 1);
        if (item == "application/json" || item == "application/*" || item == "*/*") return Format::json;
        if (item == alt || item == "text/*") return alternative;
        pos = end + 1;
    }
    return std::nullopt;
}

ApiResponse not_acceptable(const std::string& offered) {
    return problem(406, "not-acceptable", "Not Acceptable", "this resource is offered as " + offered);
}

namespace {

std::optional<ApiResponse> check_idempotency_key(const std::optional<std::string>& key) {
    if (!key) return std::nullopt;
    bool printable = !key->empty() && key->size() <= 255;
    for (unsigned char c : *key) printable = printable && c >= 0x21 && c <= 0x7e;
    if (printable) return std::nullopt;
    return problem(400, "bad-idempotency-key", "Bad Request",
                   "Idempotency-Key must be 1 to 255 printable ASCII characters without spaces");
}

}  // namespace

ApiResponse submit(ServiceContext& ctx, const ApiRequest& req, bool study) {
    if (auto r = require_json_body(req)) return *r;
    const auto key = req.header("idempotency-key");
    if (auto r = check_idempotency_key(key)) return *r;
    PreparedSubmission prepared = study ? prepare_study(req.body, ctx.limits) : prepare_run(req.body, ctx.limits);
    if (prepared.rejection) return *prepared.rejection;

    Submission s;
    s.route = study ? "POST /v1/studies" : "POST /v1/runs";
    s.idempotency_key = key;
    s.request_json = prepared.request_json;
    s.study = prepared.study;
    s.runs = prepared.runs;
    s.max_attempts = ctx.limits.max_attempts;
    s.max_queued = ctx.limits.max_queued;
    s.respond = [study](std::int64_t study_id, const std::vector<std::int64_t>& run_ids) {
        StoredResponse r;
        r.status = 202;
        json body;
        if (study) {
            const std::string self = "/v1/studies/" + std::to_string(study_id);
            body = {{"id", study_id}, {"status", "queued"}, {"run_ids", run_ids},
                    {"links", {{"self", self}, {"runs", "/v1/runs?study_id=" + std::to_string(study_id)}}}};
            r.location = self;
        } else {
            const std::string self = "/v1/runs/" + std::to_string(run_ids.at(0));
            body = {{"id", run_ids.at(0)}, {"status", "queued"},
                    {"links", {{"self", self}, {"cancel", self + ":cancel"}, {"timeseries", self + "/timeseries"},
                               {"averages", self + "/averages"}}}};
            r.location = self;
        }
        r.body = body.dump(2) + "\n";
        return r;
    };
    SubmitOutcome out = ctx.stores->acquire()->submit(s);
    switch (out.kind) {
        case SubmitOutcome::Kind::key_conflict:
            return problem(422, "idempotency-key-reused", "Idempotency-Key reused with another request",
                           "the Idempotency-Key '" + *key + "' was used for a different body or route; "
                           "use a new key for a new request");
        case SubmitOutcome::Kind::queue_full: {
            ApiResponse r = problem(429, "queue-full", "Too Many Requests",
                                    "the queue holds " + std::to_string(out.queued) + " runs; this request adds " +
                                        std::to_string(s.runs.size()) + ", above the bound of " +
                                        std::to_string(ctx.limits.max_queued) + "; retry later");
            r.headers.emplace_back("Retry-After", std::to_string(ctx.limits.retry_after_s));
            return r;
        }
        case SubmitOutcome::Kind::created:
        case SubmitOutcome::Kind::replayed:
            break;
    }
    if (out.kind == SubmitOutcome::Kind::created) ctx.on_enqueued();
    ApiResponse r;
    r.status = out.response.status;
    r.body = out.response.body;
    if (!out.response.location.empty()) r.headers.emplace_back("Location", out.response.location);
    if (out.kind == SubmitOutcome::Kind::replayed) r.headers.emplace_back("Idempotent-Replayed", "true");
    return r;
}

}  // namespace snowdem::service
