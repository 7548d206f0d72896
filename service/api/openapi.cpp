// The OpenAPI 3.1 document: every route of routes.h with its parameters and
// every answer it gives; the bodies are in openapi_schemas.cpp.
#include "service/api/openapi.h"

#include "service/api/openapi_schemas.h"
#include "service/store/study_metric.h"
#include "solver/version.h"

#include <tuple>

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

json bytes_response(const std::string& description, const std::string& type) {
    return {{"description", description},
            {"content", {{type, {{"schema", {{"type", "string"}, {"contentMediaType", type}}}}}}}};
}

json path_id(const std::string& name, const std::string& description) {
    return {{"name", name}, {"in", "path"}, {"required", true}, {"description", description},
            {"schema", {{"type", "integer"}, {"minimum", name == "n" ? 0 : 1}}}};
}

json query(const std::string& name, const json& schema, const std::string& description) {
    return {{"name", name}, {"in", "query"}, {"required", false}, {"schema", schema}, {"description", description}};
}

/// One operation: operationId in lowerCamelCase, a tag, a summary and a description.
// The parameters as a vector: a braced list of one json value would copy that
// value rather than make an array of it on some compilers (clang).
json operation(const std::string& id, const std::string& tag, const std::string& summary, const std::string& description,
               json responses, const std::vector<json>& parameters = {}) {
    json op = {{"operationId", id}, {"tags", json::array({tag})}, {"summary", summary}, {"description", description},
               {"responses", std::move(responses)}};
    if (!parameters.empty()) op["parameters"] = parameters;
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

json idempotency_key() {
    return {{"name", "Idempotency-Key"}, {"in", "header"}, {"required", false},
            {"description", "the same key with the same body answers the same run or study again"},
            {"schema", {{"type", "string"}, {"maxLength", 255}}}};
}

void add_run_paths(json& paths, bool auth) {
    const json id = path_id("id", "run id");
    const json not_found = problem_response("No such run");
    json list = operation(
        "listRuns", "runs", "List runs",
        "Runs, oldest first, one page at a time. A page token belongs to its filters; a parameter not listed here "
        "answers 400.",
        {{"200", json_response("A page of runs", ref("RunList"))},
         {"400", problem_response("Bad filter, page token or unknown query parameter")}},
        {query("status", ref("RunStatus"), "only runs in this state"),
         query("study_id", {{"type", "integer"}, {"minimum", 1}}, "only runs of this study"),
         query("page_size", {{"type", "integer"}, {"minimum", 1}, {"maximum", 100}}, "runs per page (default 20)"),
         query("page_token", {{"type", "string"}}, "next_page_token of the previous page")});
    json submit = operation("submitRun", "runs", "Queue one board",
                            "One board, with optional scenario overrides, run on its own bed.",
                            {{"202", json_response("Queued; Location names the run", ref("RunAccepted"))},
                             {"400", problem_response("Malformed JSON or a bad Idempotency-Key")},
                             {"422", problem_response("Invalid field, limit exceeded, or Idempotency-Key reused")},
                             {"429", problem_response("Queue full; see Retry-After")}},
                            {idempotency_key()});
    paths["/v1/runs"] = {{"get", list}, {"post", write_operation(submit, auth, ref("RunRequest"))}};
    paths["/v1/runs/{id}"] = {
        {"get", operation("getRun", "runs", "Read a run",
                          "Status, progress, phase, attempts, timings, and the summary once succeeded.",
                          {{"200", json_response("The run", ref("Run"))}, {"404", not_found}}, {id})},
        {"delete", write_operation(operation("deleteRun", "runs", "Delete a run",
                                             "The run with its results, frames and files. A running run's worker loses "
                                             "its lease at its next renewal and stops; whatever it commits later is refused.",
                                             {{"204", {{"description", "Deleted"}}}, {"404", not_found}}, {id}),
                                   auth, nullptr)}};
    paths["/v1/runs/{id}:cancel"] = {
        {"post", write_operation(operation("cancelRun", "runs", "Cancel a run",
                                           "A queued run is cancelled at once; a running one stops at its worker's next check.",
                                           {{"200", json_response("Cancelled", ref("Run"))},
                                            {"202", json_response("Running; will stop at the next check", ref("Run"))},
                                            {"404", not_found},
                                            {"409", problem_response("Already succeeded or failed")}},
                                           {id}),
                                 auth, nullptr)}};
    const json rows = {{"application/json", {{"schema", ref("Rows")}}},
                       {"text/csv", {{"schema", {{"type", "string"}}}}}};
    for (const auto& [name, op, summary] :
         {std::tuple{"timeseries", "getTimeseries", "Every output step of a succeeded run"},
          std::tuple{"averages", "getAverages", "The 0.1 s averages of a succeeded run"}})
        paths["/v1/runs/{id}/" + std::string(name)] = {
            {"get", operation(op, "runs", summary, "JSON columns and rows, or the CLI's CSV with Accept: text/csv.",
                              {{"200", {{"description", "The rows"}, {"content", rows}}},
                               {"404", not_found},
                               {"406", problem_response("Accept names neither JSON nor CSV")},
                               {"409", problem_response("The run has not succeeded")}},
                              {id})}};
    paths["/v1/runs/{id}/pressure_profile"] = {
        {"get", operation("getPressureProfile", "runs", "The contact force along the board's length",
                          "The normal force per length on the base and on the edges, by length bin, averaged over "
                          "t >= steering_end_s, as a pressure tape on a bench shows it; the CLI's "
                          "pressure_profile.csv with Accept: text/csv.",
                          {{"200", {{"description", "The profile"},
                                    {"content", {{"application/json", {{"schema", ref("PressureProfile")}}},
                                                 {"text/csv", {{"schema", {{"type", "string"}}}}}}}}},
                           {"404", not_found},
                           {"406", problem_response("Accept names neither JSON nor CSV")},
                           {"409", problem_response("The run has not succeeded")}},
                          {id})}};
    paths["/v1/runs/{id}/frames"] = {
        {"get", operation("listFrames", "runs", "List a run's frames", "The rendered frames, each with its time and link.",
                          {{"200", json_response("Frames", ref("FrameList"))}, {"404", not_found}}, {id})}};
    paths["/v1/runs/{id}/frames/{n}.png"] = {
        {"get", operation("getFrame", "runs", "Read one frame", "Frame n (from 0) as PNG.",
                          {{"200", bytes_response("PNG", "image/png")}, {"404", problem_response("No such run or frame")}},
                          {id, path_id("n", "frame number from 0")})}};
    for (const auto& [route, op, summary, type] :
         {std::tuple{"/v1/runs/{id}/board.stl", "getBoardStl", "The board's closed mesh (binary STL, mm, body frame)", "model/stl"},
          std::tuple{"/v1/runs/{id}/board_bent.stl", "getBentBoardStl",
                     "A flexible board's mesh as bent at the last frame (binary STL, mm, body frame)", "model/stl"},
          std::tuple{"/v1/runs/{id}/animation", "getAnimation", "The frames as an MP4 animation", "video/mp4"}})
        paths[route] = {{"get", operation(op, "runs", summary, std::string(summary) + ", once rendered.",
                                          {{"200", bytes_response(type, type)}, {"404", problem_response("No such run or file")}},
                                          {id})}};
}

/// The sort parameter's values: the list's fields and the table's metrics, each either way.
json study_sorts() {
    json sorts = {"created_at", "-created_at", "name", "-name", "status", "-status"};
    for (const StudyMetric& m : kStudyMetrics) {
        sorts.push_back(std::string(m.key));
        sorts.push_back("-" + std::string(m.key));
    }
    return sorts;
}

void add_board_paths(json& paths, bool auth) {
    const json id = path_id("id", "saved board id");
    const json not_found = problem_response("No such board");
    json list = operation(
        "listBoards", "boards", "List saved boards",
        "Saved boards by name, one page at a time. A page token belongs to its name filter; a parameter not listed "
        "here answers 400.",
        {{"200", json_response("A page of boards", ref("BoardList"))},
         {"400", problem_response("Bad page size, page token or unknown query parameter")}},
        {query("name", {{"type", "string"}}, "only boards whose name holds this, in any case"),
         query("page_size", {{"type", "integer"}, {"minimum", 1}, {"maximum", 100}}, "boards per page (default 20)"),
         query("page_token", {{"type", "string"}}, "next_page_token of the previous page")});
    json save = operation("saveBoard", "boards", "Save a board",
                          "A board design kept under its name, to start later designs from. It is checked as a "
                          "study's board is; it is kept as sent, defaults left out.",
                          {{"201", json_response("Saved; Location names it", ref("SavedBoard"))},
                           {"400", problem_response("Malformed JSON")},
                           {"409", problem_response("A board of this name is saved already")},
                           {"422", problem_response("Invalid field, or no name")}});
    json body = {{"allOf", json::array({ref("ScenarioBoard"), {{"required", {"name"}}}})}};
    paths["/v1/boards"] = {{"get", list}, {"post", write_operation(save, auth, body)}};
    paths["/v1/boards/{id}"] = {
        {"get", operation("getBoard", "boards", "Read a saved board", "The board as it was saved.",
                          {{"200", json_response("The board", ref("SavedBoard"))}, {"404", not_found}}, {id})},
        {"put", write_operation(operation("replaceBoard", "boards", "Overwrite or rename a saved board",
                                          "The board given takes the saved one's place under the name it holds "
                                          "(a rename when that differs); checked as a study's board is. Its id and "
                                          "created_at stay.",
                                          {{"200", json_response("Replaced", ref("SavedBoard"))},
                                           {"400", problem_response("Malformed JSON")},
                                           {"404", not_found},
                                           {"409", problem_response("Another saved board has this name")},
                                           {"422", problem_response("Invalid field, or no name")}},
                                          {id}),
                                auth, body)},
        {"delete", write_operation(operation("deleteBoard", "boards", "Delete a saved board",
                                             "The saved board; studies that used it keep their copy.",
                                             {{"204", {{"description", "Deleted"}}}, {"404", not_found}}, {id}),
                                   auth, nullptr)}};
}

void add_study_paths(json& paths, bool auth) {
    const json id = path_id("id", "study id");
    const json not_found = problem_response("No such study");
    json submit = operation("submitStudy", "studies", "Queue a study",
                            "Every board of the study on the same bed(s): one run a board and bed, in board order.",
                            {{"202", json_response("Queued; run ids in board order", ref("StudyAccepted"))},
                             {"400", problem_response("Malformed JSON or a bad Idempotency-Key")},
                             {"422", problem_response("Invalid field, limit exceeded, or Idempotency-Key reused")},
                             {"429", problem_response("Queue full; see Retry-After")}},
                            {idempotency_key()});
    json list = operation(
        "listStudies", "studies", "List studies",
        "Studies with their runs counted by status, newest first by default, one page at a time. A page token "
        "belongs to its filters and sort; a parameter not listed here answers 400.",
        {{"200", json_response("A page of studies", ref("StudyList"))},
         {"400", problem_response("Bad filter, sort, page size, page token or unknown query parameter")}},
        {query("status", ref("RunStatus"), "only studies in this state (a study's status, from its runs)"),
         query("name", {{"type", "string"}}, "only studies whose name holds this, in any case"),
         query("sort", {{"type", "string"}, {"enum", study_sorts()}},
               "the order, '-' for descending (default -created_at); a metric of the table sorts by its mean over "
               "the study's succeeded runs, studies without one last, and lists that mean with each study"),
         query("page_size", {{"type", "integer"}, {"minimum", 1}, {"maximum", 100}}, "studies per page (default 20)"),
         query("page_token", {{"type", "string"}}, "next_page_token of the previous page")});
    paths["/v1/studies"] = {{"get", list}, {"post", write_operation(submit, auth, ref("Study"))}};
    paths["/v1/studies/{id}"] = {
        {"get", operation("getStudy", "studies", "Read a study",
                          "Its runs, the table over the beds and the comparisons; Accept: text/plain gives progress lines "
                          "and the tables as text.",
                          {{"200", {{"description", "The study"},
                                    {"content", {{"application/json", {{"schema", ref("StudyView")}}},
                                                 {"text/plain", {{"schema", {{"type", "string"}}}}}}}}},
                           {"404", not_found},
                           {"406", problem_response("Accept names neither JSON nor text")}},
                          {id})},
        {"delete", write_operation(operation("deleteStudy", "studies", "Delete a study",
                                             "The study and every run of it, with their results, frames and files; "
                                             "running runs stop at their worker's next renewal.",
                                             {{"204", {{"description", "Deleted"}}}, {"404", not_found}}, {id}),
                                   auth, nullptr)}};
    paths["/v1/studies/{id}:cancel"] = {
        {"post", write_operation(operation("cancelStudy", "studies", "Cancel a study",
                                           "Every run: queued ones are cancelled at once, running ones stop at their "
                                           "worker's next check. Finished runs keep their results.",
                                           {{"200", json_response("Every run has ended", ref("StudyView"))},
                                            {"202", json_response("Running runs stop at their next check", ref("StudyView"))},
                                            {"404", not_found}},
                                           {id}),
                                 auth, nullptr)}};
    paths["/v1/studies/{id}/events"] = {
        {"get", operation("getStudyEvents", "studies", "Follow a study",
                          "Server-sent events: 'progress' (every run's status, progress, phase and ETA in s, and the "
                          "study's), 'status' (a run or the study changed state) and 'done' (nothing left to wait for; "
                          "the stream ends).",
                          {{"200", {{"description", "An event stream"},
                                    {"content", {{"text/event-stream", {{"schema", {{"type", "string"}}}}}}}}},
                           {"400", problem_response("A query parameter (this route takes none)")},
                           {"404", not_found},
                           {"503", problem_response("Too many event streams open; poll or retry later")}},
                          {id})}};
    paths["/v1/studies/{id}/charts/{name}.png"] = {
        {"get", operation("getStudyChart", "studies", "Draw a chart of a study",
                          "trajectory, lateral_force, attack_angle, pressure_profile (every succeeded run on one "
                          "chart), metrics (each "
                          "board's mean with its interval), or sweep (a sweep's response curves with the fitted line).",
                          {{"200", bytes_response("PNG", "image/png")},
                           {"404", problem_response("No such study or chart")},
                           {"409", problem_response("None of its runs has succeeded (pressure_profile: none has a profile)")},
                           {"503", problem_response("gnuplot is not installed, or a sweep chart of a study without a sweep")}},
                          {id, {{"name", "name"}, {"in", "path"}, {"required", true}, {"description", "the chart"},
                                {"schema", {{"type", "string"},
                                            {"enum", {"trajectory", "lateral_force", "attack_angle",
                                                      "pressure_profile", "metrics", "sweep"}}}}}})}};
}

void add_ops_paths(json& paths) {
    paths["/healthz"] = {{"get", operation("getHealth", "operations", "Liveness", "The process is alive.",
                                           {{"200", json_response("Alive", ref("Health"))}})}};
    paths["/readyz"] = {{"get", operation("getReadiness", "operations", "Readiness",
                                          "The store is reachable and writable, and the in-process workers alive.",
                                          {{"200", json_response("Ready", ref("Ready"))},
                                           {"503", problem_response("Not ready")}})}};
    paths["/metrics"] = {{"get", operation("getMetrics", "operations", "Prometheus metrics",
                                           "Jobs by status, queue depth, job seconds, particle steps per second, workers, requests.",
                                           {{"200", {{"description", "Prometheus text exposition"},
                                                     {"content", {{"text/plain", {{"schema", {{"type", "string"}}}}}}}}}})}};
    paths["/openapi.json"] = {{"get", operation("getOpenApi", "operations", "This document", "The API as OpenAPI 3.1.",
                                                {{"200", json_response("OpenAPI 3.1", {{"type", "object"}})}})}};
    paths["/"] = {{"get", operation("getPage", "page", "The web page", "Design, run and compare studies in a browser.",
                                    {{"200", {{"description", "HTML"},
                                              {"content", {{"text/html", {{"schema", {{"type", "string"}}}}}}}}}})}};
    paths["/web/{file}"] = {
        {"get", operation("getWebFile", "page", "A file of the web page", "Its scripts, stylesheet and the scenario schema.",
                          {{"200", {{"description", "The file"},
                                    {"content", {{"text/javascript", {{"schema", {{"type", "string"}}}}},
                                                 {"text/css", {{"schema", {{"type", "string"}}}}},
                                                 {"application/schema+json", {{"schema", {{"type", "object"}}}}}}}}},
                           {"404", problem_response("No such file")}},
                          {{{"name", "file"}, {"in", "path"}, {"required", true}, {"description", "file name, e.g. app.js"},
                            {"schema", {{"type", "string"}}}}})}};
}

}  // namespace

json openapi_document(bool auth) {
    json paths = json::object();
    add_run_paths(paths, auth);
    add_study_paths(paths, auth);
    add_board_paths(paths, auth);
    add_ops_paths(paths);
    return {
        {"openapi", "3.1.0"},
        {"info", {{"title", "snowdem"},
                  {"version", kVersion},
                  {"description", "DEM snowboard simulation as a batch service: submit board designs, follow them, "
                                  "read and compare the results."},
                  {"contact", {{"name", "snowdem"}, {"url", "https://snowdem.dev/"}}}}},
        {"servers", json::array({{{"url", "/"}, {"description", "this server"}}})},
        {"tags", json::array({{{"name", "runs"}, {"description", "One board on one bed"}},
                              {{"name", "studies"}, {"description", "Several boards on shared beds, compared"}},
                              {{"name", "boards"}, {"description", "Board designs saved by name"}},
                              {{"name", "operations"}, {"description", "Health, readiness, metrics, this document"}},
                              {{"name", "page"}, {"description", "The web page for designers"}}})},
        {"paths", paths},
        {"components", openapi_components()},
    };
}

}  // namespace snowdem::service
