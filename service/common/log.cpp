#include "service/common/log.h"

#include "service/common/clock.h"

#include <atomic>
#include <cstdio>
#include <mutex>
#include <string>

namespace snowdem::service {
namespace {
std::mutex g_mutex;
std::atomic<bool> g_enabled{true};
}  // namespace

void set_log_enabled(bool enabled) { g_enabled = enabled; }

void log_line(std::string_view who, std::string_view message) {
    if (!g_enabled) return;
    const std::string line = format_rfc3339(unix_now_s()) + " " + std::string(who) + ": " + std::string(message) + "\n";
    std::lock_guard lock(g_mutex);
    std::fputs(line.c_str(), stderr);
}

}  // namespace snowdem::service
