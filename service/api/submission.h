#pragma once
// Turning a POST body into rows to enqueue: decode and validate through the
// schema codec, check the service limits, and split a study into runs (one
// board on one bed each, board-major).
#include "service/api/api_types.h"
#include "service/api/limits.h"
#include "service/store/store_types.h"

#include <optional>
#include <string>
#include <vector>

namespace snowdem::service {

struct PreparedSubmission {
    std::optional<ApiResponse> rejection;  ///< set: answer this (400/422) and write nothing
    std::string request_json;              ///< canonical body
    std::optional<NewStudy> study;         ///< POST /v1/studies
    std::vector<NewRun> runs;
};

/// POST /v1/studies: the body is a study document.
PreparedSubmission prepare_study(const std::string& body, const Limits& limits);
/// POST /v1/runs: {"board": {...}, "scenario": {...optional}}.
PreparedSubmission prepare_run(const std::string& body, const Limits& limits);

}  // namespace snowdem::service
