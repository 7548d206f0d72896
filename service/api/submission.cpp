#include "service/api/submission.h"

#include "service/api/problem.h"
#include "service/store/study_looks.h"
#include "solver/study_comparison.h"
#include "schema/scenario_codec.h"
#include "solver/run_sweep.h"
#include "solver/snow_bed.h"

#include <nlohmann/json.hpp>

namespace snowdem::service {
namespace {

using nlohmann::json;

json field_error(const std::string& pointer, const std::string& message) {
    return {{"pointer", pointer}, {"message", message}};
}

/// Errors for the service's own bounds; `prefix` is "" for a study body, "/scenario" for a run body.
json limit_errors(const solver::Study& study, const Limits& limits, const std::string& prefix, bool single_run) {
    json errors = json::array();
    const auto count = solver::estimate_particle_count(study.snow, study.bed);
    const long particles = count.mobile + count.fixed;
    if (particles > limits.max_particles)
        errors.push_back(field_error(prefix + "/bed",
            "the bed would hold " + std::to_string(particles) + " particles, above this service's limit of " +
            std::to_string(limits.max_particles) +
            " (reduce bed/length_m, bed/width_m or bed/layers, or raise snow/particle_diameter_m)"));
    // each board's run: a sweep of run.duration_s gives each its own
    for (std::size_t k = 0; k < study.boards.size(); ++k) {
        const double duration_s = solver::run_of_board(study, k).duration_s;
        if (duration_s <= limits.max_duration_s) continue;
        const bool swept = study.sweep.field == "run.duration_s";
        errors.push_back(field_error(swept ? "/sweep/values/" + std::to_string(k) : prefix + "/run/duration_s",
            json(duration_s).dump() + " s is above this service's limit of " + json(limits.max_duration_s).dump() + " s"));
        if (!swept) break;  // the same for every board
    }
    if (static_cast<int>(study.boards.size()) > limits.max_boards)
        errors.push_back(field_error("/boards", std::to_string(study.boards.size()) +
            " boards are above this service's limit of " + std::to_string(limits.max_boards)));
    if (single_run && study.bed_count != 1)
        errors.push_back(field_error(prefix + "/bed_count",
            "a single run uses one bed (bed_count must be 1); submit a study to POST /v1/studies for several beds"));
    else if (study.bed_count > limits.max_bed_count)
        errors.push_back(field_error(prefix + "/bed_count", std::to_string(study.bed_count) +
            " beds are above this service's limit of " + std::to_string(limits.max_bed_count)));
    if (solver::until_resolved(study) && study.compare.max_bed_count > limits.max_bed_count)
        errors.push_back(field_error("/compare/max_bed_count", std::to_string(study.compare.max_bed_count) +
            " beds are above this service's limit of " + std::to_string(limits.max_bed_count)));
    return errors;
}

PreparedSubmission prepare(const std::string& body, const Limits& limits, bool single_run) {
    PreparedSubmission out;
    // Syntax first (400); the codec then judges the content (422).
    const json parsed = json::parse(body, nullptr, /*allow_exceptions=*/false);
    if (parsed.is_discarded()) {
        std::string why;
        try {
            const json ignored = json::parse(body);
            (void)ignored;
        } catch (const json::exception& e) {
            why = e.what();
        }
        out.rejection = problem(400, "malformed-json", "The request body is not valid JSON", why,
                                json::array({field_error("", why)}));
        return out;
    }
    if (!parsed.is_object()) {
        out.rejection = validation_problem("the body must be a JSON object",
                                           json::array({field_error("", "expected an object")}));
        return out;
    }
    auto decoded = single_run ? schema::decode_run_request_text(body) : schema::decode_study_text(body);
    if (!decoded.ok()) {
        out.rejection = validation_problem(
            std::to_string(decoded.errors.size()) + " field(s) are not valid; see errors",
            schema::encode_errors(decoded.errors));
        return out;
    }
    const solver::Study& study = *decoded.value;
    const std::string prefix = single_run ? "/scenario" : "";
    if (json errors = limit_errors(study, limits, prefix, single_run); !errors.empty()) {
        out.rejection = validation_problem("the request is beyond this service's limits", errors);
        return out;
    }
    out.request_json = parsed.dump();
    if (!single_run)
        out.study = NewStudy{study.name, out.request_json, schema::encode_study(study).dump(), study.bed_count};
    out.runs = runs_for_beds(study, 0, study.bed_count, single_run ? out.request_json : "");
    return out;
}

}  // namespace

PreparedSubmission prepare_study(const std::string& body, const Limits& limits) {
    return prepare(body, limits, false);
}

PreparedSubmission prepare_run(const std::string& body, const Limits& limits) {
    return prepare(body, limits, true);
}

}  // namespace snowdem::service
