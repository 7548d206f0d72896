// The OpenAPI document against the server's real answers: every JSON body a
// route gives is of the documented schema, holds every required field, and no
// field the document leaves out.
#include "server_fixture.h"

#include <set>

namespace snowdem::test {
namespace {

using nlohmann::json;

class OpenApiAnswers : public ServerTest {
protected:
    json doc_;

    const json& resolve(const json& schema) const {
        const json* s = &schema;
        while (s->contains("$ref")) {
            const std::string r = (*s)["$ref"].get<std::string>();
            s = &doc_.at(json::json_pointer(r.substr(1)));
        }
        return *s;
    }

    static bool of_type(const json& v, const std::string& t) {
        if (t == "null") return v.is_null();
        if (t == "integer") return v.is_number_integer();
        if (t == "number") return v.is_number();
        if (t == "string") return v.is_string();
        if (t == "boolean") return v.is_boolean();
        if (t == "array") return v.is_array();
        if (t == "object") return v.is_object();
        return false;
    }

    /// Every way `value` departs from `schema`, one line each, prefixed by `at`.
    void check(const json& schema_in, const json& value, const std::string& at, std::vector<std::string>* faults) const {
        const json& s = resolve(schema_in);
        if (s.contains("oneOf")) {  // here: a schema or null
            if (value.is_null()) return;
            for (const json& option : s["oneOf"])
                if (!resolve(option).contains("type") || resolve(option)["type"] != "null") check(option, value, at, faults);
            return;
        }
        if (s.contains("allOf")) return;  // the scenario schema: the codec's tests check study bodies
        if (s.contains("type")) {
            const json types = s["type"].is_array() ? s["type"] : json::array({s["type"]});
            bool ok = false;
            for (const auto& t : types) ok = ok || of_type(value, t.get<std::string>());
            if (!ok) {
                faults->push_back(at + ": " + value.dump().substr(0, 60) + " is not of type " + s["type"].dump());
                return;
            }
        }
        if (s.contains("enum") && !value.is_null() && std::find(s["enum"].begin(), s["enum"].end(), value) == s["enum"].end())
            faults->push_back(at + ": " + value.dump() + " is not one of " + s["enum"].dump());
        if (value.is_object() && s.contains("properties")) {
            for (const auto& [key, v] : value.items()) {
                if (!s["properties"].contains(key)) faults->push_back(at + "/" + key + ": not in the document");
                else check(s["properties"][key], v, at + "/" + key, faults);
            }
            for (const auto& key : s.value("required", json::array()))
                if (!value.contains(key.get<std::string>())) faults->push_back(at + "/" + key.get<std::string>() + ": required, absent");
        }
        if (value.is_array() && s.contains("items"))
            for (std::size_t i = 0; i < value.size(); ++i) check(s["items"], value[i], at + "/" + std::to_string(i), faults);
    }

    /// Checks a response against the document's schema for its path, method and status.
    void expect_documented(const std::string& path_template, const std::string& method, const httplib::Result& res) {
        ASSERT_TRUE(res) << method << " " << path_template;
        const json& op = doc_["paths"][path_template][method];
        const std::string status = std::to_string(res->status);
        ASSERT_TRUE(op["responses"].contains(status)) << method << " " << path_template << " answered " << status;
        if (res->status == 204) {  // no body, and the document promises none
            EXPECT_TRUE(res->body.empty()) << method << " " << path_template;
            EXPECT_FALSE(op["responses"][status].contains("content")) << method << " " << path_template;
            return;
        }
        const std::string type = res->get_header_value("Content-Type");
        const json& content = op["responses"][status]["content"];
        ASSERT_TRUE(content.contains(type)) << method << " " << path_template << " " << status << " as " << type;
        std::vector<std::string> faults;
        check(content[type]["schema"], json::parse(res->body), method + " " + path_template + " " + status, &faults);
        EXPECT_TRUE(faults.empty()) << [&] {
            std::string all;
            for (const auto& f : faults) all += f + "\n";
            return all;
        }();
    }
};

TEST_F(OpenApiAnswers, EveryJsonAnswerIsOfItsDocumentedSchema) {
    start_server(1);
    doc_ = get_json("/openapi.json");
    ASSERT_TRUE(doc_.contains("paths"));

    auto study = post_json("/v1/studies", tiny_study(2));
    expect_documented("/v1/studies", "post", study);
    auto run = post_json("/v1/runs", tiny_run());
    expect_documented("/v1/runs", "post", run);
    for (long id : {1L, 2L, 3L}) ASSERT_TRUE(wait_run(id, "succeeded")) << "run " << id;

    expect_documented("/v1/studies/{id}", "get", http().Get("/v1/studies/1"));
    expect_documented("/v1/studies/{id}", "get", http().Get("/v1/studies/9"));
    expect_documented("/v1/runs", "get", http().Get("/v1/runs"));
    expect_documented("/v1/runs", "get", http().Get("/v1/runs?board=R5"));
    expect_documented("/v1/runs/{id}", "get", http().Get("/v1/runs/1"));
    expect_documented("/v1/runs/{id}", "get", http().Get("/v1/runs/3"));
    expect_documented("/v1/runs/{id}/frames", "get", http().Get("/v1/runs/1/frames"));
    expect_documented("/v1/runs/{id}/timeseries", "get", http().Get("/v1/runs/1/timeseries"));
    expect_documented("/v1/runs/{id}/averages", "get", http().Get("/v1/runs/1/averages"));
    expect_documented("/v1/runs/{id}/pressure_profile", "get", http().Get("/v1/runs/1/pressure_profile"));
    expect_documented("/v1/runs/{id}:cancel", "post", http().Post("/v1/runs/1:cancel"));
    expect_documented("/v1/studies", "get", http().Get("/v1/studies"));
    expect_documented("/v1/studies", "get", http().Get("/v1/studies?limit=5"));
    expect_documented("/v1/studies", "get", http().Get("/v1/studies?sort=size"));
    expect_documented("/v1/studies", "get", http().Get("/v1/studies?sort=-final_lateral_m"));
    const json board = {{"name", "R10"}, {"sidecut_radius_m", 10}};
    expect_documented("/v1/boards", "post", post_json("/v1/boards", board));
    expect_documented("/v1/boards", "post", post_json("/v1/boards", board));  // the name is taken
    expect_documented("/v1/boards", "post", post_json("/v1/boards", {{"name", "long"}, {"length_m", 9}}));
    expect_documented("/v1/boards", "get", http().Get("/v1/boards"));
    expect_documented("/v1/boards", "get", http().Get("/v1/boards?limit=2"));
    expect_documented("/v1/boards/{id}", "get", http().Get("/v1/boards/1"));
    expect_documented("/v1/boards/{id}", "get", http().Get("/v1/boards/9"));
    const auto put = [&](const json& body) { return http().Put("/v1/boards/1", body.dump(), "application/json"); };
    expect_documented("/v1/boards/{id}", "put", put({{"name", "R11"}, {"sidecut_radius_m", 11}}));
    const auto r5 = post_json("/v1/boards", {{"name", "R5"}});
    ASSERT_TRUE(r5 && r5->status == 201);
    expect_documented("/v1/boards/{id}", "put", put({{"name", "R5"}}));  // another board's name
    expect_documented("/v1/boards/{id}", "put", put({{"name", "R11"}, {"length_m", 9}}));
    expect_documented("/v1/boards/{id}", "put", http().Put("/v1/boards/9", R"({"name":"R9"})", "application/json"));
    expect_documented("/v1/boards/{id}", "delete", http().Delete("/v1/boards/1"));
    expect_documented("/v1/boards/{id}", "delete", http().Delete("/v1/boards/1"));
    expect_documented("/v1/studies/{id}:cancel", "post", http().Post("/v1/studies/1:cancel"));
    expect_documented("/v1/studies/{id}:cancel", "post", http().Post("/v1/studies/9:cancel"));
    expect_documented("/v1/runs/{id}", "delete", http().Delete("/v1/runs/3"));
    expect_documented("/v1/runs/{id}", "delete", http().Delete("/v1/runs/3"));
    expect_documented("/v1/studies/{id}", "delete", http().Delete("/v1/studies/1"));
    expect_documented("/healthz", "get", http().Get("/healthz"));
    expect_documented("/readyz", "get", http().Get("/readyz"));
    json bad = tiny_study(1);
    bad["boards"][0]["length_m"] = 9.0;
    expect_documented("/v1/studies", "post", post_json("/v1/studies", bad));
}

}  // namespace
}  // namespace snowdem::test
