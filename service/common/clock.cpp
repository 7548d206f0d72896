#include "service/common/clock.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>

namespace snowdem::service {

double unix_now_s() {
    using namespace std::chrono;
    return duration<double>(system_clock::now().time_since_epoch()).count();
}

std::string format_rfc3339(double unix_s) {
    const double whole = std::floor(unix_s);
    const std::time_t t = static_cast<std::time_t>(whole);
    int ms = static_cast<int>(std::lround((unix_s - whole) * 1000.0));
    if (ms > 999) ms = 999;
    std::tm tm{};
    gmtime_r(&t, &tm);
    char buf[64];
    std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", tm.tm_year + 1900, tm.tm_mon + 1,
                  tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec, ms);
    return buf;
}

}  // namespace snowdem::service
