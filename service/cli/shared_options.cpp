#include "service/cli/shared_options.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <fstream>
#include <sstream>

namespace snowdem::service {

CLI::Option* add_bed_cache_option(CLI::App& command, std::string& dir) {
    dir = "bed-cache";
    return command
        .add_option("--bed-cache", dir, "folder of settled snow beds, built once per key and reused by every run")
        ->envname("SNOWDEM_BED_CACHE")
        ->type_name("DIR");
}

schema::Decoded<solver::Study> read_study_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        schema::Decoded<solver::Study> d;
        d.errors.push_back({"", "cannot read " + path});
        return d;
    }
    std::ostringstream text;
    text << in.rdbuf();
    return schema::decode_study_text(text.str());
}

void print_study_errors(const std::vector<schema::FieldError>& errors) {
    for (const auto& e : errors)
        std::fprintf(stderr, "  %s: %s\n", e.pointer.empty() ? "(document)" : e.pointer.c_str(), e.message.c_str());
}

}  // namespace snowdem::service
