#pragma once
// Helpers shared by the route handlers.
#include "service/api/api_types.h"
#include "service/api/service_context.h"

#include <cstdint>
#include <optional>
#include <string>

namespace snowdem::service {

/// A path id: a positive decimal integer without sign or leading zeros.
std::optional<std::int64_t> parse_id(const std::string& text);
ApiResponse not_found(const std::string& what);

/// 415 unless the body is declared JSON.
std::optional<ApiResponse> require_json_body(const ApiRequest& req);

enum class Format { json, csv, text };
/// Picks JSON (default) or `alternative` from the Accept header; nothing when neither is acceptable.
std::optional<Format> negotiate(const ApiRequest& req, Format alternative);
ApiResponse not_acceptable(const std::string& offered);

/// POST of a study or a run: validation, limits, Idempotency-Key, queue bound.
ApiResponse submit(ServiceContext& ctx, const ApiRequest& req, bool study);

}  // namespace snowdem::service
