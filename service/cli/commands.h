#pragma once
// The `snowdem` subcommands. Each takes the arguments after its name and
// returns the process exit code: 0 ok, 2 bad input, 3 numerical failure.
#include <string>
#include <vector>

namespace snowdem::service {

using Args = std::vector<std::string>;

int cmd_run(const Args& args);     ///< snowdem run STUDY.json --out DIR [--threads N] ...
int cmd_bench(const Args& args);   ///< snowdem bench [--particles N] [--steps S] [--threads T]
int cmd_serve(const Args& args);   ///< snowdem serve [--listen H:P] [--db F] [--workers N] ...
int cmd_worker(const Args& args);  ///< snowdem worker --db F

}  // namespace snowdem::service
