#pragma once
// Opaque page tokens of GET /v1/runs: base64url of the position and the
// filter it was made for, so a token cannot be replayed with another filter.
#include <cstdint>
#include <optional>
#include <string>

namespace snowdem::service {

struct PagePosition {
    std::int64_t after_id = 0;
    std::string filter;  ///< fingerprint of the query's filters
};

std::string encode_page_token(const PagePosition& p);
/// Nothing for a token this service did not make.
std::optional<PagePosition> decode_page_token(const std::string& token);

std::string base64url_encode(const std::string& bytes);
std::optional<std::string> base64url_decode(const std::string& text);

}  // namespace snowdem::service
