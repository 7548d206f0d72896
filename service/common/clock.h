#pragma once
// Wall-clock time as the store keeps it: unix seconds, and RFC 3339 text for the API.
#include <string>

namespace snowdem::service {

/// Seconds since the unix epoch, with sub-second resolution.
double unix_now_s();
/// "2026-01-02T03:04:05.678Z".
std::string format_rfc3339(double unix_s);

}  // namespace snowdem::service
