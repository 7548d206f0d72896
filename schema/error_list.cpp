#include "error_list.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace snowdem::schema {

void ErrorList::add(std::string pointer, std::string message) {
    if (errors_.size() >= kMaxErrors) {
        ++dropped_;
        return;
    }
    errors_.push_back({valid_utf8(pointer), valid_utf8(message)});
}

std::vector<FieldError> ErrorList::take() {
    std::vector<FieldError> out = std::move(errors_);
    if (dropped_ > 0) out.push_back({"", std::to_string(dropped_) + " more errors not shown"});
    errors_.clear();
    dropped_ = 0;
    return out;
}

std::string child_pointer(std::string_view parent, std::string_view token) {
    std::string out(parent);
    out.reserve(parent.size() + token.size() + 1);
    out += '/';
    for (char c : token) {
        if (c == '~') out += "~0";
        else if (c == '/') out += "~1";
        else out += c;
    }
    return out;
}

std::string child_pointer(std::string_view parent, std::size_t index) {
    return std::string(parent) + "/" + std::to_string(index);
}

std::string format_number(double value) {
    if (std::isnan(value)) return "NaN";
    if (std::isinf(value)) return value > 0 ? "Infinity" : "-Infinity";
    char text[40];
    if (std::floor(value) == value && std::fabs(value) < 1e15) {  // whole numbers as written: 20, not 2e+01
        std::snprintf(text, sizeof text, "%.0f", value);
        return text;
    }
    for (int digits = 1; digits <= 17; ++digits) {
        std::snprintf(text, sizeof text, "%.*g", digits, value);
        if (std::strtod(text, nullptr) == value) break;
    }
    return text;
}

std::string describe_value(const nlohmann::json& value) {
    constexpr std::size_t kShown = 40;
    switch (value.type()) {
        case nlohmann::json::value_t::object: return "an object";
        case nlohmann::json::value_t::array: return "an array";
        case nlohmann::json::value_t::binary: return "binary data";
        case nlohmann::json::value_t::discarded: return "nothing";
        case nlohmann::json::value_t::number_float: return format_number(value.get<double>());
        case nlohmann::json::value_t::string: {
            const auto& s = value.get_ref<const std::string&>();
            nlohmann::json shown = valid_utf8(s.size() > kShown ? s.substr(0, kShown) : s);
            return shown.dump() + (s.size() > kShown ? "..." : "");
        }
        default: return value.dump();
    }
}

std::string valid_utf8(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
    std::size_t i = 0;
    while (i < text.size()) {
        const unsigned char c = byte(i);
        // length of the sequence and the allowed range of its second byte (RFC 3629 table)
        std::size_t len = 0;
        unsigned char lo = 0x80, hi = 0xBF;
        if (c < 0x80) len = 1;
        else if (c >= 0xC2 && c <= 0xDF) len = 2;
        else if (c == 0xE0) len = 3, lo = 0xA0;
        else if (c == 0xED) len = 3, hi = 0x9F;
        else if (c >= 0xE1 && c <= 0xEF) len = 3;
        else if (c == 0xF0) len = 4, lo = 0x90;
        else if (c == 0xF4) len = 4, hi = 0x8F;
        else if (c >= 0xF1 && c <= 0xF3) len = 4;
        bool ok = len > 0 && i + len <= text.size();
        for (std::size_t k = 1; ok && k < len; ++k) {
            const unsigned char b = byte(i + k);
            ok = k == 1 ? (b >= lo && b <= hi) : (b >= 0x80 && b <= 0xBF);
        }
        if (ok) {
            out.append(text.substr(i, len));
            i += len;
        } else {
            out += "\xEF\xBF\xBD";  // U+FFFD
            ++i;
        }
    }
    return out;
}

}  // namespace snowdem::schema
