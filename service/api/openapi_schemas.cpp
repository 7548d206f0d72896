// The OpenAPI document's components: every body the API answers, field by
// field as json_views.cpp and results_codec.cpp write them, and the request
// bodies taken from the scenario schema built into the binary.
#include "service/api/openapi_schemas.h"

#include "service/web/web_files.h"

#include <cctype>
#include <stdexcept>

namespace snowdem::service {

using nlohmann::json;

namespace {

json ref(const std::string& name) { return {{"$ref", "#/components/schemas/" + name}}; }
json typed(const json& type, const std::string& description) { return {{"type", type}, {"description", description}}; }
json nullable(const std::string& type, const std::string& description) {
    return typed(json::array({type, "null"}), description);
}
json time_or_null(const std::string& description) {
    return {{"type", {"string", "null"}}, {"format", "date-time"}, {"description", description}};
}
json object(json properties, std::vector<std::string> required, const std::string& description) {
    return {{"type", "object"}, {"description", description}, {"properties", std::move(properties)},
            {"required", std::move(required)}};
}
json interval(const std::string& description) {
    return {{"type", "array"}, {"minItems", 2}, {"maxItems", 2}, {"items", {{"type", {"number", "null"}}}},
            {"description", description}};
}

// "board_flex" -> "ScenarioBoardFlex"
std::string component_name(const std::string& def) {
    std::string out = "Scenario";
    bool up = true;
    for (char c : def) {
        if (c == '_') { up = true; continue; }
        out += up ? static_cast<char>(std::toupper(static_cast<unsigned char>(c))) : c;
        up = false;
    }
    return out;
}

// Points the schema's "#/$defs/x" references at the components they become.
void rewrite_refs(json& node) {
    if (node.is_object()) {
        for (auto& [key, value] : node.items()) {
            if (key == "$ref" && value.is_string()) {
                const std::string r = value.get<std::string>();
                const std::string prefix = "#/$defs/";
                if (r.rfind(prefix, 0) == 0) value = "#/components/schemas/" + component_name(r.substr(prefix.size()));
            } else {
                rewrite_refs(value);
            }
        }
    } else if (node.is_array()) {
        for (json& v : node) rewrite_refs(v);
    }
}

/// Study (the root of schema/scenario.schema.json) and a component per $defs entry.
void add_scenario_schemas(json& schemas) {
    const WebFile* file = nullptr;
    for (const WebFile& f : embedded_web_files())
        if (f.name == "scenario.schema.json") file = &f;
    if (!file) throw std::logic_error("scenario.schema.json is not embedded");
    json root = json::parse(file->body);
    json defs = root.at("$defs");
    // $id would rebase the references; $schema is the document's own (OpenAPI 3.1 is 2020-12)
    for (const char* key : {"$defs", "$id", "$schema"}) root.erase(key);
    rewrite_refs(root);
    // A $ref's siblings are dropped by tools that read it as OpenAPI 3.0 does: allOf keeps them.
    root["allOf"] = json::array({json{{"$ref", root.at("$ref")}}});
    root.erase("$ref");
    schemas["Study"] = root;
    for (auto& [name, def] : defs.items()) {
        rewrite_refs(def);
        // a required key is always given: its default (the solver's empty value) would not be valid
        if (def.contains("required") && def.contains("properties"))
            for (const auto& key : def["required"])
                def["properties"][key.get<std::string>()].erase("default");
        schemas[component_name(name)] = def;
    }
}

json summary_schema() {
    const auto n = [](const std::string& d) { return nullable("number", d); };
    return object({{"final_lateral_m", n("lateral position Y at the end (m)")},
                   {"max_lateral_m", n("largest |Y| (m)")},
                   {"max_abs_force_Y_N", n("peak lateral snow force (N)")},
                   {"mean_attack_angle_deg", n("mean attack angle after the steering phase (deg)")},
                   {"mean_edge_angle_deg", n("mean edge angle after the steering phase (deg)")},
                   {"sink_m", n("mean sink of the base (m)")},
                   {"turn_radius_m", n("steady turn radius (m); null: no steady turn")},
                   {"skid", {{"type", "string"}, {"enum", {"skid", "carve"}}, {"description", "by the mean attack angle"}}},
                   {"left_slope", typed("boolean", "the board left the bed")},
                   {"left_slope_t_s", n("when it left (s)")},
                   {"steps", typed("integer", "time steps")},
                   {"particles", typed("integer", "particles of the bed")},
                   {"wall_s", n("wall-clock time of the run (s)")},
                   {"particle_steps_per_s", n("particles x steps / wall_s")},
                   {"seed", typed("integer", "the bed's seed")},
                   {"version", typed("string", "snowdem's version")}},
                  {"final_lateral_m", "max_lateral_m", "max_abs_force_Y_N", "mean_attack_angle_deg", "mean_edge_angle_deg",
                   "sink_m", "turn_radius_m", "skid", "left_slope", "left_slope_t_s", "steps", "particles", "wall_s",
                   "particle_steps_per_s", "seed", "version"},
                  "A succeeded run's summary");
}

json run_schema(const json& status) {
    json links = object({{"self", typed("string", "this run")},
                         {"cancel", typed("string", "POST here to cancel")},
                         {"timeseries", typed("string", "every output step")},
                         {"averages", typed("string", "the 0.1 s averages")},
                         {"pressure_profile", typed("string", "the contact force along the board's length")},
                         {"frames", typed("string", "the rendered frames")},
                         {"study", typed("string", "the study it belongs to, if any")}},
                        {"self", "cancel", "timeseries", "averages", "pressure_profile", "frames"}, "Related resources");
    return object(
        {{"id", typed("integer", "run id")},
         {"study_id", nullable("integer", "the study it belongs to; null for a run submitted alone")},
         {"board", typed("string", "board name")},
         {"board_index", typed("integer", "the board's place in the study, from 0")},
         {"bed_index", {{"type", "integer"}, {"minimum", 1}, {"description", "the bed it runs on, from 1"}}},
         {"bed_key", typed("string", "runs with the same key start from the same settled bed")},
         {"status", status},
         {"progress", {{"type", "number"}, {"minimum", 0}, {"maximum", 1}, {"description", "simulated time done / duration"}}},
         {"phase", nullable("string", "what the worker is doing: the bed, settling, the run, rendering")},
         {"attempts", typed("integer", "claims so far")},
         {"max_attempts", typed("integer", "claims before it fails")},
         {"cancel_requested", typed("boolean", "a cancel is pending: the worker stops at its next check")},
         {"worker", nullable("string", "the worker holding its lease")},
         {"created_at", {{"type", "string"}, {"format", "date-time"}, {"description", "when it was queued"}}},
         {"started_at", time_or_null("when its last attempt started")},
         {"finished_at", time_or_null("when it finished")},
         {"elapsed_s", nullable("number", "seconds since it started, or its run time once finished (s)")},
         {"error", nullable("string", "why it failed")},
         {"links", links},
         {"summary", {{"description", "GET /v1/runs/{id} only, once succeeded: the CLI's summary.json"},
                      {"oneOf", {summary_schema(), {{"type", "null"}}}}}},
         {"scenario", nullable("object", "GET /v1/runs/{id} only: the study of this one board")}},
        {"id", "study_id", "board", "board_index", "bed_index", "bed_key", "status", "progress", "phase", "attempts",
         "max_attempts", "cancel_requested", "worker", "created_at", "started_at", "finished_at", "elapsed_s", "error",
         "links"},
        "A run: one board on one bed");
}

/// The fields a study's view and its entry in the list share.
json study_fields(const json& status) {
    return {{"id", typed("integer", "study id")},
            {"name", typed("string", "study name")},
            {"status", status},
            {"bed_count", typed("integer", "beds each board runs on")},
            {"created_at", {{"type", "string"}, {"format", "date-time"}, {"description", "when it was queued"}}},
            {"links", object({{"self", typed("string", "this study")}, {"runs", typed("string", "its runs")}},
                             {"self", "runs"}, "Related resources")}};
}

json study_view_schema(const json& status) {
    json stat = object({{"mean", nullable("number", "mean over the beds")},
                        {"stddev", nullable("number", "spread over the beds")},
                        {"ci95", interval("the mean's interval")},
                        {"n", typed("integer", "beds with a value")}},
                       {"mean", "stddev", "ci95", "n"}, "One metric over the beds");
    json board_stats = object({{"board", typed("string", "board name")}}, {"board", "left_slope_count"},
                              "A board's metrics over the beds, each in the unit its key names");
    for (const char* m : {"final_lateral_m", "max_lateral_m", "max_abs_force_Y_N", "mean_attack_angle_deg",
                          "mean_edge_angle_deg", "sink_m", "turn_radius_m"}) {
        board_stats["properties"][m] = stat;
        board_stats["required"].push_back(m);
    }
    board_stats["properties"]["left_slope_count"] = typed("integer", "beds on which the board left the slope");
    json comparison = object(
        {{"a", typed("string", "board a")},
         {"b", typed("string", "board b")},
         {"metric", typed("string", "the metric's key")},
         {"difference", nullable("number", "mean of a - b, bed by bed")},
         {"ci95", interval("the difference's interval")},
         {"verdict", {{"type", "string"}, {"enum", {"greater", "less", "equivalent", "unresolved"}},
                      {"description", "a above b, below, within the margin, or not yet told apart"}}},
         {"members", nullable("integer", "beds that would resolve it")},
         {"n", typed("integer", "beds compared")},
         {"effect_size", nullable("number", "difference / its spread")}},
        {"a", "b", "metric", "difference", "ci95", "verdict", "members", "n", "effect_size"},
        "Board a against board b on one metric");
    json study_run = object({{"id", typed("integer", "run id")},
                             {"board", typed("string", "board name")},
                             {"bed_index", {{"type", "integer"}, {"minimum", 1}, {"description", "the bed, from 1"}}},
                             {"status", status},
                             {"progress", {{"type", "number"}, {"minimum", 0}, {"maximum", 1}, {"description", "0 to 1"}}},
                             {"href", typed("string", "the run")}},
                            {"id", "board", "bed_index", "status", "progress", "href"}, "One run of the study");
    json properties = study_fields(status);
    properties.update({
        {"run_ids", {{"type", "array"}, {"items", {{"type", "integer"}}}, {"description", "board-major order"}}},
        {"runs", {{"type", "array"}, {"items", study_run}, {"description", "board-major order"}}},
        {"complete", typed("boolean", "no run is queued or running")},
        {"succeeded", typed("integer", "runs that succeeded")},
        {"table", {{"type", {"array", "null"}}, {"items", board_stats}, {"description", "null until a run succeeded"}}},
        {"comparisons", {{"type", {"array", "null"}}, {"items", comparison}, {"description", "null until a run succeeded"}}},
        {"sweep", nullable("object", "a sweep's response of each metric to the swept field")},
        {"scenario", {{"description", "the study as submitted"}, {"oneOf", {ref("Study"), {{"type", "null"}}}}}},
    });
    return object(std::move(properties),
                  {"id", "name", "status", "bed_count", "created_at", "run_ids", "runs", "complete", "succeeded", "table",
                   "comparisons", "sweep", "scenario", "links"},
                  "A study's runs, its table over the beds and its comparisons");
}

/// One study of GET /v1/studies: its runs counted, not listed.
json study_list_item_schema(const json& status) {
    json counts = object(json::object(), {"total", "queued", "running", "succeeded", "failed", "cancelled"}, "Its runs by status");
    counts["properties"]["total"] = typed("integer", "every run of the study");
    for (const char* s : {"queued", "running", "succeeded", "failed", "cancelled"})
        counts["properties"][s] = typed("integer", std::string("runs ") + s);
    json properties = study_fields(status);
    properties["runs"] = counts;
    properties["metric"] = object({{"name", typed("string", "the metric's key in the study's table")},
                                   {"mean", nullable("number", "its mean over the study's succeeded runs, in the key's "
                                                               "unit; null without one")}},
                                  {"name", "mean"}, "Listed when the list is sorted by a metric");
    return object(std::move(properties), {"id", "name", "status", "bed_count", "created_at", "runs", "links"},
                  "A study of the list");
}

}  // namespace

json openapi_components() {
    const json status = {{"type", "string"},
                         {"enum", {"queued", "running", "succeeded", "failed", "cancelled"}},
                         {"description", "queued -> running -> succeeded | failed | cancelled"}};
    json problem = object(
        {{"type", typed("string", "https://snowdem.dev/problems/<slug>")},
         {"title", typed("string", "short summary")},
         {"status", typed("integer", "the HTTP status")},
         {"detail", typed("string", "what went wrong")},
         {"errors", {{"type", "array"},
                     {"description", "one entry a field or parameter at fault"},
                     {"items", {{"type", "object"},
                                {"properties", {{"pointer", typed("string", "RFC 6901 pointer into the body")},
                                                {"parameter", typed("string", "the query parameter")},
                                                {"message", typed("string", "what is wrong with it")}}},
                                {"required", {"message"}}}}}}},
        {"type", "title", "status"}, "RFC 9457 problem details");
    json rows = object({{"columns", {{"type", "array"}, {"items", {{"type", "string"}}}, {"description", "column names, unit in each"}}},
                        {"rows", {{"type", "array"},
                                  {"items", {{"type", "array"}, {"items", {{"type", {"number", "null"}}}}}},
                                  {"description", "one array a row, in the columns' order"}}}},
                       {"columns", "rows"}, "A table of numbers, as the CLI's CSV");
    const auto per_bin = [](const std::string& what) {
        return json{{"type", "array"}, {"items", {{"type", {"number", "null"}}}}, {"description", what}};
    };
    json pressure_profile =
        object({{"x_m", per_bin("each length bin's centre, body frame, tail first (m)")},
                {"base_N_m", per_bin("the base's normal force per length in each bin (N/m)")},
                {"edge_N_m", per_bin("the edges' and rims' normal force per length in each bin (N/m)")},
                {"samples", typed("integer", "samples averaged (t >= steering_end_s); 0: none stored")}},
               {"x_m", "base_N_m", "edge_N_m", "samples"},
               "The contacts' normal force along the board's length, averaged over the summary's window");
    json frame = object({{"n", typed("integer", "frame number from 0")},
                         {"t_s", typed("number", "simulated time (s)")},
                         {"bytes", typed("integer", "PNG size")},
                         {"href", typed("string", "the PNG")}},
                        {"n", "t_s", "bytes", "href"}, "One rendered frame");
    json schemas = {
        {"Problem", problem},
        {"RunStatus", status},
        {"Run", run_schema(ref("RunStatus"))},
        {"RunList", object({{"runs", {{"type", "array"}, {"items", ref("Run")}, {"description", "oldest first"}}},
                            {"next_page_token", nullable("string", "pass as page_token for the next page; null on the last")}},
                           {"runs", "next_page_token"}, "A page of runs")},
        {"RunAccepted", object({{"id", typed("integer", "run id")},
                                {"status", ref("RunStatus")},
                                {"links", object({{"self", typed("string", "the run")},
                                                  {"cancel", typed("string", "POST here to cancel")},
                                                  {"timeseries", typed("string", "every output step")},
                                                  {"averages", typed("string", "the 0.1 s averages")}},
                                                 {"self", "cancel", "timeseries", "averages"}, "Related resources")}},
                               {"id", "status", "links"}, "A queued run")},
        {"StudyAccepted", object({{"id", typed("integer", "study id")},
                                  {"status", ref("RunStatus")},
                                  {"run_ids", {{"type", "array"}, {"items", {{"type", "integer"}}}, {"description", "board-major order"}}},
                                  {"links", object({{"self", typed("string", "the study")}, {"runs", typed("string", "its runs")}},
                                                   {"self", "runs"}, "Related resources")}},
                                 {"id", "status", "run_ids", "links"}, "A queued study")},
        {"StudyView", study_view_schema(ref("RunStatus"))},
        {"StudyList", object({{"studies", {{"type", "array"}, {"items", study_list_item_schema(ref("RunStatus"))},
                                           {"description", "in the order asked"}}},
                              {"next_page_token", nullable("string", "pass as page_token for the next page; null on the last")}},
                             {"studies", "next_page_token"}, "A page of studies")},
        {"SavedBoard", object({{"id", typed("integer", "saved board id")},
                               {"name", typed("string", "its name, unique among saved boards")},
                               {"board", ref("ScenarioBoard")},
                               {"created_at", {{"type", "string"}, {"format", "date-time"}, {"description", "when it was saved"}}},
                               {"links", object({{"self", typed("string", "this board")}}, {"self"}, "Related resources")}},
                              {"id", "name", "board", "created_at", "links"}, "A board design saved by name")},
        {"BoardList", object({{"boards", {{"type", "array"}, {"items", ref("SavedBoard")}, {"description", "by name"}}},
                              {"next_page_token", nullable("string", "pass as page_token for the next page; null on the last")}},
                             {"boards", "next_page_token"}, "A page of saved boards")},
        {"RunRequest", {{"type", "object"},
                        {"description", "One board, and optionally the study's other settings"},
                        {"required", {"board"}},
                        {"properties", {{"board", ref("ScenarioBoard")},
                                        {"scenario", {{"$ref", "#/components/schemas/ScenarioSettings"},
                                                      {"unevaluatedProperties", false}}}}},
                        {"additionalProperties", false}}},
        {"Rows", rows},
        {"PressureProfile", pressure_profile},
        {"FrameList", object({{"run_id", typed("integer", "run id")},
                              {"status", ref("RunStatus")},
                              {"frames", {{"type", "array"}, {"items", frame}, {"description", "in time order"}}}},
                             {"run_id", "status", "frames"}, "A run's rendered frames")},
        {"Health", object({{"status", typed("string", "ok")}, {"version", typed("string", "snowdem's version")}},
                          {"status", "version"}, "The process is alive")},
        {"Ready", object({{"status", typed("string", "ready")},
                          {"checks", object({{"store", typed("string", "ok, read-only or unreachable")},
                                             {"workers", object({{"configured", typed("integer", "in-process workers")},
                                                                 {"alive", typed("integer", "of them alive")}},
                                                                {"configured", "alive"}, "In-process workers")}},
                                            {"store", "workers"}, "Each check")}},
                         {"status", "checks"}, "Ready to accept runs")},
    };
    add_scenario_schemas(schemas);
    return {{"schemas", schemas}, {"securitySchemes", {{"bearer", {{"type", "http"}, {"scheme", "bearer"}}}}}};
}

}  // namespace snowdem::service
