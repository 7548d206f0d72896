#include "service/api/auth.h"

#include <cctype>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace snowdem::service {

std::string read_token_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read token file '" + path + "'");
    std::ostringstream ss;
    ss << in.rdbuf();
    std::string t = ss.str();
    const auto first = t.find_first_not_of(" \t\r\n");
    if (first == std::string::npos) throw std::runtime_error("token file '" + path + "' is empty");
    t = t.substr(first, t.find_last_not_of(" \t\r\n") - first + 1);
    for (unsigned char c : t)
        if (c < 0x21 || c > 0x7e)
            throw std::runtime_error("token file '" + path + "' must hold one token of printable ASCII characters");
    return t;
}

bool constant_time_equal(std::string_view a, std::string_view b) {
    // Every byte of b is visited whatever a holds; the length difference is folded in.
    volatile unsigned char diff = static_cast<unsigned char>(a.size() != b.size());
    const std::size_t n = a.size();
    for (std::size_t i = 0; i < b.size(); ++i)
        diff = diff | static_cast<unsigned char>((n ? static_cast<unsigned char>(a[i % n]) : 0) ^
                                                 static_cast<unsigned char>(b[i]));
    return diff == 0 && !b.empty();
}

bool bearer_matches(const std::optional<std::string>& authorization, std::string_view token) {
    if (!authorization || authorization->size() < 7) return false;
    std::string scheme = authorization->substr(0, 7);
    for (char& c : scheme) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (scheme != "bearer ") return false;
    std::string_view given(*authorization);
    given.remove_prefix(7);
    while (!given.empty() && given.front() == ' ') given.remove_prefix(1);
    while (!given.empty() && (given.back() == ' ' || given.back() == '\t')) given.remove_suffix(1);
    return constant_time_equal(given, token);
}

bool is_loopback_host(std::string_view host) {
    if (host == "localhost" || host == "::1" || host == "[::1]") return true;
    if (host.rfind("127.", 0) != 0) return false;
    // 127.a.b.c with digits and dots only
    int dots = 0;
    for (char c : host) {
        if (c == '.') ++dots;
        else if (!std::isdigit(static_cast<unsigned char>(c))) return false;
    }
    return dots == 3;
}

}  // namespace snowdem::service
