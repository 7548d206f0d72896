#include "api_types.h"

namespace snowdem::service {

std::optional<std::string> ApiRequest::header(const std::string& lower_name) const {
    auto it = headers.find(lower_name);
    if (it == headers.end()) return std::nullopt;
    return it->second;
}

std::optional<std::string> ApiRequest::query_param(const std::string& name) const {
    auto it = query.find(name);
    if (it == query.end()) return std::nullopt;
    return it->second;
}

std::string route_regex(const std::string& path_template) {
    std::string re;
    for (std::size_t i = 0; i < path_template.size(); ++i) {
        const char c = path_template[i];
        if (c == '{') {
            const auto close = path_template.find('}', i);
            re += "([^/]+?)";
            i = close == std::string::npos ? path_template.size() : close;
        } else if (std::string_view(".^$|()[]*+?\\").find(c) != std::string_view::npos) {
            re += '\\';
            re += c;
        } else {
            re += c;
        }
    }
    return re;
}

}  // namespace snowdem::service
