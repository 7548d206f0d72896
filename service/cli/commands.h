#pragma once
// The `snowdem` subcommands on CLI11. Each add_*_command registers its
// options on the top-level app and returns what runs it once the command line
// is parsed. An action returns the exit code: 0 ok, 1 invalid study (validate),
// 2 bad input, 3 numerical failure.
#include <functional>

namespace CLI {
class App;
}

namespace snowdem::service {

struct Command {
    CLI::App* app = nullptr;   ///< the subcommand; parsed() once chosen
    std::function<int()> run;  ///< runs it with the options as parsed
};

Command add_run_command(CLI::App& app);       ///< snowdem run STUDY.json --out DIR ...
Command add_validate_command(CLI::App& app);  ///< snowdem validate STUDY.json
Command add_bench_command(CLI::App& app);     ///< snowdem bench [--particles N] ...
Command add_serve_command(CLI::App& app);     ///< snowdem serve [--listen H:P] ...
Command add_worker_command(CLI::App& app);    ///< snowdem worker --db F ...

}  // namespace snowdem::service
