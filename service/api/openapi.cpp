#include <tuple>
#include "service/api/openapi.h"

#include "solver/version.h"

namespace snowdem::service {

using nlohmann::json;

namespace {

json ref(const std::string& name) { return {{"$ref", "#/components/schemas/" + name}}; }

json problem_response(const std::string& description) {
    return {{"description", description},
            {"content", {{"application/problem+json", {{"schema", ref("Problem")}}}}}};
}

json json_response(const std::string& description, const json& schema) {
    return {{"description", description}, {"content", {{"application/json", {{"schema", schema}}}}}};
}

json path_id(const std::string& name, const std::string& description) {
    return {{"name", name}, {"in", "path"}, {"required", true}, {"description", description},
            {"schema", {{"type", "integer"}, {"minimum", name == "n" ? 0 : 1}}}};
}

json query(const std::string& name, const json& schema, const std::string& description) {
    return {{"name", name}, {"in", "query"}, {"required", false}, {"schema", schema}, {"description", description}};
}

json operation(const std::string& id, const std::string& summary, json responses, json parameters = json::array()) {
    json op = {{"operationId", id}, {"summary", summary}, {"responses", std::move(responses)}};
    if (!parameters.empty()) op["parameters"] = std::move(parameters);
    return op;
}

json write_operation(json op, bool auth, const json& body) {
    if (!body.is_null())
        op["requestBody"] = {{"required", true}, {"content", {{"application/json", {{"schema", body}}}}}};
    op["responses"]["413"] = problem_response("Body above 1 MiB");
    op["responses"]["415"] = problem_response("Body not declared as application/json");
    op["responses"]["503"] = problem_response("Store unavailable (disk full, read-only); retry later");
    if (auth) {
        op["security"] = json::array({{{"bearer", json::array()}}});
        op["responses"]["401"] = problem_response("Missing or wrong bearer token");
    }
    return op;
}

json components() {
    json problem = {
        {"type", "object"},
        {"required", {"type", "title", "status"}},
        {"properties",
         {{"type", {{"type", "string"}}},
          {"title", {{"type", "string"}}},
          {"status", {{"type", "integer"}}},
          {"detail", {{"type", "string"}}},
          {"errors",
           {{"type", "array"},
            {"items", {{"type", "object"},
                       {"properties", {{"pointer", {{"type", "string"}, {"description", "RFC 6901 JSON pointer"}}},
                                       {"message", {{"type", "string"}}}}}}}}}}}};
    json status = {{"type", "string"}, {"enum", {"queued", "running", "succeeded", "failed", "cancelled"}}};
    json run = {{"type", "object"},
                {"properties",
                 {{"id", {{"type", "integer"}}},
                  {"study_id", {{"type", {"integer", "null"}}}},
                  {"board", {{"type", "string"}}},
                  {"bed_index", {{"type", "integer"}}},
                  {"status", status},
                  {"progress", {{"type", "number"}, {"minimum", 0}, {"maximum", 1}}},
                  {"attempts", {{"type", "integer"}}},
                  {"created_at", {{"type", "string"}, {"format", "date-time"}}},
                  {"started_at", {{"type", {"string", "null"}}}},
                  {"finished_at", {{"type", {"string", "null"}}}},
                  {"error", {{"type", {"string", "null"}}}},
                  {"summary", {{"type", {"object", "null"}}}}}}};
    json table = {{"type", "object"}, {"properties", {{"columns", {{"type", "array"}}}, {"rows", {{"type", "array"}}}}}};
    return {
        {"schemas",
         {{"Problem", problem},
          {"Run", run},
          {"RunList", {{"type", "object"},
                       {"properties", {{"runs", {{"type", "array"}, {"items", ref("Run")}}},
                                       {"next_page_token", {{"type", {"string", "null"}}}}}}}},
          {"Accepted", {{"type", "object"}, {"properties", {{"id", {{"type", "integer"}}}, {"status", status}}}}},
          {"StudyAccepted", {{"type", "object"},
                             {"properties", {{"id", {{"type", "integer"}}},
                                             {"run_ids", {{"type", "array"}, {"items", {{"type", "integer"}}}}}}}}},
          {"Study", {{"type", "object"},
                     {"description", "A study document: schema/scenario.schema.json"},
                     {"$comment", "validated by the service's codec; see schema/scenario.schema.json"}}},
          {"RunRequest", {{"type", "object"},
                          {"required", {"board"}},
                          {"properties", {{"board", {{"type", "object"}}}, {"scenario", {{"type", "object"}}}}},
                          {"additionalProperties", false}}},
          {"Table", table}}},
        {"securitySchemes", {{"bearer", {{"type", "http"}, {"scheme", "bearer"}}}}},
    };
}

}  // namespace

json openapi_document(bool auth) {
    const json id = path_id("id", "run or study id");
    const json not_found = problem_response("No such resource");
    json paths = json::object();

    json list = operation("listRuns", "Runs, oldest first, one page at a time",
                          {{"200", json_response("A page of runs", ref("RunList"))},
                           {"400", problem_response("Bad filter or page token")}},
                          {query("status", {{"type", "string"}, {"enum", {"queued", "running", "succeeded", "failed", "cancelled"}}}, "only runs in this state"),
                           query("study_id", {{"type", "integer"}}, "only runs of this study"),
                           query("page_size", {{"type", "integer"}, {"minimum", 1}, {"maximum", 100}}, "runs per page (default 20)"),
                           query("page_token", {{"type", "string"}}, "next_page_token of the previous page")});
    json submit_run = operation("submitRun", "Queue one board (optional scenario overrides)",
                                {{"202", json_response("Queued; Location names the run", ref("Accepted"))},
                                 {"400", problem_response("Malformed JSON")},
                                 {"422", problem_response("Invalid field, limit exceeded, or Idempotency-Key reused")},
                                 {"429", problem_response("Queue full; see Retry-After")}});
    submit_run["parameters"] = json::array({{{"name", "Idempotency-Key"}, {"in", "header"}, {"required", false},
                                             {"schema", {{"type", "string"}, {"maxLength", 255}}}}});
    paths["/v1/runs"] = {{"get", list}, {"post", write_operation(submit_run, auth, ref("RunRequest"))}};
    paths["/v1/runs/{id}"] = {{"get", operation("getRun", "Status, progress, timings and summary of a run",
                                                {{"200", json_response("The run", ref("Run"))}, {"404", not_found}}, {id})}};
    paths["/v1/runs/{id}:cancel"] = {
        {"post", write_operation(operation("cancelRun", "Cancel: queued at once, running at the next check",
                                           {{"200", json_response("Cancelled", ref("Run"))},
                                            {"202", json_response("Running; will stop at the next check", ref("Run"))},
                                            {"404", not_found},
                                            {"409", problem_response("Already succeeded or failed")}},
                                           {id}),
                                 auth, nullptr)}};
    const json results_content = {{"application/json", {{"schema", ref("Table")}}}, {"text/csv", {{"schema", {{"type", "string"}}}}}};
    for (const auto& [name, summary] : {std::pair{"timeseries", "Every output step (JSON, or CSV with Accept: text/csv)"},
                                        std::pair{"averages", "0.1 s averages (JSON, or CSV with Accept: text/csv)"}})
        paths["/v1/runs/{id}/" + std::string(name)] = {
            {"get", operation(std::string("get_") + name, summary,
                              {{"200", {{"description", "The rows"}, {"content", results_content}}},
                               {"404", not_found},
                               {"406", problem_response("Accept names neither JSON nor CSV")},
                               {"409", problem_response("The run has not succeeded")}},
                              {id})}};
    paths["/v1/runs/{id}/frames"] = {{"get", operation("listFrames", "Rendered frames of the run, with t_s",
                                                       {{"200", json_response("Frames", {{"type", "object"}})}, {"404", not_found}}, {id})}};
    paths["/v1/runs/{id}/frames/{n}.png"] = {
        {"get", operation("getFrame", "Frame n (from 0) as PNG",
                          {{"200", {{"description", "PNG"}, {"content", {{"image/png", {{"schema", {{"type", "string"}, {"contentMediaType", "image/png"}}}}}}}}},
                           {"404", not_found}},
                          {id, path_id("n", "frame number from 0")})}};
    for (const auto& [route, op, summary, type] :
         {std::tuple{"/v1/runs/{id}/board.stl", "getBoardStl", "The board's closed mesh (binary STL, mm, body frame)", "model/stl"},
          std::tuple{"/v1/runs/{id}/animation", "getAnimation", "The frames as an MP4 animation", "video/mp4"}})
        paths[route] = {{"get", operation(op, summary,
                                          {{"200", {{"description", type}, {"content", {{type, {{"schema", {{"type", "string"}, {"contentMediaType", type}}}}}}}}},
                                           {"404", not_found}},
                                          {id})}};
    paths["/v1/studies/{id}/charts/{name}.png"] = {
        {"get", operation("getStudyChart", "A chart of the study's runs: trajectory, lateral_force, attack_angle, or metrics (each board's mean with its interval)",
                          {{"200", {{"description", "PNG"}, {"content", {{"image/png", {{"schema", {{"type", "string"}, {"contentMediaType", "image/png"}}}}}}}}},
                           {"404", not_found},
                           {"409", problem_response("No run of the study has succeeded yet")},
                           {"503", problem_response("gnuplot is not installed")}},
                          {id, {{"name", "name"}, {"in", "path"}, {"required", true}, {"schema", {{"type", "string"}, {"enum", {"trajectory", "lateral_force", "attack_angle", "metrics"}}}}}})}};
    json submit_study = operation("submitStudy", "Queue several boards on one shared bed",
                                  {{"202", json_response("Queued; run ids in board order", ref("StudyAccepted"))},
                                   {"400", problem_response("Malformed JSON")},
                                   {"422", problem_response("Invalid field, limit exceeded, or Idempotency-Key reused")},
                                   {"429", problem_response("Queue full; see Retry-After")}});
    submit_study["parameters"] = submit_run["parameters"];
    json list_studies = operation("listStudies", "Studies with their runs counted by status, one page at a time",
                                  {{"200", json_response("A page of studies", {{"type", "object"}})},
                                   {"400", problem_response("Bad filter, sort or page token")}},
                                  {query("status", {{"type", "string"}, {"enum", {"queued", "running", "succeeded", "failed", "cancelled"}}}, "only studies in this state"),
                                   query("name", {{"type", "string"}}, "only studies whose name holds this (any case)"),
                                   query("sort", {{"type", "string"}, {"enum", {"created_at", "-created_at", "name", "-name", "status", "-status"}}}, "order (default -created_at)"),
                                   query("page_size", {{"type", "integer"}, {"minimum", 1}, {"maximum", 100}}, "studies per page (default 20)"),
                                   query("page_token", {{"type", "string"}}, "next_page_token of the previous page")});
    paths["/v1/studies"] = {{"get", list_studies}, {"post", write_operation(submit_study, auth, ref("Study"))}};
    const json deleted = {{"description", "Deleted with its results and frames"}};
    paths["/v1/studies/{id}"] = {{"get", operation("getStudy", "Runs of a study and the side-by-side table (text/plain: the table)",
                                                   {{"200", json_response("The study", {{"type", "object"}})}, {"404", not_found}}, {id})},
                                 {"delete", write_operation(operation("deleteStudy", "Delete a study and its runs (running ones stop)",
                                                                      {{"204", deleted}, {"404", not_found}}, {id}),
                                                            auth, nullptr)}};
    paths["/v1/studies/{id}:cancel"] = {
        {"post", write_operation(operation("cancelStudy", "Cancel every run: queued at once, running at the next check",
                                           {{"200", json_response("Every run has ended", {{"type", "object"}})},
                                            {"202", json_response("Running runs stop at the next check", {{"type", "object"}})},
                                            {"404", not_found}},
                                           {id}),
                                 auth, nullptr)}};
    paths["/v1/runs/{id}"]["delete"] = write_operation(
        operation("deleteRun", "Delete a run and its results (a running run stops)", {{"204", deleted}, {"404", not_found}}, {id}),
        auth, nullptr);
    paths["/healthz"] = {{"get", operation("healthz", "The process is alive", {{"200", json_response("ok", {{"type", "object"}})}})}};
    paths["/readyz"] = {{"get", operation("readyz", "Store reachable and workers alive",
                                          {{"200", json_response("ready", {{"type", "object"}})},
                                           {"503", problem_response("not ready")}})}};
    paths["/metrics"] = {{"get", operation("metrics", "Prometheus text exposition",
                                           {{"200", {{"description", "metrics"}, {"content", {{"text/plain", {{"schema", {{"type", "string"}}}}}}}}}})}};
    paths["/openapi.json"] = {{"get", operation("openapi", "This document", {{"200", json_response("OpenAPI 3.1", {{"type", "object"}})}})}};

    return {
        {"openapi", "3.1.0"},
        {"info", {{"title", "snowdem"}, {"version", kVersion},
                  {"description", "DEM snowboard simulation as a batch service: submit board designs, poll, read results."}}},
        {"servers", json::array({{{"url", "/"}}})},
        {"paths", paths},
        {"components", components()},
    };
}

}  // namespace snowdem::service
