// A table of hostile HTTP requests against a real server on a loopback port,
// sent as raw bytes over a socket (no client library cleans them up). Each one
// must get a 4xx application/problem+json whose body names the same status;
// no row may be written; /healthz must answer after each.
#include "harden_support.h"
#include "server_fixture.h"

#include <algorithm>

namespace snowdem::test {
namespace {

using nlohmann::json;

constexpr const char* kToken = "hardening-token-0123456789abcdef";

struct Hostile {
    std::string name;
    std::string request;  ///< the raw bytes sent
    int expected = 0;     ///< the exact status wanted; 0 = any 4xx
};

struct Parts {
    std::string method = "POST";
    std::string target = "/v1/runs";
    std::string body;
    std::string content_type = "application/json";  ///< "" = no Content-Type header
    std::string authorization = std::string("Bearer ") + kToken;  ///< "" = none
    std::string extra_headers;  ///< raw "Name: value\r\n" lines
    bool content_length = true;
};

std::string build(const Parts& p) {
    std::string r = p.method + " " + p.target + " HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n";
    if (!p.authorization.empty()) r += "Authorization: " + p.authorization + "\r\n";
    if (!p.content_type.empty()) r += "Content-Type: " + p.content_type + "\r\n";
    if (p.content_length && (p.method == "POST" || !p.body.empty()))
        r += "Content-Length: " + std::to_string(p.body.size()) + "\r\n";
    return r + p.extra_headers + "\r\n" + p.body;
}

Hostile post_run(const std::string& name, const std::string& body, int expected = 0) {
    Parts p;
    p.body = body;
    return {name, build(p), expected};
}
Hostile post_study(const std::string& name, const std::string& body, int expected = 0) {
    Parts p;
    p.target = "/v1/studies";
    p.body = body;
    return {name, build(p), expected};
}
Hostile get(const std::string& name, const std::string& target, int expected = 0, const std::string& extra = "") {
    Parts p;
    p.method = "GET";
    p.target = target;
    p.content_type = "";
    p.authorization = "";
    p.extra_headers = extra;
    return {name, build(p), expected};
}

/// A valid run body with one value replaced by raw JSON text (a literal no encoder would write).
std::string run_with(const std::string& pointer, const std::string& raw_value) {
    json body = tiny_run();
    const std::string marker = "\"@@HOSTILE@@\"";
    body[json::json_pointer(pointer)] = "@@HOSTILE@@";
    std::string text = body.dump();
    text.replace(text.find(marker), marker.size(), raw_value);
    return text;
}

std::string repeat(const std::string& s, std::size_t n) {
    std::string out;
    out.reserve(s.size() * n);
    for (std::size_t i = 0; i < n; ++i) out += s;
    return out;
}

std::vector<Hostile> hostile_table() {
    std::vector<Hostile> t;
    const std::string valid = tiny_run().dump();
    const std::string radius = "/board/sidecut_radius_m";
    // --- nesting
    t.push_back(post_run("deep array nesting 100k", "{\"board\": " + repeat("[", 100000) + repeat("]", 100000) + "}"));
    t.push_back(post_run("deep object nesting 20k", repeat("{\"a\":", 20000) + "1" + repeat("}", 20000)));
    t.push_back(post_run("unclosed nesting 500k", repeat("[", 500000), 400));
    t.push_back(post_run("deep nesting in an unknown field",
                         run_with("/scenario/junk", repeat("[", 5000) + repeat("]", 5000))));
    // --- numbers
    t.push_back(post_run("number 1e400", run_with(radius, "1e400")));
    t.push_back(post_run("number -1e400", run_with(radius, "-1e400")));
    t.push_back(post_run("integer with 400 digits", run_with("/scenario/bed/layers", repeat("9", 400))));
    t.push_back(post_run("integer 2^64 seed", run_with("/scenario/bed/seed", "18446744073709551616")));
    t.push_back(post_run("denormal 4.9e-324 radius", run_with(radius, "4.9e-324"), 422));
    t.push_back(post_run("NaN literal", run_with(radius, "NaN")));
    t.push_back(post_run("Infinity literal", run_with(radius, "Infinity")));
    t.push_back(post_run("-Infinity literal", run_with(radius, "-Infinity")));
    t.push_back(post_run("hex literal", run_with(radius, "0x10")));
    t.push_back(post_run("leading zeros", run_with(radius, "0010")));
    t.push_back(post_run("number with plus sign", run_with(radius, "+10")));
    // --- negative sizes and out of range
    t.push_back(post_run("negative bed length", run_with("/scenario/bed/length_m", "-1"), 422));
    t.push_back(post_run("negative layers", run_with("/scenario/bed/layers", "-5"), 422));
    t.push_back(post_run("fractional layers", run_with("/scenario/bed/layers", "2.5"), 422));
    t.push_back(post_run("negative seed", run_with("/scenario/bed/seed", "-1"), 422));
    t.push_back(post_run("negative dt", run_with("/scenario/run/dt_s", "-1e-5"), 422));
    t.push_back(post_run("zero particle diameter", run_with("/scenario/snow/particle_diameter_m", "0"), 422));
    t.push_back(post_run("duration above the service limit", run_with("/scenario/run/duration_s", "1e6"), 422));
    t.push_back(post_run("bed above the particle limit",
                         run_with("/scenario/bed", R"({"length_m": 20, "width_m": 10, "layers": 20})"), 422));
    t.push_back(post_run("bed_count 2 on a single run", run_with("/scenario/bed_count", "2"), 422));
    // --- types
    t.push_back(post_run("string where a number goes", run_with(radius, "\"10\""), 422));
    t.push_back(post_run("boolean where a number goes", run_with(radius, "true"), 422));
    t.push_back(post_run("null where a number goes", run_with("/scenario/bed/length_m", "null"), 422));  // a null radius is a straight board
    t.push_back(post_run("array where the board goes", run_with("/board", "[]"), 422));
    t.push_back(post_run("number where the scenario goes", run_with("/scenario", "7"), 422));
    t.push_back(post_run("object where a name goes", run_with("/board/name", "{}"), 422));
    t.push_back(post_run("unknown top-level field", run_with("/extra", "1"), 422));
    t.push_back(post_run("unknown nested field", run_with("/scenario/run/warp_drive", "1"), 422));
    // --- duplicate keys
    t.push_back(post_run("duplicate top-level key", "{\"board\": {\"name\": \"a\", \"sidecut_radius_m\": 10}, " +
                                                        valid.substr(1)));
    t.push_back(post_run("duplicate nested key", run_with("/board", R"({"name": "a", "sidecut_radius_m": 10, "sidecut_radius_m": 11})")));
    // --- text
    t.push_back(post_run("invalid UTF-8 in a name", run_with("/board/name", "\"\xff\xfe\"")));
    t.push_back(post_run("overlong UTF-8 slash", run_with("/board/name", "\"\xc0\xaf\"")));
    t.push_back(post_run("truncated UTF-8 sequence", run_with("/board/name", "\"\xe2\x82\"")));
    t.push_back(post_run("lone surrogate escape", run_with("/board/name", "\"\\ud800\"")));
    t.push_back(post_run("NUL byte inside the body", valid.substr(0, 10) + std::string(1, '\0') + valid.substr(10), 400));
    t.push_back(post_run("control character in a string", run_with("/board/name", "\"a\x01" "b\"")));
    t.push_back(post_run("name of 900 KB", run_with("/board/name", "\"" + std::string(900 * 1024, 'n') + "\"")));
    // --- whole body
    t.push_back(post_run("empty body", "", 400));
    t.push_back(post_run("body null", "null"));
    t.push_back(post_run("body an array", "[]"));
    t.push_back(post_run("body a string", "\"run\""));
    t.push_back(post_run("trailing garbage", valid + " x", 400));
    t.push_back(post_run("two documents", valid + valid, 400));
    t.push_back(post_run("single quotes", "{'board': {}}", 400));
    t.push_back(post_run("comments", "/* hi */" + valid, 400));
    t.push_back(post_run("body above 1 MiB", "{\"board\": \"" + std::string(1100 * 1024, 'x') + "\"}", 413));
    // --- studies
    {
        json many = tiny_study(17);
        t.push_back(post_study("17 boards in a study", many.dump(), 422));
        json beds = tiny_study(1);
        beds["bed_count"] = 1000;
        t.push_back(post_study("1000 beds in a study", beds.dump(), 422));
        json none = tiny_study(1);
        none["boards"] = json::array();
        t.push_back(post_study("study without boards", none.dump(), 422));
        t.push_back(post_study("study boards an object", R"({"boards": {"name": "x"}})", 422));
    }
    // --- content types and framing
    {
        Parts p;
        p.body = valid;
        p.content_type = "text/plain";
        t.push_back({"content type text/plain", build(p), 415});
        p.content_type = "";
        t.push_back({"no content type", build(p), 415});
        p.content_type = "application/jsonx";
        t.push_back({"content type application/jsonx", build(p), 415});
        p.content_type = "multipart/form-data; boundary=x";
        t.push_back({"content type multipart", build(p)});  // httplib parses multipart itself: 400
        p.content_type = "application/json";
        p.content_length = false;
        p.extra_headers = "Content-Length: -1\r\n";
        t.push_back({"negative Content-Length", build(p)});
        p.extra_headers = "Content-Length: 99999999999999999999999\r\n";
        t.push_back({"overflowing Content-Length", build(p)});
        p.extra_headers = "Transfer-Encoding: chunked\r\n";
        p.body = "zz\r\n" + valid + "\r\n0\r\n\r\n";
        t.push_back({"chunked body with a bad chunk size", build(p)});
        p.body = valid;
        p.content_length = true;
        p.extra_headers = "Idempotency-Key: has spaces in it\r\n";
        t.push_back({"Idempotency-Key with spaces", build(p), 400});
        p.extra_headers = "Idempotency-Key: " + std::string(300, 'k') + "\r\n";
        t.push_back({"Idempotency-Key of 300 characters", build(p), 400});
        p.extra_headers = "Idempotency-Key: \x7f\x01\r\n";
        t.push_back({"Idempotency-Key with control characters", build(p), 400});
        p.extra_headers = "X-Big: " + std::string(64 * 1024, 'h') + "\r\n";
        t.push_back({"header value of 64 KiB", build(p)});
        // httplib 0.11 bounds each header line (8 KiB) but not their count: a valid
        // request with 5000 headers is served, so this one lacks its token
        p.extra_headers = repeat("X-Many: 1\r\n", 5000);
        p.authorization = "";
        t.push_back({"5000 headers on a write without a token", build(p), 401});
    }
    // --- tokens
    {
        Parts p;
        p.body = valid;
        p.authorization = "";
        t.push_back({"no Authorization on a write", build(p), 401});
        p.authorization = "Bearer wrong-token";
        t.push_back({"wrong bearer token", build(p), 401});
        p.authorization = std::string("Bearer ") + std::string(kToken).substr(0, std::string(kToken).size() - 1);
        t.push_back({"bearer token missing its last character", build(p), 401});
        p.authorization = std::string("Bearer ") + kToken + "x";
        t.push_back({"bearer token with a character added", build(p), 401});
        p.authorization = "Bearer ";
        t.push_back({"empty bearer token", build(p), 401});
        p.authorization = std::string("Basic ") + kToken;
        t.push_back({"Basic scheme", build(p), 401});
        p.authorization = std::string("Bearer  ") + kToken + "\x01";
        t.push_back({"bearer token with a control character", build(p), 401});
        p.target = "/v1/runs/1:cancel";
        p.body = "";
        p.authorization = "";
        t.push_back({"cancel without a token", build(p), 401});
        p.target = "/v1/studies";
        p.body = tiny_study().dump();
        t.push_back({"study without a token", build(p), 401});
    }
    // --- paths and query
    t.push_back(get("dot-dot in a run id", "/v1/runs/../../etc/passwd", 404));
    t.push_back(get("encoded dot-dot in a run id", "/v1/runs/%2e%2e/%2e%2e/etc/passwd", 404));
    t.push_back(get("dot-dot in a frame", "/v1/runs/1/frames/../../../etc/passwd.png", 404));
    t.push_back(get("encoded dot-dot in a frame", "/v1/runs/1/frames/%2e%2e%2f%2e%2e%2fetc%2fpasswd.png", 404));
    t.push_back(get("encoded slash in a frame", "/v1/runs/1/frames/0%2f..%2f1.png", 404));
    t.push_back(get("overflowing run id", "/v1/runs/99999999999999999999999999/frames/0.png", 404));
    t.push_back(get("overflowing frame number", "/v1/runs/1/frames/99999999999999999999.png", 404));
    t.push_back(get("int64 max frame number", "/v1/runs/1/frames/9223372036854775807.png", 404));
    t.push_back(get("negative frame number", "/v1/runs/1/frames/-1.png", 404));
    t.push_back(get("frame with leading zeros", "/v1/runs/1/frames/00.png", 404));
    t.push_back(get("frame with NUL", "/v1/runs/1/frames/0%00.png", 404));
    t.push_back(get("negative run id", "/v1/runs/-1", 404));
    t.push_back(get("hex run id", "/v1/runs/0x1", 404));
    t.push_back(get("run id with leading zero", "/v1/runs/01", 404));
    t.push_back(get("run id with a space", "/v1/runs/1%20", 404));
    t.push_back(get("unknown route", "/v1/../../admin", 404));
    t.push_back(get("URI of 100 KiB", "/v1/runs/" + std::string(100 * 1024, '1')));
    t.push_back(get("page_size -1", "/v1/runs?page_size=-1", 400));
    t.push_back(get("page_size 0", "/v1/runs?page_size=0", 400));
    t.push_back(get("page_size overflowing", "/v1/runs?page_size=100000000000000000000000", 400));
    t.push_back(get("page_size 101", "/v1/runs?page_size=101", 400));
    t.push_back(get("page_token garbage", "/v1/runs?page_token=%ff%fe%00garbage", 400));
    t.push_back(get("page_token of base64 junk", "/v1/runs?page_token=AAAAAAAAAAAAAAAA", 400));
    t.push_back(get("status unknown", "/v1/runs?status=paused", 400));
    // (httplib reads "a=b=c" as a=c, so an '=' inside a value cannot be tested here)
    t.push_back(get("study_id not a number", "/v1/runs?study_id=1%20OR%201", 400));
    t.push_back(get("study_id with a quote", "/v1/runs?study_id=1'--", 400));
    t.push_back(get("Accept image/gif on timeseries", "/v1/runs/1/timeseries", 406, "Accept: image/gif\r\n"));
    {
        Parts p;
        p.method = "DELETE";
        p.target = "/v1/runs";  // a run may be deleted, the list may not
        p.content_type = "";
        t.push_back({"DELETE the run list", build(p), 405});
        p.method = "PUT";
        p.target = "/v1/runs";
        p.body = "{}";
        p.content_type = "application/json";
        t.push_back({"PUT on the runs collection", build(p), 405});
    }
    {
        // a saved board: checked as a study's board, never stored when refused
        Parts p;
        p.target = "/v1/boards";
        const auto board = [&](const std::string& name, const std::string& body, int expected) {
            p.body = body;
            t.push_back({name, build(p), expected});
        };
        board("board without a name", R"({"sidecut_radius_m": 10})", 422);
        board("board with an empty name", R"({"name": ""})", 422);
        board("board name of the wrong type", R"({"name": 7})", 422);
        board("board with an unknown key", R"({"name": "x", "colour": "red"})", 422);
        board("board length out of range", R"({"name": "x", "length_m": 9})", 422);
        board("board as an array", R"([{"name": "x"}])", 422);
        board("board truncated", R"({"name": "x", )", 400);
        board("board with NaN", R"({"name": "x", "length_m": NaN})", 400);
        board("board nested 10000 deep", std::string(10000, '[') + std::string(10000, ']'), 0);
        p.body = R"({"name": "x"})";
        p.authorization = "";
        t.push_back({"board without a token", build(p), 401});
        p.method = "DELETE";
        p.target = "/v1/boards/1";
        p.body = "";
        p.content_type = "";
        t.push_back({"board delete without a token", build(p), 401});
    }
    t.push_back(get("board id with a quote", "/v1/boards/1'--", 404));
    t.push_back(get("board list sorted", "/v1/boards?sort=name", 400));
    t.push_back(get("board list page_token of a study list", "/v1/boards?page_token=AAAAAAAAAAAAAAAA", 400));
    t.push_back(get("study list sorted by an unknown metric", "/v1/studies?sort=-colour", 400));
    t.push_back(get("study list sorted by SQL", "/v1/studies?sort=final_lateral_m%3B%20DROP%20TABLE%20runs", 400));
    t.push_back({"garbage request line", "GARBAGE\r\n\r\n", 400});
    t.push_back({"HTTP/9.9", "GET /healthz HTTP/9.9\r\nHost: x\r\nConnection: close\r\n\r\n", 0});
    {
        // httplib skips a header line without a colon: a token sent that way is no token
        Parts p;
        p.body = valid;
        p.authorization = "";
        p.extra_headers = std::string("Authorization Bearer ") + kToken + "\r\n";
        t.push_back({"Authorization header without a colon", build(p), 401});
    }
    return t;
}

class HostileRequestTest : public ServerTest {
protected:
    void SetUp() override {
        service::ServeOptions o = test_serve_options(db(), 0);
        o.token = kToken;
        o.http_threads = 4;
        start_server(o);
        httplib::Headers auth = {{"Authorization", std::string("Bearer ") + kToken}};
        auto res = post_json("/v1/runs", tiny_run(), auth);  // run 1: a target for the read routes
        ASSERT_TRUE(res);
        ASSERT_EQ(res->status, 202);
    }
    /// Rows of every table a request could write.
    std::vector<long> stored() {
        std::vector<long> n;
        for (const char* t : {"studies", "runs", "attempts", "idempotency_keys", "samples", "frames", "boards"})
            n.push_back(count_rows(db(), t));
        return n;
    }
};

bool is_problem_json(const RawResponse& r, std::string* why) {
    if (r.header("content-type") != "application/problem+json") {
        *why = "Content-Type '" + r.header("content-type") + "'";
        return false;
    }
    const json body = json::parse(r.body, nullptr, false);
    if (body.is_discarded() || !body.is_object() || body.value("status", 0) != r.status || !body.contains("title")) {
        *why = "body is not a problem document with status " + std::to_string(r.status) + ": " + r.body.substr(0, 200);
        return false;
    }
    return true;
}

TEST_F(HostileRequestTest, EveryHostileRequestGetsA4xxProblemStoresNothingAndTheServerKeepsServing) {
    const auto table = hostile_table();
    ASSERT_GE(table.size(), 50u);
    const std::string healthz = "GET /healthz HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n";
    int passed = 0;
    for (const Hostile& h : table) {
        SCOPED_TRACE(h.name);
        const auto before = stored();
        const RawResponse r = raw_http(app_->port(), h.request);
        std::string why;
        bool ok = r.status >= 400 && r.status < 500;
        if (!ok) why = "status " + std::to_string(r.status) + (r.status == 0 ? " (closed without an answer)" : "") +
                       ": " + r.body.substr(0, 300);
        else if (h.expected && r.status != h.expected) ok = false, why = "status " + std::to_string(r.status) +
                                                                          ", wanted " + std::to_string(h.expected) +
                                                                          ": " + r.body.substr(0, 300);
        else ok = is_problem_json(r, &why);
        EXPECT_TRUE(ok) << h.name << ": " << why;
        EXPECT_EQ(stored(), before) << h.name << " wrote rows";
        EXPECT_EQ(raw_http(app_->port(), healthz).status, 200) << "the server stopped serving after " << h.name;
        if (ok) ++passed;
    }
    std::cout << "[ hostile ] " << passed << " / " << table.size() << " hostile requests answered as wanted\n";
}

}  // namespace
}  // namespace snowdem::test
