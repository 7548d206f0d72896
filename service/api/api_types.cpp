#include "service/api/api_types.h"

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

bool match_route(const std::string& path_template, const std::string& path, std::vector<std::string>* params) {
    std::vector<std::string> captured;
    std::size_t t = 0, p = 0;
    while (t < path_template.size()) {
        if (path_template[t] != '{') {
            if (p >= path.size() || path[p] != path_template[t]) return false;
            ++t, ++p;
            continue;
        }
        const std::size_t close = path_template.find('}', t);
        if (close == std::string::npos) return false;
        t = close + 1;
        // the literal that ends the placeholder: up to the next '{' or '/' of the template, or the end
        std::size_t lit_end = t;
        while (lit_end < path_template.size() && path_template[lit_end] != '/' && path_template[lit_end] != '{') ++lit_end;
        const std::string literal = path_template.substr(t, lit_end - t);
        const std::size_t seg_end = std::min(path.find('/', p), path.size());
        // the placeholder takes the rest of the segment less the literal that must end it
        std::size_t value_end = seg_end;
        if (!literal.empty()) {
            if (seg_end - p < literal.size() + 1) return false;
            value_end = seg_end - literal.size();
            if (path.compare(value_end, literal.size(), literal) != 0) return false;
        }
        if (value_end <= p) return false;
        captured.push_back(path.substr(p, value_end - p));
        p = value_end;
    }
    if (p != path.size()) return false;
    params->insert(params->end(), captured.begin(), captured.end());
    return true;
}

}  // namespace snowdem::service
