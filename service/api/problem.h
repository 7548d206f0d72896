#pragma once
// Errors as application/problem+json (RFC 9457): type, title, status, detail,
// and for validation errors an `errors` array of {pointer, message}.
#include "service/api/api_types.h"

#include <nlohmann/json.hpp>

#include <string>

namespace snowdem::service {

inline constexpr const char* kProblemContentType = "application/problem+json";

/// A problem response. `type_slug` becomes "https://snowdem.dev/problems/<slug>".
ApiResponse problem(int status, const std::string& type_slug, const std::string& title,
                    const std::string& detail, const nlohmann::json& errors = nullptr);

/// 422 with one {pointer, message} per field error.
ApiResponse validation_problem(const std::string& detail, const nlohmann::json& errors);

/// The standard title of an HTTP status ("Not Found").
const char* status_title(int status);

/// A JSON response, indented to read with curl unless `compact` (bulk results).
ApiResponse json_response(int status, const nlohmann::json& body, bool compact = false);

}  // namespace snowdem::service
