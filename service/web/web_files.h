#pragma once
// The web page's files, built into the binary from service/web/static and
// schema/scenario.schema.json, so `snowdem serve` needs nothing beside it.
#include <string_view>
#include <vector>

namespace snowdem::service {

struct WebFile {
    std::string_view name;          ///< "index.html", "app.js", "scenario.schema.json"
    std::string_view content_type;  ///< "text/javascript; charset=utf-8"
    std::string_view body;
};

/// Every embedded file, in the order CMake listed them.
const std::vector<WebFile>& embedded_web_files();

}  // namespace snowdem::service
