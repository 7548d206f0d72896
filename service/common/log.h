#pragma once
// One line per event on stderr, timestamped; safe from any thread.
#include <string_view>

namespace snowdem::service {

void log_line(std::string_view who, std::string_view message);
/// Silences log_line (tests that expect noise).
void set_log_enabled(bool enabled);

}  // namespace snowdem::service
