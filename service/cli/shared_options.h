#pragma once
// Options and study-file handling that several subcommands share.
#include "schema/scenario_codec.h"

#include <string>
#include <vector>

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace snowdem::service {

/// --bed-cache DIR, else $SNOWDEM_BED_CACHE when set and not empty, else
/// ./bed-cache: `run`, `bench`, `serve` and `worker` share one cache.
CLI::Option* add_bed_cache_option(CLI::App& command, std::string& dir);

/// The study in `path`, decoded by the schema codec; a file that cannot be
/// read is one error on the whole document.
schema::Decoded<solver::Study> read_study_file(const std::string& path);

/// Each error on stderr as "  /pointer: message" ("(document)" for the whole file).
void print_study_errors(const std::vector<schema::FieldError>& errors);

}  // namespace snowdem::service
