#include "service/api/page_token.h"

#include <charconv>

namespace snowdem::service {
namespace {
constexpr const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_";

int decode_char(char c) {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '-') return 62;
    if (c == '_') return 63;
    return -1;
}
}  // namespace

std::string base64url_encode(const std::string& bytes) {
    std::string out;
    unsigned bits = 0;
    int nbits = 0;
    for (unsigned char c : bytes) {
        bits = (bits << 8) | c;
        nbits += 8;
        while (nbits >= 6) {
            nbits -= 6;
            out += kAlphabet[(bits >> nbits) & 63];
        }
    }
    if (nbits > 0) out += kAlphabet[(bits << (6 - nbits)) & 63];
    return out;
}

std::optional<std::string> base64url_decode(const std::string& text) {
    std::string out;
    unsigned bits = 0;
    int nbits = 0;
    for (char c : text) {
        const int v = decode_char(c);
        if (v < 0) return std::nullopt;
        bits = (bits << 6) | static_cast<unsigned>(v);
        nbits += 6;
        if (nbits >= 8) {
            nbits -= 8;
            out += static_cast<char>((bits >> nbits) & 0xff);
        }
    }
    return out;
}

std::string encode_page_token(const PagePosition& p) {
    return base64url_encode("v1:" + std::to_string(p.after_id) + ":" + p.filter);
}

std::optional<PagePosition> decode_page_token(const std::string& token) {
    if (token.empty() || token.size() > 512) return std::nullopt;
    const auto raw = base64url_decode(token);
    if (!raw || raw->rfind("v1:", 0) != 0) return std::nullopt;
    const auto colon = raw->find(':', 3);
    if (colon == std::string::npos) return std::nullopt;
    PagePosition p;
    const char* first = raw->data() + 3;
    const char* last = raw->data() + colon;
    const auto [ptr, ec] = std::from_chars(first, last, p.after_id);
    if (ec != std::errc() || ptr != last || p.after_id < 0) return std::nullopt;
    p.filter = raw->substr(colon + 1);
    return p;
}

}  // namespace snowdem::service
