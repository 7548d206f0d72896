#pragma once
// Helpers shared by the route handlers.
#include "service/api/api_types.h"
#include "service/api/service_context.h"

#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <variant>

namespace snowdem::service {

/// A path id: a positive decimal integer without sign or leading zeros.
std::optional<std::int64_t> parse_id(const std::string& text);
ApiResponse not_found(const std::string& what);

/// 400 bad-parameter naming the query parameter and what is wrong with it.
ApiResponse bad_parameter(const std::string& name, const std::string& message);
/// The page_size query parameter of a list: ctx.limits.default_page_size when
/// absent, else an integer from 1 to ctx.limits.max_page_size; a 400 otherwise.
std::variant<int, ApiResponse> page_size(const ServiceContext& ctx, const ApiRequest& req);
/// 400 naming every query parameter not in `known`: a misspelt filter must not
/// silently answer everything.
std::optional<ApiResponse> reject_unknown_query(const ApiRequest& req, std::initializer_list<std::string_view> known);

/// 415 unless the body is declared JSON.
std::optional<ApiResponse> require_json_body(const ApiRequest& req);

enum class Format { json, csv, text };
/// Picks JSON (default) or `alternative` from the Accept header; nothing when neither is acceptable.
std::optional<Format> negotiate(const ApiRequest& req, Format alternative);
ApiResponse not_acceptable(const std::string& offered);

/// POST of a study or a run: validation, limits, Idempotency-Key, queue bound.
ApiResponse submit(ServiceContext& ctx, const ApiRequest& req, bool study);

}  // namespace snowdem::service
