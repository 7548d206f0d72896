#pragma once
// Bearer-token checks for writes, and the rule that a non-loopback bind needs a token.
#include <optional>
#include <string>
#include <string_view>

namespace snowdem::service {

/// Reads the token (surrounding whitespace trimmed). Throws when unreadable or empty.
std::string read_token_file(const std::string& path);

/// Compares in time that depends only on the lengths, not on where they differ.
bool constant_time_equal(std::string_view a, std::string_view b);

/// True when `authorization` is "Bearer <token>" (scheme case-insensitive).
bool bearer_matches(const std::optional<std::string>& authorization, std::string_view token);

/// 127.0.0.0/8, ::1, localhost.
bool is_loopback_host(std::string_view host);

}  // namespace snowdem::service
